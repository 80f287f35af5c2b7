// An effect's own uniforms: the members of its block the engine does not fill (see
// render/programs/engine_uniforms.hpp). Those of type float and vec2 to vec4, not arrays, take
// values from --uniform and the overlay's sliders; any other stays zero.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "glsl/program.hpp"
#include "render/programs/uniform_setting.hpp"
#include "render/programs/uniforms.hpp"

namespace crystals {

struct OwnUniform {
    std::string name;
    uint32_t components = 1;         // 1 for a float, N for a vecN
    std::array<float, 4> value{};    // what the effect reads now
    std::array<float, 4> initial{};  // the --uniform value; zeros when none was given
    bool given = false;              // a --uniform set it
    std::string setting;             // that --uniform as given ("tint=1,0.5,0.2"); else empty
    bool operator==(const OwnUniform&) const = default;
};

// The settable own uniforms of a program, in block order, all zero.
std::vector<OwnUniform> ownUniformsOf(const glsl::Reflection& reflection);
// A reloaded program's own uniforms: one still declared with as many components keeps its
// value (and --uniform value) from `old`; a new one starts at zero. A reload keeps every
// --uniform value: one that it would drop (the uniform no longer declared, or now of another
// type) throws crystals::Error naming the setting, the old type and what the program declares
// now, so that the caller keeps the last good version.
std::vector<OwnUniform> carryOver(const std::vector<OwnUniform>& old,
                                  const glsl::Reflection& reflection);
// The uniforms and samplers of `reflection` that nothing fills: not the engine
// (render/programs/engine_uniforms.hpp), not a --uniform of `own`; "float gain, sampler2D noise",
// empty when none. Those that `before` (the version a reload replaces) declared alike are left out,
// so that each is reported once.
std::string unfilledOf(const glsl::Reflection& reflection, const std::vector<OwnUniform>& own,
                       const glsl::Reflection* before = nullptr);
// The warning for effect `label` whose `unfilled` (above) stay zero or read black.
std::string unfilledWarning(const std::string& label, const std::string& unfilled);
// Copies every value into the effect's block.
void writeOwnUniforms(const std::vector<OwnUniform>& own, UniformBlock& block);

// One effect of the chain, as applyUniformSettings sees it.
struct EffectUniforms {
    const std::string* label;  // its --effects name or --effect path
    const glsl::Reflection* reflection;
    std::vector<OwnUniform>* own;
};

// Sets each setting in the effects it names (EFFECT: one whose label it is; none: every effect
// declaring NAME). Checks all first: throws UniformSettingError, nothing changed, for an
// EFFECT not in the chain, a NAME no such effect declares, or one of another type or count.
void applyUniformSettings(std::span<const UniformSetting> settings,
                          std::span<const EffectUniforms> effects);

}  // namespace crystals
