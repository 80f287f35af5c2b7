#include "render/passes/overlay_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <imgui.h>

#include "core/error.hpp"
#include "render/gl_conventions.hpp"
#include "render/passes/color_pass.hpp"
#include "vk/check.hpp"
#include "vk/pipeline.hpp"
#include "vk/sampler.hpp"

namespace crystals {
namespace {

static_assert(sizeof(ImDrawIdx) == 2, "the overlay binds 16-bit indices");

vk::UniqueRenderPass createOverlayPass(const vk::Device& device) {
    // Drawn over the finished frame: its contents are loaded. The pass that wrote the image
    // (and earlier reads of it: effects, readback, blit) before our blending reads and writes it.
    const VkSubpassDependency entry{
        VK_SUBPASS_EXTERNAL,
        0,
        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
            VK_PIPELINE_STAGE_TRANSFER_BIT,
        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
        VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
        0};
    return createColorPass(device, VK_ATTACHMENT_LOAD_OP_LOAD,
                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, entry);
}

// ImDrawVert's fields by the overlay program's input names.
std::vector<vk::VertexAttribute> overlayAttributes(const GpuProgram& program) {
    std::vector<vk::VertexAttribute> out;
    for (const auto& input : program.reflection().vertexInputs) {
        if (input.name == "position")
            out.push_back({input.location, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, pos)});
        else if (input.name == "texCoord")
            out.push_back({input.location, VK_FORMAT_R32G32_SFLOAT, offsetof(ImDrawVert, uv)});
        else if (input.name == "color")
            out.push_back({input.location, VK_FORMAT_R8G8B8A8_UNORM, offsetof(ImDrawVert, col)});
        else
            throw Error("program " + program.name() + ": vertex input " + input.name +
                        " is none of the overlay's position, texCoord, color");
    }
    return out;
}

vk::Image uploadAtlas(const vk::Device& device, vk::CommandPool& uploads,
                      const OverlayAtlas& atlas) {
    if (atlas.width == 0 || atlas.height == 0 ||
        atlas.rgba.size() != size_t(atlas.width) * atlas.height * 4)
        throw Error("overlay font atlas: expected " + std::to_string(atlas.width) + "x" +
                    std::to_string(atlas.height) + " RGBA texels, got " +
                    std::to_string(atlas.rgba.size()) + " bytes");
    vk::Image image =
        vk::createImage(device, {kColorFormat,
                                 {atlas.width, atlas.height},
                                 VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
    vk::Buffer staging = vk::createBuffer(device, atlas.rgba.size(),
                                          VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::HostAccess::Write);
    std::memcpy(staging.mapped, atlas.rgba.data(), atlas.rgba.size());
    uploads.submitAndWait([&](VkCommandBuffer cmd) {
        vk::transitionImage(cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                            vk::kUndefinedToTransferDst);
        VkBufferImageCopy copy{};
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        copy.imageExtent = {atlas.width, atlas.height, 1};
        vkCmdCopyBufferToImage(cmd, staging.buffer, image.image,
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
        vk::transitionImage(cmd, image.image, VK_IMAGE_ASPECT_COLOR_BIT,
                            vk::kTransferDstToShaderRead);
    });
    return image;
}

// A host-visible buffer of at least `bytes`, kept while it is large enough.
void ensureCapacity(const vk::Device& device, vk::Buffer& buffer, VkDeviceSize bytes,
                    VkBufferUsageFlags usage) {
    if (buffer.buffer && buffer.size >= bytes) return;
    VkDeviceSize size = 64 * 1024;
    while (size < bytes) size *= 2;
    buffer = vk::createBuffer(device, size, usage, vk::HostAccess::Write);
}

}  // namespace

OverlayPass::OverlayPass(const vk::Device& device, ProgramBinary program, const OverlayAtlas& atlas,
                         vk::CommandPool& uploads, DescriptorPool& pool, const UniformRing& ring,
                         uint32_t framesInFlight)
    : device_(&device),
      renderPass_(createOverlayPass(device)),
      program_(device, std::move(program)),
      atlas_(uploadAtlas(device, uploads, atlas)),
      atlasExtent_{atlas.width, atlas.height},
      // Nearest: the glyphs sit on whole pixels at scale 1, and on lavapipe the overlay's
      // shader runs for every blended pixel: a bilinear fetch there cost a quarter more.
      sampler_(vk::createClampedSampler(device, VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                        0.0f)),
      set_(pool.allocate(program_.setLayout())),
      uniforms_(program_.reflection(), program_.name()),
      geometry_(framesInFlight) {
    vk::PipelineDesc desc;
    desc.vertex = program_.vertex();
    desc.fragment = program_.fragment();
    desc.layout = program_.layout();
    desc.renderPass = renderPass_;
    desc.vertexStride = sizeof(ImDrawVert);
    desc.attributes = overlayAttributes(program_);
    desc.alphaBlend = true;
    pipeline_ = vk::createGraphicsPipeline(device, desc);
    const SamplerBinding samplers[] = {{"fontAtlas", atlas_.view, sampler_}};
    writeProgramSet(device, set_, program_, ring.buffer(), samplers);
}

void OverlayPass::bindTargets(const RenderTargets& targets) {
    size_t i = 0;
    for (const FrameColors& colors : targets.frames)
        for (const vk::Image* image : {&colors.scene, &colors.post[0], &colors.post[1]})
            targets_[i++] = {image->image, createColorFramebuffer(*device_, renderPass_,
                                                                  image->view, targets.extent)};
}

void OverlayPass::upload(Geometry& g, const ImDrawData& data) {
    const VkDeviceSize vertexBytes = VkDeviceSize(data.TotalVtxCount) * sizeof(ImDrawVert);
    const VkDeviceSize indexBytes = VkDeviceSize(data.TotalIdxCount) * sizeof(ImDrawIdx);
    ensureCapacity(*device_, g.vertices, vertexBytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    ensureCapacity(*device_, g.indices, indexBytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    auto* vertices = static_cast<ImDrawVert*>(g.vertices.mapped);
    auto* indices = static_cast<ImDrawIdx*>(g.indices.mapped);
    for (int n = 0; n < data.CmdListsCount; ++n) {
        const ImDrawList& list = *data.CmdLists[n];
        std::memcpy(vertices, list.VtxBuffer.Data, list.VtxBuffer.Size * sizeof(ImDrawVert));
        std::memcpy(indices, list.IdxBuffer.Data, list.IdxBuffer.Size * sizeof(ImDrawIdx));
        vertices += list.VtxBuffer.Size;
        indices += list.IdxBuffer.Size;
    }
}

// The texels of the text runs new this frame, copied into the atlas. Frames still in flight
// may sample it: the barrier waits for their fragment shaders (earlier in submission order).
void OverlayPass::updateAtlas(VkCommandBuffer cmd, Geometry& g,
                              const std::vector<OverlayAtlasUpdate>& updates) {
    if (updates.empty()) return;
    VkDeviceSize bytes = 0;
    for (const OverlayAtlasUpdate& update : updates) {
        const AtlasRect& u = update.where;
        if (u.width == 0 || u.height == 0 || u.x + u.width > atlasExtent_.width ||
            u.y + u.height > atlasExtent_.height ||
            update.rgba.size() != size_t(u.width) * u.height * 4)
            throw Error("overlay: an atlas update of " + std::to_string(u.width) + "x" +
                        std::to_string(u.height) + " texels at " + std::to_string(u.x) + "," +
                        std::to_string(u.y) + " (" + std::to_string(update.rgba.size()) +
                        " bytes) does not fit the " + std::to_string(atlasExtent_.width) + "x" +
                        std::to_string(atlasExtent_.height) + " atlas");
        bytes += update.rgba.size();
    }
    ensureCapacity(*device_, g.atlasTexels, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    std::vector<VkBufferImageCopy> copies;
    copies.reserve(updates.size());
    VkDeviceSize offset = 0;
    for (const auto& [u, rgba] : updates) {
        std::memcpy(static_cast<uint8_t*>(g.atlasTexels.mapped) + offset, rgba.data(), rgba.size());
        VkBufferImageCopy copy{};
        copy.bufferOffset = offset;
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        copy.imageOffset = {int32_t(u.x), int32_t(u.y), 0};
        copy.imageExtent = {u.width, u.height, 1};
        copies.push_back(copy);
        offset += rgba.size();
    }
    vk::transitionImage(cmd, atlas_.image, VK_IMAGE_ASPECT_COLOR_BIT, vk::kShaderReadToTransferDst);
    vkCmdCopyBufferToImage(cmd, g.atlasTexels.buffer, atlas_.image,
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, uint32_t(copies.size()),
                           copies.data());
    vk::transitionImage(cmd, atlas_.image, VK_IMAGE_ASPECT_COLOR_BIT, vk::kTransferDstToShaderRead);
}

void OverlayPass::record(VkCommandBuffer cmd, uint32_t slot, UniformRing& ring,
                         const vk::Image& image, VkExtent2D extent, const OverlayFrame& frame) {
    if (!frame.lists) return;
    const ImDrawData& data = *frame.lists;
    const auto target = std::find_if(targets_.begin(), targets_.end(),
                                     [&](const Target& t) { return t.image == image.image; });
    if (target == targets_.end()) throw Error("overlay: the frame's image is not a render target");
    Geometry& g = geometry_.at(slot);
    updateAtlas(cmd, g, frame.atlasUpdates);
    if (data.TotalVtxCount == 0) return;
    upload(g, data);

    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = renderPass_;
    begin.framebuffer = target->framebuffer;
    begin.renderArea = {{0, 0}, extent};
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    const VkViewport viewport = gl::viewport(extent);
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    // ImGui's pixels run from DisplayPos down; the image's rows run bottom-up (GL's order).
    const glm::vec2 size(data.DisplaySize.x, data.DisplaySize.y);
    uniforms_.set("scale", glm::vec2(2.0f / size.x, -2.0f / size.y));
    uniforms_.set("translate", glm::vec2(-1.0f - data.DisplayPos.x * 2.0f / size.x,
                                         1.0f + data.DisplayPos.y * 2.0f / size.y));
    const uint32_t offset = ring.push(uniforms_.bytes());
    const VkDescriptorSet set = set_;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, program_.layout(), 0, 1, &set, 1,
                            &offset);
    const VkBuffer vertexBuffer = g.vertices.buffer;
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &zero);
    vkCmdBindIndexBuffer(cmd, g.indices.buffer, 0, VK_INDEX_TYPE_UINT16);

    // Pixels per ImGui unit (1 unless the frame is drawn at another size than the panel's).
    const glm::vec2 toPixels(extent.width / size.x, extent.height / size.y);
    int32_t vertexBase = 0;
    uint32_t indexBase = 0;
    for (int n = 0; n < data.CmdListsCount; ++n) {
        const ImDrawList& list = *data.CmdLists[n];
        for (const ImDrawCmd& c : list.CmdBuffer) {
            if (c.UserCallback) continue;  // the panel adds none
            // ImGui's clip rectangle (from the top) as whole pixels; rows count from the bottom.
            const auto clamp = [](float v, uint32_t max) {
                return std::clamp(int32_t(v), int32_t(0), int32_t(max));
            };
            const int32_t left =
                clamp((c.ClipRect.x - data.DisplayPos.x) * toPixels.x, extent.width);
            const int32_t top =
                clamp((c.ClipRect.y - data.DisplayPos.y) * toPixels.y, extent.height);
            const int32_t right =
                clamp(std::ceil((c.ClipRect.z - data.DisplayPos.x) * toPixels.x), extent.width);
            const int32_t bottom =
                clamp(std::ceil((c.ClipRect.w - data.DisplayPos.y) * toPixels.y), extent.height);
            if (right <= left || bottom <= top) continue;
            const VkRect2D scissor{{left, int32_t(extent.height) - bottom},
                                   {uint32_t(right - left), uint32_t(bottom - top)}};
            vkCmdSetScissor(cmd, 0, 1, &scissor);
            vkCmdDrawIndexed(cmd, c.ElemCount, 1, indexBase + c.IdxOffset,
                             vertexBase + int32_t(c.VtxOffset), 0);
        }
        vertexBase += list.VtxBuffer.Size;
        indexBase += uint32_t(list.IdxBuffer.Size);
    }
    vkCmdEndRenderPass(cmd);
}

}  // namespace crystals
