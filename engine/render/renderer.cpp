#include "render/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "assets/asset_source.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "scene/scene.hpp"
#include "vk/check.hpp"

namespace crystals {
namespace {

constexpr VkDeviceSize kUniformBytesPerFrame = 64 * 1024;

std::vector<MeshData> loadSceneMeshes(const AssetSource& assets) {
    std::vector<MeshData> meshes;
    auto load = [&](std::string_view entry) {
        std::string name(entry);
        meshes.push_back(parseObj(asText(assets.get(name)), assets.origin(name) + ":" + name));
    };
    for (const auto& crystal : kCrystals) load(crystal.mesh);
    load(kSkyboxMesh);  // kSkyboxMeshIndex
    return meshes;
}

std::vector<LoadedProgram> loadChain(ProgramLoader& loader, const RendererConfig& config) {
    std::vector<EffectEntry> chain = config.chain;
    if (chain.empty())
        for (const std::string& name : config.effects)
            chain.push_back({EffectEntry::Kind::Named, name});
    std::vector<LoadedProgram> loaded;
    for (const EffectEntry& entry : chain) loaded.push_back(loader.loadEffect(entry));
    return loaded;
}

std::vector<std::string> labelsOf(const RendererConfig& config, size_t count) {
    std::vector<std::string> labels;
    for (size_t i = 0; i < count; ++i)
        labels.push_back(i < config.effects.size() ? config.effects[i]
                                                   : "effect " + std::to_string(i + 1));
    return labels;
}

// Under MSAA the depth is resolved by the scene pass (VK_KHR_depth_stencil_resolve).
void checkDepthResolve(const std::string& user, VkSampleCountFlagBits samples,
                       const vk::Device& device) {
    if (samples != VK_SAMPLE_COUNT_1_BIT && !device.depthResolve())
        throw Error(user + ": depthTexture with " + std::to_string(int(samples)) +
                    " samples per pixel" +
                    " needs a depth resolve (Vulkan 1.2 or "
                    "VK_KHR_depth_stencil_resolve), which " +
                    device.properties().deviceName +
                    " does not offer; depthTexture needs single-sampled rendering there");
}

bool declaresDepth(const std::vector<LoadedProgram>& chain, VkSampleCountFlagBits samples,
                   const vk::Device& device) {
    const auto user = std::find_if(chain.begin(), chain.end(), [](const LoadedProgram& p) {
        return p.binary.reflection.findSampler("depthTexture") != nullptr;
    });
    if (user == chain.end()) return false;
    checkDepthResolve("effect " + user->binary.name, samples, device);
    return true;
}

std::vector<ProgramBinary> takeBinaries(std::vector<LoadedProgram>& chain) {
    std::vector<ProgramBinary> binaries;
    for (LoadedProgram& p : chain) binaries.push_back(std::move(p.binary));
    return binaries;
}

std::vector<int> slotsOf(const std::vector<LoadedProgram>& chain) {
    std::vector<int> slots;
    for (const LoadedProgram& p : chain) slots.push_back(p.slot);
    return slots;
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

VkSampleCountFlagBits chooseSampleCount(const vk::Device& device, uint32_t requested) {
    const VkSampleCountFlags supported = device.framebufferSampleCounts();
    uint32_t chosen = 1;
    for (uint32_t n = 1; n <= requested && n <= 64; n *= 2)
        if (supported & n) chosen = n;
    return static_cast<VkSampleCountFlagBits>(chosen);
}

std::vector<uint32_t> supportedSampleCountList(const vk::Device& device) {
    const VkSampleCountFlags supported = device.framebufferSampleCounts();
    std::vector<uint32_t> counts;
    for (uint32_t n = 1; n <= 64; n *= 2)
        if (supported & n) counts.push_back(n);
    return counts;
}

std::string supportedSampleCounts(const vk::Device& device) {
    std::string counts;
    for (uint32_t n : supportedSampleCountList(device))
        counts += (counts.empty() ? "" : ", ") + std::to_string(n);
    return counts;
}

void checkExtent(const vk::Device& device, VkExtent2D extent) {
    const auto& limits = device.properties().limits;
    const uint32_t maxW = std::min(limits.maxImageDimension2D, limits.maxFramebufferWidth);
    const uint32_t maxH = std::min(limits.maxImageDimension2D, limits.maxFramebufferHeight);
    if (extent.width == 0 || extent.height == 0 || extent.width > maxW || extent.height > maxH)
        throw Error(std::to_string(extent.width) + "x" + std::to_string(extent.height) + ": " +
                    device.properties().deviceName + " renders from 1x1 up to " +
                    std::to_string(maxW) + "x" + std::to_string(maxH));
}

Renderer::Renderer(const vk::Device& device, const AssetSource& assets,
                   const RendererConfig& config)
    : device_(&device),
      log_(config.log ? config.log : &fallbackLog_),
      loader_(assets, config.shaderDir, *log_),
      chain_(loadChain(loader_, config)),
      postSlots_(slotsOf(chain_)),
      labels_(labelsOf(config, chain_.size())),
      keepDepth_(declaresDepth(chain_, config.samples, device)),
      scene_{loader_.loadBuiltin("crystal"), loader_.loadBuiltin("skybox")},
      sceneSlots_(slotsOf(scene_)),
      uploadPool_(device, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT),
      ring_(device, kUniformBytesPerFrame, kFramesInFlight),
      descriptors_(device, 64),
      meshes_(device, uploadPool_, loadSceneMeshes(assets)),
      cubemap_(loadCubemap(device, uploadPool_, assets)),
      scenePass_(device, chooseDepthFormat(device, keepDepth_), config.samples, keepDepth_),
      sceneDraws_(device, std::move(scene_[0].binary), std::move(scene_[1].binary),
                  scenePass_.renderPass(), config.samples, cubemap_, descriptors_, ring_),
      post_(device, takeBinaries(chain_), descriptors_, uploadPool_) {
    chain_.clear();
    scene_.clear();
    post_.setUniforms(config.uniforms, labels_);
    // Always the archive's program: --shader-dir covers the scene and the effects.
    if (config.overlayAtlas)
        overlay_.emplace(device, loadProgram(assets, "overlay"), *config.overlayAtlas, uploadPool_,
                         descriptors_, ring_, kFramesInFlight);
    resize(config.extent);
}

void Renderer::resize(VkExtent2D extent) {
    checkExtent(*device_, extent);
    targets_ = createTargets(*device_, extent, scenePass_.samples(),
                             chooseDepthFormat(*device_, keepDepth_), keepDepth_);
    scenePass_.bindTargets(targets_);
    post_.bindTargets(targets_, ring_);
    if (overlay_) overlay_->bindTargets(targets_);
}

void Renderer::setEffectEnabled(size_t index, bool enabled) {
    post_.setEnabled(index, enabled);
    post_.bindTargets(targets_, ring_);
}

void Renderer::editChain(const ChainEdit& edit) {
    const std::string refusal = chainEditRefusal(edit, post_.size());
    if (!refusal.empty()) throw Error(refusal);
    if (edit.kind != ChainEdit::Kind::Append) {
        post_.edit(edit, std::nullopt);
        applyChainEdit(postSlots_, edit);
        applyChainEdit(labels_, edit);
    } else {
        LoadedProgram added = loader_.loadEffect({EffectEntry::Kind::Named, edit.builtin});
        if (added.binary.reflection.findSampler("depthTexture") && !targets_.depthSampled)
            throw Error("effect " + edit.builtin +
                        ": depthTexture was not declared at start-up, so the scene depth is not "
                        "kept; restart with it in the chain");
        post_.edit(edit, std::move(added.binary));
        postSlots_.push_back(added.slot);
        labels_.push_back(edit.builtin);
    }
    post_.bindTargets(targets_, ring_);
}

std::vector<uint32_t> Renderer::sampleChoices() const {
    if (keepDepth_ && !device_->depthResolve()) return {1};
    return supportedSampleCountList(*device_);
}

void Renderer::setSamples(VkSampleCountFlagBits samples) {
    if (samples == scenePass_.samples()) return;
    if (keepDepth_) checkDepthResolve("the post chain", samples, *device_);
    scenePass_ = ScenePass(*device_, chooseDepthFormat(*device_, keepDepth_), samples, keepDepth_);
    sceneDraws_.setScenePass(scenePass_.renderPass(), samples);
    resize(targets_.extent);
}

void Renderer::reloadChangedShaders() {
    std::vector<ProgramLoader::Reload> reloads = loader_.poll();
    if (reloads.empty()) return;
    // The frames in flight still use the old pipelines and descriptor sets.
    const auto waitStart = std::chrono::steady_clock::now();
    VK_CHECK(vkDeviceWaitIdle(*device_));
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
        const auto at = std::find(postSlots_.begin(), postSlots_.end(), r.slot);
        if (at == postSlots_.end()) {
            if (std::find(sceneSlots_.begin(), sceneSlots_.end(), r.slot) == sceneSlots_.end())
                continue;
            const auto t0 = std::chrono::steady_clock::now();
            try {
                sceneDraws_.replaceProgram(std::move(r.binary));
            } catch (const std::exception& e) {
                log_->error("program " + name + ": " + e.what() +
                            "; the last good version keeps running");
                continue;
            }
            log_->info("reloaded " + name + figures(r.compileMs, msSince(t0)));
            continue;
        }
        if (r.binary.reflection.findSampler("depthTexture") && !targets_.depthSampled) {
            log_->error("effect " + name +
                        ": depthTexture was not declared at start-up, so the scene depth is not "
                        "kept; restart to use it. The last good version keeps running");
            continue;
        }
        const auto t0 = std::chrono::steady_clock::now();
        try {
            post_.replaceProgram(static_cast<size_t>(at - postSlots_.begin()), std::move(r.binary));
        } catch (const std::exception& e) {
            log_->error("effect " + name + ": " + e.what() +
                        "; the last good version keeps running");
            continue;
        }
        rebind = true;
        log_->info("reloaded " + name + figures(r.compileMs, msSince(t0)));
    }
    if (rebind) post_.bindTargets(targets_, ring_);
}

const vk::Image& Renderer::record(VkCommandBuffer cmd, uint32_t slot, const FrameState& state) {
    if (loader_.watching()) reloadChangedShaders();
    ring_.beginFrame(slot);

    // Scene pass: crystals, then the skybox behind them.
    scenePass_.begin(cmd, targets_.extent);
    sceneDraws_.record(cmd, ring_, meshes_, state);
    vkCmdEndRenderPass(cmd);

    // Post-processing chain, one full-screen pass per effect.
    const vk::Image& image = post_.record(cmd, ring_, targets_, state);

    // The overlay over the result: effects never touch it.
    if (overlay_ && state.overlay)
        overlay_->record(cmd, slot, ring_, image, targets_.extent, *state.overlay);
    return image;
}

}  // namespace crystals
