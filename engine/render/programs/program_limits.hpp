// The bounds a program's interface keeps to before any Vulkan object is made from it: the
// device's per-stage and per-set descriptor limits, its uniform buffer range, vertex inputs
// and fragment outputs, and the engine's own (a frame's uniforms share one 64 KiB ring).
#pragma once

#include <cstdint>

#include "render/programs/gpu_program.hpp"

namespace crystals {

// The largest uniform block: GL 3.3's guaranteed 1024 default-block components (4 KiB).
inline constexpr uint32_t kMaxUniformBlockBytes = 4096;
// The largest binding number: drivers size a set layout by its largest binding.
inline constexpr uint32_t kMaxBinding = 1023;

// Throws crystals::Error naming the program (binary.origin, or its name) and the limit, e.g.
// "effect.frag: 100 samplers, beyond the device's limit of 32 (maxPerStageDescriptorSamplers)".
void checkProgramLimits(const ProgramBinary& binary, const VkPhysicalDeviceLimits& limits);

}  // namespace crystals
