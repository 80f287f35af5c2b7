// The names the sequence tests give their frames: --out f-%04d.png.
#pragma once

#include <cstdio>
#include <string>

namespace crystals::test {

// Frame `frame` of the pattern f-%04d.png.
inline std::string pngName(int frame) {
    char name[32];
    std::snprintf(name, sizeof name, "f-%04d.png", frame);
    return name;
}

}  // namespace crystals::test
