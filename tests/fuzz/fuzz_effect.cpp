// Fuzz target: a user effect (--effect FILE) compiled as the engine does: the fragment shader is
// the input, the vertex stage post/fullscreen.vert (render/programs/program_loader.cpp's steps).
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "glsl/gl_dialect.hpp"
#include "glsl/program.hpp"

namespace {

std::string fullscreenVertex() {
    std::ifstream in(CRYSTALS_FULLSCREEN_VERT, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in || text.str().empty()) __builtin_trap();  // the build names this file
    return text.str();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string vertex = fullscreenVertex();
    const std::string fragment(reinterpret_cast<const char*>(data), size);
    try {
        glsl::checkGlOnlyFeatures(fragment, "fuzz.frag");
        (void)glsl::compileProgram({"fullscreen.vert", glsl::fullscreenVertexFor(vertex, fragment)},
                                   {"fuzz.frag", fragment});
    } catch (const glsl::CompileError&) {
    }
    return 0;
}
