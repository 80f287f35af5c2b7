#include "cli/crystal_keys.hpp"

#include "scene/scene.hpp"

namespace crystals {

std::string crystalKeyList() {
    std::string list;
    for (const CrystalDesc& crystal : kCrystals) {
        if (!list.empty()) list += ", ";
        list += crystal.key;
    }
    return list;
}

}  // namespace crystals
