// The options of `crystals --compare EXPECTED ACTUAL` (docs/compare.md): the two paths, the
// outputs (--diff, --report) and the tolerance, and the rules between them and the rest.
#pragma once

#include <string>
#include <string_view>

namespace crystals {

struct Options;

void parseCompare(Options& o, std::string_view value, const std::string& name);
void parseDiffDir(Options& o, std::string_view value, const std::string& name);
void parseReportDir(Options& o, std::string_view value, const std::string& name);
void parseMinPsnr(Options& o, std::string_view value, const std::string& name);
void parseMaxDiffering(Options& o, std::string_view value, const std::string& name);
void parseReferences(Options& o, std::string_view value, const std::string& name);
void parsePixelThreshold(Options& o, std::string_view value, const std::string& name);

// Throws UsageError: --compare with a rendering mode, --diff or a tolerance without it.
void checkCompareRules(const Options& o);

}  // namespace crystals
