// What drew a picture, as the text chunks of every PNG crystals writes (io/png_text.hpp,
// docs/compare.md#provenance): the crystals version, the options that decide the picture, the
// device and its driver, and on a CPU device what changes its output. Nothing that changes from
// run to run (a time, a path, a PID, --first-frame): a frame's file is the same bytes whichever
// run or piece of a sequence draws it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/png_text.hpp"
#include "vk/physical_device.hpp"

namespace crystals {

struct Options;

// "crystals 1.2.0": the PNG keyword Software's value.
std::string softwareName();

// Every field but those of one frame. `samples`: MSAA as the renderer draws it.
std::vector<PngTextField> provenanceFields(const Options& o, const vk::GpuInfo& gpu,
                                           uint32_t samples);

// `base` with the frame's number and size.
std::vector<PngTextField> frameFields(const std::vector<PngTextField>& base, uint32_t frame,
                                      uint32_t width, uint32_t height);

}  // namespace crystals
