// One frame in flight, a slot of render/frame_ring.hpp: a command pool of its own with one
// command buffer, and the fence its last submission signals. A frame waits for the slot's previous
// one, resets the fence and the whole pool (cheaper for a driver than resetting buffers one by one,
// as the best-practices layer advises), records, and submits.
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
    // The fence starts signalled: nothing runs.
    explicit FrameSlot(const vk::Device& device);

    // Waits until the GPU is done with the slot's last submission.
    void wait() const;
    // Waits, then resets the fence and the pool and begins recording a one-time submission
    // into the command buffer.
    VkCommandBuffer begin();

    // Ends recording and submits to the device's queue; the fence is signalled when it is done.
    void submit(const SubmitSemaphores& semaphores = {});

  private:
    const vk::Device* device_;
    vk::CommandPool pool_;  // before the buffer it holds
    VkCommandBuffer cmd_;
    vk::UniqueFence done_;
};

// For FrameRing's destructor: waits until the device is idle (nothing may be destroyed while
// the GPU still runs a frame); a failure is logged, not thrown.
void waitIdleLogged(const vk::Device& device) noexcept;

}  // namespace crystals
