// The picture of a difference (--diff, --report, the golden tests' failures). Chosen over a
// colour map of the difference alone (as NVIDIA's FLIP draws): the expected picture, dimmed to
// grey, shows where on the picture a change lies (which crystal, which edge), and the colour of
// each differing pixel says its size against the tolerance.
#pragma once

#include <array>
#include <cstdint>

#include "compare/image_compare.hpp"

namespace crystals::compare {

// The colour of a pixel whose largest channel difference is `difference` (> 0): dark blue at 1
// to cyan at `threshold` (within the tolerance), yellow just beyond it to red at 4 * threshold
// (or 32 levels, whichever is larger) and above.
std::array<uint8_t, 3> heatColour(int difference, int threshold);

// Of the two pictures' largest size: each pixel of the expected picture as grey at a third of
// its luminance where the two agree, heatColour where they differ, magenta where only one
// picture has pixels. Opaque.
Image heatMap(const Image& actual, const Image& expected, int threshold);

}  // namespace crystals::compare
