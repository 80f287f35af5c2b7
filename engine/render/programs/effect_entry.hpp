// One entry of the post-processing chain, as the renderer takes it.
#pragma once

#include <string>

namespace crystals {

// A program name (built in, or found in the --assets archive; checked when the renderer loads
// it) or a GL 3.3 fragment shader file (--effect).
struct EffectEntry {
    enum class Kind { Named, File };
    Kind kind = Kind::Named;
    std::string value;  // the name, or the file's path
    bool operator==(const EffectEntry&) const = default;
};

}  // namespace crystals
