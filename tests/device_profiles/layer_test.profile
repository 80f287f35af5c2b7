# The profile of device_profiles_layer_test: small, with one of each kind of memory type.
name Crystals Test GPU
vendor-id 0x1234
device-id 0x5678
device-type discrete
api-version 1.1.0
driver-version 42
pipeline-cache-uuid 000102030405060708090a0b0c0d0e0f
driver-id 4
driver-name Test Driver
limit nonCoherentAtomSize 256
limit maxImageDimension2D 4096
limit framebufferColorSampleCounts 5
limit framebufferDepthSampleCounts 5
limit sampledImageColorSampleCounts 5
feature robustBufferAccess
feature samplerAnisotropy   # lavapipe 22.3 has it: offered
extension VK_KHR_swapchain 70
extension VK_KHR_maintenance1 1
extension VK_KHR_portability_subset 1
portability-vertex-stride-alignment 4
portability-feature events
format 37 0x0 0x1 0x0      # R8G8B8A8_UNORM: only sampled
format 44 0x0 0xdd81 0x0   # B8G8R8A8_UNORM: a colour attachment too
heap 1073741824 0x1
heap 1048576 0x0
memory-type 0 0x1          # 0: device-local only
memory-type 1 0x2          # 1: host-visible, not coherent
memory-type 1 0x6          # 2: host-visible, coherent
memory-type 0 0x7          # 3: all three
queue-family 0x7 1 64 1 1 1 no-present
queue-family 0x4 1 64 1 1 1 present
