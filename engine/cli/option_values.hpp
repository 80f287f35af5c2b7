// The value of each option: checked, stored in Options, or refused with a UsageError that
// names the option and what it expected. The option table (options.cpp) points at these.
#pragma once

#include <string>
#include <string_view>

namespace crystals {

struct Options;

void parseSize(Options& o, std::string_view value, const std::string& name);
void parseFrames(Options& o, std::string_view value, const std::string& name);
void parseFirstFrame(Options& o, std::string_view value, const std::string& name);
void parseOut(Options& o, std::string_view value, const std::string& name);
void parseEvents(Options& o, std::string_view value, const std::string& name);
void parseEffects(Options& o, std::string_view value, const std::string& name);
void parseEffectFile(Options& o, std::string_view value, const std::string& name);
void parseShaderDir(Options& o, std::string_view value, const std::string& name);
void parseCamera(Options& o, std::string_view value, const std::string& name);
void parseTurn(Options& o, std::string_view value, const std::string& name);
void parseFov(Options& o, std::string_view value, const std::string& name);
void parseMsaa(Options& o, std::string_view value, const std::string& name);
void parseGpu(Options& o, std::string_view value, const std::string& name);
void parseAssets(Options& o, std::string_view value, const std::string& name);
void parseExportAssets(Options& o, std::string_view value, const std::string& name);
void parseLogLevel(Options& o, std::string_view value, const std::string& name);
// The window's own options, which headless runs name as ignored.
void parseFullscreen(Options& o, std::string_view value, const std::string& name);
void parseSensitivity(Options& o, std::string_view value, const std::string& name);
void parseVsync(Options& o, std::string_view value, const std::string& name);
void parsePresent(Options& o, std::string_view value, const std::string& name);
// --script: off screen a usage error instead (option_rules.hpp).
void parseScriptOption(Options& o, std::string_view value, const std::string& name);

// "copy, invert, blur": the built-in effects as --help and --effects errors list them.
std::string builtinEffectList();

}  // namespace crystals
