// One stage of a linked program as a SPIR-V module.
#pragma once

#include <glslang/Public/ShaderLang.h>

#include <cstdint>
#include <string>
#include <vector>

namespace glsl::detail {

// Unoptimised (names kept) and not validated. Throws CompileError naming `path`.
std::vector<uint32_t> generateSpirv(const glslang::TProgram& program, EShLanguage stage,
                                    const std::string& path);

}  // namespace glsl::detail
