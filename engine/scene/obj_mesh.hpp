// OBJ meshes (the original's subset: v, vt, vn, triangular f), with identical corners
// deduplicated so the mesh is drawn indexed.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace crystals {

// The original's interleaved vertex: position, uv, normal; 32 bytes.
struct Vertex {
    glm::vec3 position;
    glm::vec2 uv;
    glm::vec3 normal;
};
static_assert(sizeof(Vertex) == 32);

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
};

// The largest coordinate (position, uv, normal) accepted, in absolute value.
inline constexpr double kMaxObjCoordinate = 1e6;
// The most distinct corners (vertices) and triangles a mesh may have (32 MiB of vertices).
inline constexpr size_t kMaxObjVertices = 1u << 20;
inline constexpr size_t kMaxObjTriangles = 1u << 21;

// `label` names the source in errors (archive and entry), each error its line too. Throws
// crystals::Error on malformed input, an index out of range (indices are 1-based; negative ones
// count back from the end of the list so far), a coordinate that is not finite or beyond
// kMaxObjCoordinate, non-triangular faces, an empty mesh or one beyond kMaxObjVertices or
// kMaxObjTriangles.
// Faces must all have normals or all lack them (a mix is refused at the first face that
// differs); with ObjNormals::Required (the lit crystals) they must all have them.
enum class ObjNormals { Optional, Required };
MeshData parseObj(std::string_view text, const std::string& label,
                  ObjNormals normals = ObjNormals::Optional);

}  // namespace crystals
