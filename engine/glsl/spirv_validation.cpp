// spirvProblem: SPIRV-Tools' validator (the rules of spirv-val for Vulkan 1.1), then the limits
// that keep a driver's compile bounded.
#include <spirv-tools/libspirv.hpp>

#include "glsl/program.hpp"
#include "glsl/spirv_interface.hpp"

namespace glsl {

std::string spirvProblem(const std::vector<uint32_t>& spirv) {
    if (spirv.size() > kMaxSpirvWords)
        return std::to_string(spirv.size() * 4) + " bytes of SPIR-V, beyond the limit of " +
               std::to_string(kMaxSpirvWords * 4) + " bytes";
    spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_1);
    std::string first;
    tools.SetMessageConsumer([&](spv_message_level_t level, const char*,
                                 const spv_position_t& position, const char* message) {
        if (!first.empty() || level > SPV_MSG_ERROR) return;
        first = "not valid SPIR-V (word " + std::to_string(position.index) + "): " + message;
    });
    if (!tools.Validate(spirv.data(), spirv.size(), spvtools::ValidatorOptions()))
        return first.empty() ? std::string("not valid SPIR-V") : first;
    const detail::ModuleInterface interface = detail::readInterface(spirv);
    for (const auto& [largest, kind] : {std::pair{interface.largestArray, "an array"},
                                        std::pair{interface.largestStruct, "a struct"}})
        if (largest > kMaxArrayElements)
            return std::string(kind) + " of " + std::to_string(largest) +
                   " elements, beyond the limit of " + std::to_string(kMaxArrayElements);
    return {};
}

}  // namespace glsl
