// The render pass of the post chain's effects and of the overlay: one colour attachment
// (kColorFormat, one sample, stored and left SHADER_READ_ONLY_OPTIMAL for the next effect, the
// readback or the blit), one subpass.
#pragma once

#include "vk/device.hpp"
#include "vk/handle.hpp"

namespace crystals {

// `load` and `initial`: the attachment's load op and initial layout; `entry`: the dependency
// on the passes before (its srcSubpass VK_SUBPASS_EXTERNAL, dstSubpass 0).
vk::UniqueRenderPass createColorPass(const vk::Device& device, VkAttachmentLoadOp load,
                                     VkImageLayout initial, const VkSubpassDependency& entry);

// A framebuffer of `pass` over the one image `view` of size `extent`.
vk::UniqueFramebuffer createColorFramebuffer(const vk::Device& device, VkRenderPass pass,
                                             VkImageView view, VkExtent2D extent);

}  // namespace crystals
