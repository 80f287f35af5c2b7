// glslang's front end, through its public interface (glslang/Public, glslang/SPIRV): both stages
// parsed, linked as one program, reflected, their resources mapped stage by stage (io_mapping
// makes the layout program-wide on the SPIR-V).
#pragma once

#include <glslang/Public/ShaderLang.h>

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "glsl/compile_log.hpp"
#include "glsl/program.hpp"

namespace glsl::detail {

class LinkedProgram {
  public:
    // Throws CompileError; glslang's messages, warnings included, are added to `messages`.
    LinkedProgram(const Source& vertex, const Source& fragment, const StagePaths& paths,
                  Messages& messages);
    LinkedProgram(const LinkedProgram&) = delete;
    LinkedProgram& operator=(const LinkedProgram&) = delete;

    const glslang::TProgram& program() const { return program_; }
    // The uniforms the program uses (glslang's reflection, as GL reports them), and those of
    // them with a layout(binding) qualifier; named as the SPIR-V does (an array "t").
    const std::set<std::string>& usedUniforms() const { return usedUniforms_; }
    const std::set<std::string>& explicitBindings() const { return explicitBindings_; }

  private:
    const char* vertexText_;
    const char* fragmentText_;
    glslang::TShader vertexShader_;
    glslang::TShader fragmentShader_;
    glslang::TProgram program_;  // declared after the shaders: it must be destroyed first
    std::set<std::string> usedUniforms_, explicitBindings_;
};

// The stages compiled as plain GL GLSL (no automatic locations, no mapping) to SPIR-V: only the
// inputs and outputs with a layout(location) qualifier have a Location there. Nothing else of it
// is meant to be used. Empty modules if glslang refuses (it accepted the program before).
std::pair<std::vector<uint32_t>, std::vector<uint32_t>> qualifiedLocationsSpirv(
    const Source& vertex, const Source& fragment);

}  // namespace glsl::detail
