// The entry names the program reads from an --assets archive, and the check that an archive
// holds no other: an entry under a name nothing reads ("./meshes/emerald.obj", what
// `find .` prints) would otherwise be ignored without a word.
#pragma once

#include <string>
#include <string_view>

#include "res/archive.hpp"

namespace crystals {

// Whether `name` is read by the program: an entry of `embedded` (the meshes, the skybox faces,
// the built-in programs, the effects' vertex source), or any program's
// programs/NAME.vert.spv, programs/NAME.frag.spv or programs/NAME.reflect.
bool isAssetName(std::string_view name, const res::Archive& embedded);

// Throws crystals::Error naming `user`, its first entry that is not an asset name, the names
// expected and, when the entry ends in one of them, which one it probably meant.
void checkAssetNames(const res::Archive& user, const res::Archive& embedded);

}  // namespace crystals
