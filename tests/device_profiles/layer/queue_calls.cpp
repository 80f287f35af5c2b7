// Queues on the emulated device: each (family, index) the application asks for is its own
// handle, so that the validation layer above sees one queue per family (a family that only
// presents is a queue apart), while every one of them is lavapipe's single queue, taken in turn.
#include "layer_calls.hpp"

namespace device_profile {
namespace {

// The driver's queue behind a handle the application holds.
VkQueue real(DeviceState& d, VkQueue queue) {
    std::lock_guard lock(state().mutex);
    for (const auto& [id, alias] : d.aliases)
        if (reinterpret_cast<VkQueue>(alias.get()) == queue) return alias->real;
    return queue;
}

}  // namespace

void GetDeviceQueue(VkDevice device, uint32_t family, uint32_t index, VkQueue* queue) {
    DeviceState& d = deviceState(key(device));
    if (!d.emulated) return d.next.GetDeviceQueue(device, family, index, queue);
    d.next.GetDeviceQueue(device, 0, 0, queue);
    if (family == 0 && index == 0) return;
    std::lock_guard lock(state().mutex);
    auto& alias = d.aliases[(uint64_t(family) << 32) | index];
    if (!alias) alias = std::make_unique<QueueAlias>(QueueAlias{key(device), *queue});
    *queue = reinterpret_cast<VkQueue>(alias.get());
}

VkResult QueueSubmit(VkQueue queue, uint32_t count, const VkSubmitInfo* submits, VkFence fence) {
    DeviceState& d = deviceState(key(queue));
    if (!d.emulated) return d.next.QueueSubmit(queue, count, submits, fence);
    if (!checkFlushed(d, "vkQueueSubmit")) return VK_ERROR_VALIDATION_FAILED_EXT;
    std::lock_guard lock(d.queueMutex);
    return d.next.QueueSubmit(real(d, queue), count, submits, fence);
}

VkResult QueueWaitIdle(VkQueue queue) {
    DeviceState& d = deviceState(key(queue));
    if (!d.emulated) return d.next.QueueWaitIdle(queue);
    std::lock_guard lock(d.queueMutex);
    return d.next.QueueWaitIdle(real(d, queue));
}

VkResult QueuePresentKHR(VkQueue queue, const VkPresentInfoKHR* info) {
    DeviceState& d = deviceState(key(queue));
    if (!d.emulated) return d.next.QueuePresentKHR(queue, info);
    std::lock_guard lock(d.queueMutex);
    return d.next.QueuePresentKHR(real(d, queue), info);
}

}  // namespace device_profile
