#include "cli/uniform_option.hpp"

#include <string>

#include "cli/options.hpp"
#include "cli/text_values.hpp"
#include "render/programs/engine_uniforms.hpp"

namespace crystals {
namespace {

constexpr std::string_view kExpected =
    "[EFFECT:]NAME=VALUE, VALUE 1 to 4 finite numbers separated by commas (gain=1.5, "
    "tint=0.2,0.4,1)";

bool isIdentifier(std::string_view s) {
    if (s.empty() || (s[0] >= '0' && s[0] <= '9')) return false;
    for (char c : s)
        if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_'))
            return false;
    return true;
}

}  // namespace

void parseUniform(Options& o, std::string_view value, const std::string& name) {
    const size_t equals = value.find('=');
    if (equals == std::string_view::npos) failExpected(name, kExpected, value);
    const std::string_view target = value.substr(0, equals);
    // EFFECT may be a path holding ':' itself: NAME is what follows the last one.
    const size_t colon = target.rfind(':');
    UniformSetting s;
    s.text = std::string(value);
    s.name = std::string(colon == std::string_view::npos ? target : target.substr(colon + 1));
    if (colon != std::string_view::npos) s.effect = std::string(target.substr(0, colon));
    if (!isIdentifier(s.name) || (colon != std::string_view::npos && s.effect.empty()))
        failExpected(name, kExpected, value);
    const std::vector<std::string_view> parts = split(value.substr(equals + 1), ',');
    if (parts.size() > 4) failExpected(name, kExpected, value);
    for (std::string_view part : parts) {
        const std::optional<float> v = toFloat(part);
        if (!v) failExpected(name, kExpected, value);
        s.values.push_back(*v);
    }
    if (isEngineName(s.name))
        throw UsageError(name + " " + s.text + ": " + s.name +
                         " is set by the engine (time, frame, resolution, mouse, screenTexture, "
                         "depthTexture); --uniform sets an effect's own uniforms");
    o.uniforms.push_back(std::move(s));
}

}  // namespace crystals
