// --uniform [EFFECT:]NAME=VALUE: a value for an effect's own uniform, VALUE one to four finite
// numbers separated by commas (a float, a vec2, vec3 or vec4). The syntax, the number of
// components and the engine's own names are checked here; whether an effect of the chain
// declares NAME with that type, once the programs are loaded (render/programs/effect_uniforms.hpp).
#pragma once

#include <string>
#include <string_view>

namespace crystals {

struct Options;

// Appends to o.uniforms, or throws UsageError naming `name` (the option as spelled).
void parseUniform(Options& o, std::string_view value, const std::string& name);

}  // namespace crystals
