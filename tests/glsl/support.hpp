// Helpers for the shader tests: files, external tools (spirv-val, spirv-dis), SPIR-V text.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "glsl/program.hpp"
#include "support/temp_dir.hpp"

namespace shader_test {

using crystals::test::TempDir;

std::string readText(const std::filesystem::path& path);
void writeBytes(const std::filesystem::path& path, const void* data, size_t size);
void writeText(const std::filesystem::path& path, const std::string& text);
std::vector<uint32_t> readSpirv(const std::filesystem::path& path);

// A built-in shader from the source tree, path as the build passes it ("shaders/scene/...").
glsl::Source builtinSource(const std::string& relative);  // relative to shaders/

struct CommandResult {
    int exitCode = -1;
    std::string output;  // stdout and stderr together
};
// Runs argv through crystals::test::run (a run past its time-out is killed and fails the test).
CommandResult run(const std::vector<std::string>& argv);

// spirv-val --target-env vulkan1.1 on a module; the returned string is empty when it passes.
std::string validateSpirv(const std::vector<uint32_t>& spirv);
// spirv-dis --raw-id, so that every id reads "%N".
std::string disassemble(const std::vector<uint32_t>& spirv);

// From a disassembly: the Offset of each member of the struct named `structName`, by member name.
std::map<std::string, uint32_t> blockOffsets(const std::string& disassembly,
                                             const std::string& structName);
// From a disassembly: decoration `decoration` (Location, Binding...) of each named variable.
std::map<std::string, uint32_t> decorations(const std::string& disassembly,
                                            const std::string& decoration);

}  // namespace shader_test
