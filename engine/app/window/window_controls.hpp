// What the window's controls change (the overlay's chain, MSAA and vsync controls, the number
// keys), each logged as it applies: "effect invert disabled", "MSAA: 4 sample(s) per pixel
// (remade in 3.1 ms)". The renderer and the output wait for their frames in flight themselves.
#pragma once

#include <cstddef>
#include <cstdint>

#include "render/programs/chain_edit.hpp"

namespace crystals {

class Log;
class Overlay;
class Renderer;
class WindowOutput;

// Effect `index` on or off (key index + 1); true when the chain changed.
bool toggleEffectAndLog(Renderer& renderer, size_t index, const Log& log);
// An overlay edit of the chain; true when it applied (else the log says why not).
bool editChainAndLog(Renderer& renderer, const ChainEdit& edit, const Log& log);
void setSamplesAndLog(Renderer& renderer, uint32_t samples, const Log& log);
// The overlay's vsync box follows what the output now does.
void setVsyncAndLog(WindowOutput& output, Overlay& overlay, bool on, const Log& log);

}  // namespace crystals
