#include "render/passes/color_pass.hpp"

#include "render/targets.hpp"
#include "vk/render_pass.hpp"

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
    return vk::createRenderPass(device, {&attachment, 1}, subpass, dependencies);
}

vk::UniqueFramebuffer createColorFramebuffer(const vk::Device& device, VkRenderPass pass,
                                             VkImageView view, VkExtent2D extent) {
    return vk::createFramebuffer(device, pass, {&view, 1}, extent);
}

}  // namespace crystals
