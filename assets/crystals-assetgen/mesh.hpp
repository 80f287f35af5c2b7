// The generator's in-memory triangle mesh: unindexed corners (position, uv, normal), in double
// precision; obj_writer.cpp deduplicates the attributes when it writes the file.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace assetgen {

struct Corner {
    glm::dvec3 position{0.0};
    glm::dvec2 uv{0.0};
    glm::dvec3 normal{0.0};
};

using Triangle = std::array<Corner, 3>;

struct Mesh {
    std::string name;
    std::vector<Triangle> triangles;
};

// The unit normal of (a, b, c) with counter-clockwise winding.
glm::dvec3 faceNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c);

// Appends a flat-shaded triangle. When `outwardFrom` is given, the corners are reordered if needed
// so that the winding is counter-clockwise seen from outside, taking "outside" as away from that
// point (right for convex and star-shaped solids).
void addFlatTriangle(Mesh& mesh, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                     const glm::dvec3& outwardFrom);

// Translates the mesh so that its bounding box is centred on the origin, then scales it uniformly
// so that the largest side of the box is `extent`. Normals are unchanged (uniform scale).
void fitToExtent(Mesh& mesh, double extent);

// Texture coordinates by projection on the XZ plane (a view from above): u = x / extent + 1/2,
// v = z / extent + 1/2.
void planarUvs(Mesh& mesh, double extent);

// The meshes, each in its own file.
Mesh makeEmerald();
Mesh makeStellatedDodecahedron();
Mesh makeTorusKnot();
Mesh makeSkyboxCube();

// The crystals' common size: the largest side of their bounding box.
inline constexpr double kCrystalExtent = 0.8;

}  // namespace assetgen
