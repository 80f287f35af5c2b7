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

// `label` names the source in errors (archive and entry), each error its line too. Throws
// crystals::Error on malformed input, an index out of range (indices are 1-based; negative ones
// count back from the end of the list so far), a coordinate that is not finite or beyond
// kMaxObjCoordinate, non-triangular faces or an empty mesh.
MeshData parseObj(std::string_view text, const std::string& label);

}  // namespace crystals
