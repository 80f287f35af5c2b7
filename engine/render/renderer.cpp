#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "assets/asset_source.hpp"
#include "core/elapsed.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "scene/scene.hpp"
#include "vk/check.hpp"
#include "vk/commands.hpp"

namespace crystals {
namespace {

constexpr VkDeviceSize kUniformBytesPerFrame = 64 * 1024;

std::vector<MeshData> loadSceneMeshes(const AssetSource& assets) {
    std::vector<MeshData> meshes;
    auto load = [&](std::string_view entry, ObjNormals normals) {
        std::string name(entry);
        meshes.push_back(
            parseObj(asText(assets.get(name)), assets.origin(name) + ":" + name, normals));
    };
    // The crystals are lit: without normals they would be drawn dark.
    for (const auto& crystal : kCrystals) load(crystal.mesh, ObjNormals::Required);
    load(kSkyboxMesh, ObjNormals::Optional);  // kSkyboxMeshIndex
    return meshes;
}

// Each entry labelled by its --effects name or --effect path (RendererConfig::effects), else
// "effect N".
std::vector<ChainEffect> loadChain(ProgramLoader& loader, const RendererConfig& config) {
    std::vector<EffectEntry> chain = config.chain;
    if (chain.empty())
        for (const std::string& name : config.effects)
            chain.push_back({EffectEntry::Kind::Named, name});
    std::vector<ChainEffect> loaded;
    for (size_t i = 0; i < chain.size(); ++i) {
        LoadedProgram program = loader.loadEffect(chain[i]);
        loaded.push_back(
            {std::move(program.binary),
             i < config.effects.size() ? config.effects[i] : "effect " + std::to_string(i + 1),
             program.reloadKey});
    }
    return loaded;
}

// The one question of which programs need the scene depth kept.
bool samplesDepth(const ProgramBinary& program) {
    return program.reflection.findSampler("depthTexture") != nullptr;
}

// Why effect `name` cannot run (it samples the depth, which this chain does not keep), ended
// by `remedy`; nullopt when it can.
std::optional<std::string> depthNotKept(const std::string& name, const ProgramBinary& program,
                                        const RenderTargets& targets, const std::string& remedy) {
    if (!samplesDepth(program) || targets.depthSampled) return std::nullopt;
    return "effect " + name +
           ": depthTexture was not declared at start-up, so the scene depth is not kept; " + remedy;
}

// Under MSAA the depth is resolved by the scene pass (VK_KHR_depth_stencil_resolve).
bool resolvesDepth(VkSampleCountFlagBits samples, const vk::Device& device) {
    return samples == VK_SAMPLE_COUNT_1_BIT || device.depthResolve();
}

void checkDepthResolve(const std::string& user, VkSampleCountFlagBits samples,
                       const vk::Device& device) {
    if (!resolvesDepth(samples, device))
        throw Error(user + ": depthTexture with " + std::to_string(int(samples)) +
                    " samples per pixel" +
                    " needs a depth resolve (Vulkan 1.2 or "
                    "VK_KHR_depth_stencil_resolve), which " +
                    device.properties().deviceName +
                    " does not offer; depthTexture needs single-sampled rendering there");
}

bool declaresDepth(const std::vector<ChainEffect>& chain, VkSampleCountFlagBits samples,
                   const vk::Device& device) {
    const auto user = std::find_if(chain.begin(), chain.end(),
                                   [](const ChainEffect& e) { return samplesDepth(e.program); });
    if (user == chain.end()) return false;
    checkDepthResolve("effect " + user->program.name, samples, device);
    return true;
}

std::vector<int> reloadKeysOf(const std::vector<LoadedProgram>& programs) {
    std::vector<int> keys;
    for (const LoadedProgram& p : programs) keys.push_back(p.reloadKey);
    return keys;
}

}  // namespace

Renderer::Renderer(const vk::Device& device, const AssetSource& assets,
                   const RendererConfig& config)
    : device_(&device),
      log_(config.log ? config.log : &fallbackLog_),
      loader_(assets, config.shaderDir, *log_),
      chain_(loadChain(loader_, config)),
      keepDepth_(declaresDepth(chain_, config.samples, device)),
      scene_{loader_.loadBuiltin("crystal"), loader_.loadBuiltin("skybox")},
      sceneReloadKeys_(reloadKeysOf(scene_)),
      uploadPool_(device, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT),
      ring_(device, kUniformBytesPerFrame, kFramesInFlight),
      // Each effect a set per frame slot, the chain as long as the overlay lets it grow, one
      // more effect's while a reload replaces it; the scene's and the overlay's few.
      descriptors_(device,
                   uint32_t(kFramesInFlight * (std::max(chain_.size(), kMaxChainEffects) + 1) + 8)),
      meshes_(device, uploadPool_, loadSceneMeshes(assets)),
      cubemap_(loadCubemap(device, uploadPool_, assets)),
      scenePass_(device, chooseDepthFormat(device, keepDepth_), config.samples, keepDepth_),
      sceneDraws_(device, std::move(scene_[0].binary), std::move(scene_[1].binary),
                  scenePass_.renderPass(), config.samples, cubemap_, descriptors_, ring_),
      post_(device, std::move(chain_), descriptors_, uploadPool_) {
    chain_.clear();
    scene_.clear();
    if (!cubemap_.hostLevels.empty()) {
        hostSky_.emplace(device);
        // Without --shader-dir the sky's program is the archive's: nothing to compare it with.
        if (config.shaderDir) builtinSky_ = loadProgram(assets, "skybox");
        noteSkyProgram(true);
    }
    post_.setUniforms(config.uniforms);
    for (size_t i = 0; i < post_.size(); ++i)
        if (const std::string unfilled = post_.unfilled(i); !unfilled.empty())
            log_->warning(unfilledWarning(post_.label(i), unfilled));
    // Always the archive's program: --shader-dir covers the scene and the effects.
    if (config.overlayAtlas)
        overlay_.emplace(device, loadProgram(assets, "overlay"), *config.overlayAtlas, uploadPool_,
                         descriptors_, ring_, kFramesInFlight);
    resize(config.extent);
}

bool Renderer::skyOnHost(uint32_t slot) const {
    return hostSky_ && skyIsBuiltin_ && scenePass_.cachesSky() &&
           targets_.frames.at(slot).scene.mapped;
}

// The host's sky stands in for the built-in skybox program only: a --shader-dir's skybox.frag
// of other code (or one edited while the window runs) is drawn by the device.
void Renderer::noteSkyProgram(bool atStart) {
    const bool builtin = !builtinSky_ || sceneDraws_.skyProgramIs(*builtinSky_);
    if (!atStart && builtin == skyIsBuiltin_) return;
    skyIsBuiltin_ = builtin;
    log_->debug(builtin ? "sky: drawn by the host (a CPU device, the built-in skybox program)"
                        : "sky: drawn by the device (" + sceneDraws_.skyOrigin() +
                              " is not the built-in skybox program)");
}

void Renderer::recordScene(VkCommandBuffer cmd, uint32_t slot, const FrameState& state) {
    using Use = SkyCache::Use;
    if (skyOnHost(slot)) {
        const Use sky = skyCache_.next(sceneDraws_.skyKey(state));
        if (sky == Use::Build)
            log_->debug("sky: drawn into its cache at frame " + std::to_string(state.frame) +
                        ", by the host; copied into the frames while the camera does not turn");
        const HostSkyView view{glm::inverse(state.projection * state.skyView),
                               skyLevelOfDetail(cubemap_.image.desc.extent.width, state),
                               targets_.extent.width, targets_.extent.height};
        const ScenePass::Use pass =
            hostSky_->record(cmd, sky, targets_, slot, cubemap_.hostLevels, view);
        scenePass_.begin(cmd, targets_.extent, slot, pass);
        sceneDraws_.recordCrystals(cmd, ring_, meshes_, state);
        vkCmdEndRenderPass(cmd);
        return;
    }
    const Use sky = scenePass_.cachesSky() ? skyCache_.next(sceneDraws_.skyKey(state)) : Use::Draw;
    if (sky == Use::Draw) {  // crystals, then the skybox behind them
        scenePass_.begin(cmd, targets_.extent, slot);
        sceneDraws_.recordCrystals(cmd, ring_, meshes_, state);
        sceneDraws_.recordSky(cmd, ring_, meshes_, state);
        vkCmdEndRenderPass(cmd);
        return;
    }
    if (sky == Use::Build) {
        log_->debug("sky: drawn into its cache at frame " + std::to_string(state.frame) +
                    ", copied into the frames while the camera does not turn");
        scenePass_.begin(cmd, targets_.extent, slot, ScenePass::Use::SkyIntoCache);
        sceneDraws_.recordSky(cmd, ring_, meshes_, state);
        vkCmdEndRenderPass(cmd);
    }
    copyCachedSky(cmd, targets_, slot);
    scenePass_.begin(cmd, targets_.extent, slot, ScenePass::Use::OverCachedSky);
    sceneDraws_.recordCrystals(cmd, ring_, meshes_, state);
    vkCmdEndRenderPass(cmd);
}

void Renderer::waitForFramesInFlight() const {
    VK_CHECK(vkDeviceWaitIdle(*device_));
}

void Renderer::resize(VkExtent2D extent) {
    checkExtent(*device_, extent);
    waitForFramesInFlight();  // they use the targets
    targets_ = createTargets(*device_, extent, scenePass_.samples(),
                             chooseDepthFormat(*device_, keepDepth_), keepDepth_);
    ++imagesGeneration_;
    scenePass_.bindTargets(targets_);
    skyCache_.invalidate();
    if (skyOnHost(0)) hostSkyLayouts();
    post_.bindTargets(targets_, ring_);
    if (overlay_) overlay_->bindTargets(targets_);
}

// The frames' scene colours to the GENERAL layout, where the host draws each frame's sky into
// them; each frame leaves its own there again (endFrame).
void Renderer::hostSkyLayouts() {
    constexpr vk::ImageTransition kToHostWrites{VK_IMAGE_LAYOUT_UNDEFINED,
                                                VK_IMAGE_LAYOUT_GENERAL,
                                                VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                                                VK_PIPELINE_STAGE_HOST_BIT,
                                                0,
                                                VK_ACCESS_HOST_WRITE_BIT};
    uploadPool_.submitAndWait([&](VkCommandBuffer cmd) {
        for (const FrameColors& f : targets_.frames)
            if (f.scene.mapped)
                vk::transitionImage(cmd, f.scene.image, VK_IMAGE_ASPECT_COLOR_BIT, kToHostWrites);
    });
}

void Renderer::endFrame(VkCommandBuffer cmd, uint32_t slot, const vk::Image& finalImage,
                        VkImageLayout finalLayout) const {
    if (!skyOnHost(slot)) return;
    const vk::Image& scene = targets_.frames[slot].scene;
    // Without an enabled effect the scene colour is the final image, which the output stage
    // left in `finalLayout`; else the post chain sampled it.
    const VkImageLayout layout =
        &finalImage == &scene ? finalLayout : VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    if (layout == VK_IMAGE_LAYOUT_GENERAL) return;
    // After every use of it in this frame, before the host writes it again (once the slot's
    // fence is waited for). The passes that wrote it made their writes available as they ended;
    // the uses since are reads.
    vk::transitionImage(cmd, scene.image, VK_IMAGE_ASPECT_COLOR_BIT,
                        {layout, VK_IMAGE_LAYOUT_GENERAL,
                         VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                             VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                         VK_PIPELINE_STAGE_HOST_BIT, 0, VK_ACCESS_HOST_WRITE_BIT});
}

void Renderer::setEffectEnabled(size_t index, bool enabled) {
    waitForFramesInFlight();  // the chain's bindings change
    post_.setEnabled(index, enabled);
    post_.bindTargets(targets_, ring_);
}

void Renderer::editChain(const ChainEdit& edit) {
    const std::string refusal = chainEditRefusal(edit, post_.size());
    if (!refusal.empty()) throw Error(refusal);
    waitForFramesInFlight();  // they use the chain's pipelines
    if (edit.kind != ChainEdit::Kind::Append) {
        post_.edit(edit, std::nullopt);
    } else {
        LoadedProgram added = loader_.loadEffect({EffectEntry::Kind::Named, edit.builtin});
        if (const auto why =
                depthNotKept(edit.builtin, added.binary, targets_, "restart with it in the chain"))
            throw Error(*why);
        post_.edit(edit, ChainEffect{std::move(added.binary), edit.builtin, added.reloadKey});
    }
    post_.bindTargets(targets_, ring_);
}

std::vector<uint32_t> Renderer::sampleChoices() const {
    std::vector<uint32_t> choices = supportedSampleCountList(*device_);
    if (keepDepth_)
        std::erase_if(choices, [&](uint32_t n) {
            return !resolvesDepth(static_cast<VkSampleCountFlagBits>(n), *device_);
        });
    return choices;
}

void Renderer::setSamples(VkSampleCountFlagBits samples) {
    if (samples == scenePass_.samples()) return;
    if (keepDepth_) checkDepthResolve("the post chain", samples, *device_);
    waitForFramesInFlight();  // they use the scene pass and its targets
    scenePass_ = ScenePass(*device_, chooseDepthFormat(*device_, keepDepth_), samples, keepDepth_);
    sceneDraws_.setScenePass(scenePass_.renderPass(), samples);
    resize(targets_.extent);
}

void Renderer::reloadChangedShaders() {
    std::vector<ProgramLoader::Reload> reloads = loader_.poll();
    if (reloads.empty()) return;
    // The frames in flight still use the old pipelines and descriptor sets.
    const auto waitStart = std::chrono::steady_clock::now();
    waitForFramesInFlight();
    const double waitMs = msSince(waitStart);
    auto figures = [&](double compileMs, double pipelineMs) {
        char text[160];
        std::snprintf(text, sizeof text,
                      " in %.1f ms (compile %.1f ms, wait for the GPU %.1f ms, pipeline %.1f ms)",
                      compileMs + waitMs + pipelineMs, compileMs, waitMs, pipelineMs);
        return std::string(text);
    };
    bool rebind = false;
    for (ProgramLoader::Reload& r : reloads) {
        const std::string name = r.binary.name;
        const std::optional<size_t> effect = post_.withReloadKey(r.reloadKey);
        if (!effect) {
            if (std::find(sceneReloadKeys_.begin(), sceneReloadKeys_.end(), r.reloadKey) ==
                sceneReloadKeys_.end())
                continue;
            const auto t0 = std::chrono::steady_clock::now();
            try {
                sceneDraws_.replaceProgram(std::move(r.binary));
                if (hostSky_ && name == "skybox") {
                    noteSkyProgram(false);
                    // The frames in flight were waited for; a frame still read in place goes.
                    if (skyOnHost(0)) {
                        hostSkyLayouts();
                        ++imagesGeneration_;
                    }
                }
            } catch (const std::exception& e) {
                log_->error("program " + name + ": " + e.what() +
                            "; the last good version keeps running");
                continue;
            }
            log_->info("reloaded " + name + figures(r.compileMs, msSince(t0)));
            continue;
        }
        if (const auto why =
                depthNotKept(name, r.binary, targets_,
                             "restart to use it. The last good version keeps running")) {
            log_->error(*why);
            continue;
        }
        const auto t0 = std::chrono::steady_clock::now();
        std::string unfilled;
        try {
            unfilled = post_.replaceProgram(*effect, std::move(r.binary));
        } catch (const std::exception& e) {
            log_->error("effect " + name + ": " + e.what() +
                        "; the last good version keeps running");
            continue;
        }
        rebind = true;
        log_->info("reloaded " + name + figures(r.compileMs, msSince(t0)));
        if (!unfilled.empty()) log_->warning(unfilledWarning(post_.label(*effect), unfilled));
    }
    if (rebind) post_.bindTargets(targets_, ring_);
}

const vk::Image& Renderer::record(const Frame& frame, const FrameState& state) {
    if (loader_.watching()) reloadChangedShaders();
    const VkCommandBuffer cmd = frame.cmd;
    ring_.beginFrame(frame.slot);

    recordScene(cmd, frame.slot, state);

    // Post-processing chain, one full-screen pass per effect.
    const vk::Image& image = post_.record(cmd, ring_, targets_, frame.slot, state);

    // The overlay over the result: effects never touch it.
    if (overlay_ && state.overlay)
        overlay_->record(cmd, frame.slot, ring_, image, targets_.extent, *state.overlay);
    return image;
}

}  // namespace crystals
