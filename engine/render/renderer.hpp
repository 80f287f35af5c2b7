// The frame, recorded in one place: the scene pass (crystals, then skybox, or the crystals over
// the cached sky) and the post chain, over targets of one size. The output stage (readback to
// PNG, or presentation) reads the image record() returns.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "core/log.hpp"
#include "render/cubemap.hpp"
#include "render/descriptors.hpp"
#include "render/device_limits.hpp"
#include "render/frame_ring.hpp"
#include "render/mesh_buffers.hpp"
#include "render/passes/host_sky_frames.hpp"
#include "render/passes/overlay_pass.hpp"
#include "render/passes/post_chain.hpp"
#include "render/passes/scene_draws.hpp"
#include "render/passes/scene_pass.hpp"
#include "render/passes/sky_cache.hpp"
#include "render/programs/program_loader.hpp"
#include "render/targets.hpp"
#include "render/uniform_ring.hpp"

namespace crystals {

class Log;

struct RendererConfig {
    VkExtent2D extent{};
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    std::vector<std::string> effects;  // program names, in chain order (used when chain is empty)
    std::vector<EffectEntry> chain;    // the post chain (--effects names and --effect files)
    std::optional<std::string> shaderDir;  // --shader-dir: built-in programs compiled from it
    std::vector<UniformSetting> uniforms;  // --uniform: effects' own uniforms (PostChain)
    const Log* log = nullptr;              // warnings and reloads (default: stderr, normal)
    // The overlay's font: given, the frame draws FrameState::overlay over the post chain.
    std::optional<OverlayAtlas> overlayAtlas;
};

class Renderer {
  public:
    Renderer(const vk::Device& device, const AssetSource& assets, const RendererConfig& config);

    // Records the frame into `frame.cmd`, with the per-frame parts of `frame.slot` (begun by a
    // FrameRing, which waited for that slot's previous frame). Returns the final image, left
    // in SHADER_READ_ONLY_OPTIMAL layout.
    const vk::Image& record(const Frame& frame, const FrameState& state);
    // Records, last in the frame's command buffer, what the renderer needs after the output
    // stage's own commands, which left record()'s image `finalImage` in `finalLayout`: on the host
    // sky's path (render/passes/host_sky_frames), the slot's scene colour back in the GENERAL
    // layout, where the host draws the slot's next sky. Every output stage calls it before it
    // submits.
    void endFrame(VkCommandBuffer cmd, uint32_t slot, const vk::Image& finalImage,
                  VkImageLayout finalLayout) const;
    // New target size (waits for the frames in flight).
    void resize(VkExtent2D extent);
    VkExtent2D extent() const { return targets_.extent; }
    // Changes whenever the frame images are made again (resize, setSamples): pixels read in
    // place from a frame before it are gone (render/offscreen_frames).
    uint64_t imagesGeneration() const { return imagesGeneration_; }
    uint32_t samples() const { return uint32_t(scenePass_.samples()); }
    // The sample counts setSamples accepts: the device's, only 1 where the chain's
    // depthTexture needs a depth resolve the device lacks.
    std::vector<uint32_t> sampleChoices() const;
    // The post chain's effects (the --effects list), each on or off; a disabled one is skipped.
    // Changing one rebinds the chain's inputs (waits for the frames in flight).
    size_t effectCount() const { return post_.size(); }
    bool effectEnabled(size_t index) const { return post_.enabled(index); }
    void setEffectEnabled(size_t index, bool enabled);
    // Entry `index`'s label: its --effects name or --effect path (RendererConfig::effects), the
    // name of a built-in appended on the overlay, else "effect N".
    const std::string& effectLabel(size_t index) const { return post_.label(index); }
    // An overlay edit of the chain (render/programs/chain_edit): moves and removals reorder what is
    // loaded; an appended built-in is loaded and its pipeline made (waits for the frames in
    // flight). Throws crystals::Error, the chain unchanged, when the edit cannot apply.
    void editChain(const ChainEdit& edit);
    // Effect `index`'s own uniforms and the overlay's slider moves (PostChain's).
    const std::vector<OwnUniform>& effectUniforms(size_t index) const {
        return post_.ownUniforms(index);
    }
    void setEffectUniform(size_t index, size_t uniform, uint32_t component, float value) {
        post_.setOwnUniform(index, uniform, component, value);
    }
    // MSAA changed on the overlay: the scene pass, its pipelines and the targets are made
    // again for `samples` (one the device supports; waits for the frames in flight). Throws
    // crystals::Error, nothing changed, when an effect's depthTexture rules it out.
    void setSamples(VkSampleCountFlagBits samples);
    // Hot reload: recompiles the programs whose files changed (--effect files, --shader-dir)
    // and swaps their pipelines once the device is idle; a failed compile is logged and the
    // last good pipeline kept. record() calls it first; cheap when nothing changed.
    void reloadChangedShaders();

  private:
    // The scene pass, or the cached sky's copy and the crystals over it (render/passes/sky_cache),
    // into frame slot `slot`'s colour.
    void recordScene(VkCommandBuffer cmd, uint32_t slot, const FrameState& state);
    // Whether slot `slot`'s sky is the host's (render/passes/host_sky_frames): on a CPU device,
    // single-sampled, the built-in skybox program, the scene colour in the host's memory.
    bool skyOnHost(uint32_t slot) const;
    void noteSkyProgram(bool atStart);
    void hostSkyLayouts();
    // The renderer's one wait: for the frames in flight, before what they use changes.
    void waitForFramesInFlight() const;

    const vk::Device* device_;
    Log fallbackLog_;
    const Log* log_;
    ProgramLoader loader_;
    std::vector<ChainEffect> chain_;    // loaded before the passes; moved to post_
    bool keepDepth_;                    // some effect samples depthTexture
    std::vector<LoadedProgram> scene_;  // crystal, skybox; binaries moved to sceneDraws_
    std::vector<int> sceneReloadKeys_;  // their reload keys (-1: not watched)
    vk::CommandPool uploadPool_;
    UniformRing ring_;
    DescriptorPool descriptors_;  // before the draws and the chain: their sets go back first
    MeshBuffers meshes_;
    Cubemap cubemap_;
    ScenePass scenePass_;
    SceneDraws sceneDraws_;
    PostChain post_;
    std::optional<OverlayPass> overlay_;
    RenderTargets targets_;
    uint64_t imagesGeneration_ = 0;
    SkyCache skyCache_;
    std::optional<HostSkyFrames> hostSky_;     // a CPU device: the cube map is in the host's memory
    std::optional<ProgramBinary> builtinSky_;  // the archive's skybox program, with --shader-dir
    bool skyIsBuiltin_ = false;                // the skybox program drawn is builtinSky_
};

}  // namespace crystals
