// Render passes of one subpass and their framebuffers, as the scene pass and the colour passes
// make them.
#pragma once

#include <span>

#include "vk/device.hpp"
#include "vk/handle.hpp"

namespace crystals::vk {

UniqueRenderPass createRenderPass(const Device& device,
                                  std::span<const VkAttachmentDescription> attachments,
                                  const VkSubpassDescription& subpass,
                                  std::span<const VkSubpassDependency> dependencies);

// A framebuffer of `pass` (or of any pass compatible with it) over `views`, of size `extent`.
UniqueFramebuffer createFramebuffer(const Device& device, VkRenderPass pass,
                                    std::span<const VkImageView> views, VkExtent2D extent);

}  // namespace crystals::vk
