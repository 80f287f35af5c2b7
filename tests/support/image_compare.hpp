// Image comparison for golden-image tests: the engine's own (engine/compare, which `crystals
// --compare` runs) with its tolerance, PNGs loaded by it, and the failure images written beside
// a failed test.
#pragma once

#include <filesystem>
#include <string>

#include "compare/image_compare.hpp"

namespace crystals::test {

using compare::compareImages;
using compare::CompareResult;
using compare::Image;
using compare::kGoldenTolerance;
using compare::Tolerance;

// Any PNG, converted to RGBA8 (engine/compare). Throws crystals::Error naming the path.
Image loadPng(const std::filesystem::path& path);

// `image` with `levels` added to R, G and B (clamped to 0..255), alpha unchanged.
Image shifted(const Image& image, int levels);

// Writes dir/name.actual.png, dir/name.expected.png and dir/name.diff.png, the heat map of
// `crystals --diff` (compare/heat_map.hpp). Creates `dir` if needed.
void writeFailureImages(const std::filesystem::path& dir, const std::string& name,
                        const Image& actual, const Image& expected);

}  // namespace crystals::test
