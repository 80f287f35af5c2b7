// One GL 3.3 program baked: its two stages compiled to Vulkan SPIR-V and its reflection, as
// the three files the engine loads a program from (NAME.vert.spv, NAME.frag.spv,
// NAME.reflect). glslbake writes them into a folder, resgen bake packs them under programs/.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "glsl/program.hpp"

namespace bake {

// A shader source read as the engine reads one: a regular file within glsl::kMaxSourceBytes
// (a FIFO would block, /dev/zero never end). Throws files::Error naming the file.
std::string readSource(const std::filesystem::path& path);

struct BakedFile {
    std::string name;  // "NAME.vert.spv", "NAME.frag.spv", "NAME.reflect"
    std::vector<std::byte> bytes;
    std::string origin;  // the source it was made from, for messages
};

struct BakedProgram {
    glsl::Program program;         // what was compiled (its warnings, its reflection)
    std::vector<BakedFile> files;  // the three files, in that order
};

// Why `name` cannot name a baked program (res::programNameProblem, the one rule), empty when
// it can.
std::string nameProblem(std::string_view name);

// Compiles the two stages (throws glsl::CompileError) and names the files after `name`, which
// must keep nameProblem's rule (crystals::Error otherwise).
BakedProgram bakeProgram(std::string_view name, const glsl::Source& vertex,
                         const glsl::Source& fragment);

}  // namespace bake
