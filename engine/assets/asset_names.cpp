#include "assets/asset_names.hpp"

#include <optional>

#include "core/error.hpp"

namespace crystals {
namespace {

constexpr std::string_view kProgramsPrefix = "programs/";
constexpr std::string_view kProgramSuffixes[] = {".vert.spv", ".frag.spv", ".reflect"};

bool isProgramName(std::string_view name) {
    if (!name.starts_with(kProgramsPrefix)) return false;
    name.remove_prefix(kProgramsPrefix.size());
    for (std::string_view suffix : kProgramSuffixes) {
        if (!name.ends_with(suffix)) continue;
        const std::string_view program = name.substr(0, name.size() - suffix.size());
        return !program.empty() && program.find('/') == std::string_view::npos;
    }
    return false;
}

// The asset name `name` ends in after a folder ("mod/meshes/emerald.obj", "./textures/...").
std::optional<std::string> meantName(std::string_view name, const res::Archive& embedded) {
    for (size_t slash = name.find('/'); slash != std::string_view::npos;
         slash = name.find('/', slash + 1)) {
        const std::string_view tail = name.substr(slash + 1);
        if (!tail.empty() && isAssetName(tail, embedded)) return std::string(tail);
    }
    return std::nullopt;
}

}  // namespace

bool isAssetName(std::string_view name, const res::Archive& embedded) {
    return isProgramName(name) || embedded.find(name) != nullptr;
}

void checkAssetNames(const res::Archive& user, const res::Archive& embedded) {
    for (const res::EntryView& entry : user.entries()) {
        if (isAssetName(entry.name, embedded)) continue;
        std::string message = user.label() + ": entry \"" + std::string(entry.name) +
                              "\" is no asset the program reads";
        if (const auto meant = meantName(entry.name, embedded))
            message += "; did you mean " + *meant +
                       "? pack with -C DIR, naming the files relative to DIR (resgen -o " +
                       user.label() + " -C DIR " + *meant + " ...)";
        message +=
            ". The names read: meshes/{emerald,polyhedron,torus_knot,skybox_cube}.obj, "
            "textures/skybox/{right,left,top,bottom,front,back}.png, "
            "programs/NAME.{vert.spv,frag.spv,reflect}, sources/post/fullscreen.vert";
        throw Error(message);
    }
}

}  // namespace crystals
