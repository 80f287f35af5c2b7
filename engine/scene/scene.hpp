// The scene as data: the three crystals of the original demo, their animations and the light.
// The crystals differ by data only (mesh, colour, mix factor, animation), never by type.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include <glm/glm.hpp>

namespace crystals {

enum class AnimationKind { Translate, Scale, Rotate };

struct CrystalDesc {
    std::string_view name;  // "emerald", "polyhedron", "torus_knot"
    std::string_view mesh;  // archive entry, e.g. "meshes/emerald.obj"
    glm::vec3 position;     // base position (world)
    glm::vec3 ambient;      // Phong ambient colour
    float refractionMix;    // k in: lit * refracted * k + reflected * (1 - k)
    AnimationKind animation;
    char key;  // upper case: the key (window, --events) that starts its animation
};

inline constexpr glm::vec3 kLightPosition{2.0f, 3.0f, 1.0f};
inline constexpr float kRefractionRatio = 1.0f / 1.33f;

inline constexpr std::array<CrystalDesc, 3> kCrystals{{
    {"emerald",
     "meshes/emerald.obj",
     {0, 0, 0},
     {0.2f, 0.8f, 0.2f},
     0.9f,
     AnimationKind::Translate,
     'F'},
    {"polyhedron",
     "meshes/polyhedron.obj",
     {1, 0, 0},
     {0.2f, 0.2f, 0.8f},
     0.9f,
     AnimationKind::Scale,
     'G'},
    {"torus_knot",
     "meshes/torus_knot.obj",
     {-1, 0, 0},
     {0.8f, 0.1f, 0.1f},
     0.8f,
     AnimationKind::Rotate,
     'H'},
}};

// The crystal whose key is `key`, in either case.
constexpr std::optional<size_t> crystalForKey(char key) {
    const char upper = key >= 'a' && key <= 'z' ? static_cast<char>(key - 'a' + 'A') : key;
    for (size_t i = 0; i < kCrystals.size(); ++i)
        if (kCrystals[i].key == upper) return i;
    return std::nullopt;
}

inline constexpr std::string_view kSkyboxMesh = "meshes/skybox_cube.obj";
// Cubemap faces in +X, -X, +Y, -Y, +Z, -Z order.
inline constexpr std::array<std::string_view, 6> kSkyboxFaces{
    "textures/skybox/right.png",  "textures/skybox/left.png",  "textures/skybox/top.png",
    "textures/skybox/bottom.png", "textures/skybox/front.png", "textures/skybox/back.png"};

}  // namespace crystals
