// Render pass 2, post-processing: a chain of full-screen passes, each sampling the previous
// output (the scene colour first) into one of two ping-pong images. The chain is data: one
// entry per effect, run in order in a loop; a disabled entry is skipped.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "render/descriptors.hpp"
#include "render/frame_ring.hpp"
#include "render/frame_state.hpp"
#include "render/programs/chain_edit.hpp"
#include "render/programs/effect_uniforms.hpp"
#include "render/programs/gpu_program.hpp"
#include "render/programs/uniforms.hpp"
#include "render/targets.hpp"
#include "render/uniform_ring.hpp"
#include "vk/commands.hpp"

namespace crystals {

// One entry of the chain as the renderer hands it over.
struct ChainEffect {
    ProgramBinary program;
    std::string label;   // its --effects name or --effect path, or "effect N"
    int reloadKey = -1;  // the key its hot reloads come with (ProgramLoader); -1: not watched
};

class PostChain {
  public:
    // One effect per entry, in chain order; where the programs come from (archives, run-time
    // compiles) is decided by the caller (render/programs/program_loader). `uploads` clears the
    // black textures bound to samplers the engine does not know.
    PostChain(const vk::Device& device, std::vector<ChainEffect> effects, DescriptorPool& pool,
              vk::CommandPool& uploads);

    // (Re)creates framebuffers and input bindings for new targets; the device must be idle.
    void bindTargets(const RenderTargets& targets, const UniformRing& ring);
    // Records every effect over frame slot `slot`'s images; returns the image holding the
    // result (SHADER_READ_ONLY layout).
    const vk::Image& record(VkCommandBuffer cmd, UniformRing& ring, const RenderTargets& targets,
                            uint32_t slot, const FrameState& state);
    size_t size() const { return effects_.size(); }
    // A disabled effect is skipped: each enabled one samples the previous enabled one's output.
    // The input bindings change, so bindTargets must run again (device idle) before recording.
    void setEnabled(size_t index, bool enabled) { effects_.at(index).enabled = enabled; }
    bool enabled(size_t index) const { return effects_.at(index).enabled; }
    const std::string& label(size_t index) const { return effects_.at(index).label; }
    // The effect whose hot reloads come with `reloadKey` (>= 0), if any.
    std::optional<size_t> withReloadKey(int reloadKey) const;
    // Hot reload: replaces effect `index`'s program and pipeline, its label, key and state kept
    // (the device must be idle); bindTargets must run again before recording. Throws
    // crystals::Error, nothing changed, when it would drop a --uniform value (carryOver).
    // Returns what nothing fills in the new program that the old one did not declare alike
    // (unfilledOf), empty when none.
    std::string replaceProgram(size_t index, ProgramBinary program);
    // What nothing fills in effect `index` (unfilledOf), once setUniforms ran; empty when none.
    std::string unfilled(size_t index) const;
    // An overlay edit that chainEditRefusal accepts: a move or removal here, `appended` (the
    // built-in) added last for an Append. The device must be idle; bindTargets must run again
    // before recording.
    void edit(const ChainEdit& edit, std::optional<ChainEffect> appended);
    // --uniform: each setting into the effects it names (by their labels). Throws
    // UniformSettingError, nothing changed, when one does not fit (applyUniformSettings). The
    // values survive hot reload while the uniform is declared.
    void setUniforms(std::span<const UniformSetting> settings);
    // Effect `index`'s own uniforms (render/programs/effect_uniforms.hpp), with their values.
    const std::vector<OwnUniform>& ownUniforms(size_t index) const {
        return effects_.at(index).own;
    }
    // Component `component` of own uniform `uniform` of effect `index`, from the next frame.
    void setOwnUniform(size_t index, size_t uniform, uint32_t component, float value);

  private:
    // Everything the chain keeps per entry, moved and removed as one.
    struct Effect {
        std::unique_ptr<GpuProgram> program;
        vk::UniquePipeline pipeline;
        std::array<DescriptorSet, kFramesInFlight> sets;  // by frame slot: its images
        UniformBlock uniforms;
        std::string label;
        int reloadKey = -1;
        std::vector<OwnUniform> own;  // in `uniforms` too
        bool enabled = true;
    };

    Effect makeEffect(ChainEffect entry);
    const vk::Image& blackTexture(glsl::SamplerKind kind);

    const vk::Device* device_;
    DescriptorPool* pool_;
    vk::CommandPool* uploads_;
    vk::UniqueRenderPass renderPass_;
    vk::UniqueSampler sampler_, depthSampler_;
    std::array<vk::Image, 2> black_;  // 2D and cube, 1x1 black, created when first needed
    std::vector<Effect> effects_;
    // By frame slot, then ping-pong image.
    std::array<std::array<vk::UniqueFramebuffer, 2>, kFramesInFlight> framebuffers_;
};

}  // namespace crystals
