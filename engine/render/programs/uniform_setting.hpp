// --uniform [EFFECT:]NAME=VALUE as the renderer takes it: a value for an effect's own uniform
// (one the engine does not fill), checked against the programs once they are loaded.
#pragma once

#include <string>
#include <vector>

#include "core/error.hpp"

namespace crystals {

struct UniformSetting {
    std::string effect;         // EFFECT of EFFECT:NAME; empty: every effect declaring NAME
    std::string name;           // the uniform
    std::vector<float> values;  // 1 to 4 finite components
    std::string text;           // as given ("fx.frag:gain=1.5"), for messages
    bool operator==(const UniformSetting&) const = default;
};

// A setting the chain cannot take (no effect declares the name, another type...): the app
// words it as the option, a usage error.
class UniformSettingError : public Error {
  public:
    using Error::Error;
};

}  // namespace crystals
