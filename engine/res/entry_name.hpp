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

}  // namespace res
