// One frame in flight, as every output stage runs it (render/present, render/readback and so
// window/x11_frames): a command buffer and the fence its last submission signals. A frame
// waits for the slot's previous one, resets the fence and the buffer, records, and submits.
#pragma once

#include "vk/commands.hpp"
#include "vk/sync.hpp"

namespace crystals {

// A semaphore a submission waits for (at `stage`) and one it signals; either may be null.
struct SubmitSemaphores {
    VkSemaphore wait = VK_NULL_HANDLE;
    VkPipelineStageFlags stage = 0;
    VkSemaphore signal = VK_NULL_HANDLE;
};

class FrameSlot {
  public:
    // The command buffer comes from `pool`, which must allow resetting it
    // (VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT). The fence starts signalled: nothing runs.
    FrameSlot(const vk::Device& device, vk::CommandPool& pool);

    // Waits until the GPU is done with the slot's last submission.
    void wait() const;
    // Waits, then resets the fence and the command buffer and begins recording a one-time
    // submission into it.
    VkCommandBuffer begin();

    // Ends recording and submits to the device's queue; the fence is signalled when it is done.
    void submit(const SubmitSemaphores& semaphores = {});

  private:
    const vk::Device* device_;
    VkCommandBuffer cmd_;
    vk::UniqueFence done_;
};

// For the output stages' destructors: waits until the device is idle (nothing may be destroyed
// while the GPU still runs a frame); a failure is logged, not thrown.
void waitIdleLogged(const vk::Device& device) noexcept;

}  // namespace crystals
