#include "glsl/spirv_generation.hpp"

#include <glslang/SPIRV/GlslangToSpv.h>
#include <glslang/SPIRV/Logger.h>

#include "glsl/program.hpp"

namespace glsl::detail {

std::vector<uint32_t> generateSpirv(const glslang::TProgram& program, EShLanguage stage,
                                    const std::string& path) {
    std::vector<uint32_t> spirv;
    spv::SpvBuildLogger logger;
    glslang::SpvOptions options;
    options.disableOptimizer = true;  // keep names and a readable module
    options.validate = false;         // the tests run spirv-val on every output
    glslang::GlslangToSpv(*program.getIntermediate(stage), spirv, &logger, &options);
    const std::string log = logger.getAllMessages();
    if (log.find("error") != std::string::npos || spirv.empty())
        throw CompileError(path + ": SPIR-V generation failed: " + log);
    return spirv;
}

}  // namespace glsl::detail
