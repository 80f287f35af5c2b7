// The one rule for the names an archive holds, checked by the writer (so resgen packs nothing
// that it would not unpack) and by resgen unpack: a relative path of files under a folder, not
// absolute, not ending in '/' (a folder), without a ".." component (which would leave it).
#pragma once

#include <string>
#include <string_view>

namespace res {

// Why `name` breaks the rule ("an absolute name", "a name ending in '/' (a folder, not a
// file)", "a name with a \"..\" component"); empty when it keeps it (and for an empty name,
// which the writer refuses on its own).
std::string entryNameProblem(std::string_view name);

// Why `name` cannot name a program ("expected letters, digits, ..., got \"a/b\""): empty when
// it is letters, digits, '_', '-' and '.', so that its entries (programs/NAME.vert.spv,
// programs/NAME.frag.spv, programs/NAME.reflect) keep the rule above and its files stay in one
// folder. The one rule of resgen bake and glslbake.
std::string programNameProblem(std::string_view name);

}  // namespace res
