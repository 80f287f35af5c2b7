// Fuzz target: the OBJ reader (crystals::parseObj). Whatever it accepts must be drawable: every
// index inside the vertex list, every coordinate finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.hpp"
#include "scene/obj_mesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    crystals::MeshData mesh;
    try {
        mesh = crystals::parseObj(text, "fuzz.obj");
    } catch (const crystals::Error&) {
        return 0;
    }
    if (mesh.indices.empty() || mesh.indices.size() % 3 != 0) __builtin_trap();
    for (uint32_t index : mesh.indices)
        if (index >= mesh.vertices.size()) __builtin_trap();
    for (const crystals::Vertex& v : mesh.vertices)
        for (float c : {v.position.x, v.position.y, v.position.z, v.uv.x, v.uv.y, v.normal.x,
                        v.normal.y, v.normal.z})
            if (!std::isfinite(c)) __builtin_trap();
    return 0;
}
