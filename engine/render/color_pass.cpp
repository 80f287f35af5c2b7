#include "render/color_pass.hpp"

#include "render/targets.hpp"
#include "vk/check.hpp"

namespace crystals {

vk::UniqueRenderPass createColorPass(const vk::Device& device, VkAttachmentLoadOp load,
                                     VkImageLayout initial, const VkSubpassDependency& entry) {
    const VkAttachmentDescription attachment{0,
                                             kColorFormat,
                                             VK_SAMPLE_COUNT_1_BIT,
                                             load,
                                             VK_ATTACHMENT_STORE_OP_STORE,
                                             VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                             VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                             initial,
                                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    const VkAttachmentReference color{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &color;
    // Afterwards: the next effect's sampling, or the readback's or the blit's copy.
    const VkSubpassDependency dependencies[2] = {
        entry,
        {0, VK_SUBPASS_EXTERNAL, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
         VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
         VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
         VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT, 0}};
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &attachment;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 2;
    info.pDependencies = dependencies;
    VkRenderPass pass;
    VK_CHECK(vkCreateRenderPass(device, &info, nullptr, &pass));
    return vk::UniqueRenderPass(device, pass);
}

vk::UniqueFramebuffer createColorFramebuffer(const vk::Device& device, VkRenderPass pass,
                                             VkImageView view, VkExtent2D extent) {
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = pass;
    info.attachmentCount = 1;
    info.pAttachments = &view;
    info.width = extent.width;
    info.height = extent.height;
    info.layers = 1;
    VkFramebuffer framebuffer;
    VK_CHECK(vkCreateFramebuffer(device, &info, nullptr, &framebuffer));
    return vk::UniqueFramebuffer(device, framebuffer);
}

}  // namespace crystals
