// Fuzz target: the .reflect parser (glsl::parseReflection), as the engine reads a program's
// reflection from an archive. What it accepts must serialise and parse back to the same value.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string_view>

#include "glsl/program.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    glsl::Reflection parsed;
    try {
        parsed = glsl::parseReflection(text, "fuzz.reflect");
    } catch (const std::runtime_error&) {
        return 0;
    }
    if (glsl::parseReflection(glsl::serializeReflection(parsed), "again") != parsed)
        __builtin_trap();  // accepted text that does not round-trip
    return 0;
}
