// glslang's front end: both stages parsed, linked as one program, their resources mapped and
// reflected.
#pragma once

#include <glslang/Public/ShaderLang.h>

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

  private:
    const char* vertexText_;
    const char* fragmentText_;
    glslang::TShader vertexShader_;
    glslang::TShader fragmentShader_;
    glslang::TProgram program_;  // declared after the shaders: it must be destroyed first
};

}  // namespace glsl::detail
