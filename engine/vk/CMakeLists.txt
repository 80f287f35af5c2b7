# The loader is opened at run time (loader.cpp), so nothing links libvulkan itself.
crystals_add_layer(vk
  SOURCES
    loader.cpp
    check.cpp
    instance.cpp
    physical_device.cpp
    device.cpp
    memory.cpp
    commands.cpp
    sync.cpp
    pipeline.cpp
    sampler.cpp
    swapchain.cpp
  LAYERS core
  PUBLIC_LIBS Vulkan::Headers ${CMAKE_DL_LIBS})
target_compile_definitions(crystals_vk PUBLIC VK_NO_PROTOTYPES)
