# volk opens the loader at run time (loader.cpp), so nothing links libvulkan itself.
crystals_add_layer(vk
  SOURCES
    loader.cpp
    check.cpp
    instance.cpp
    validation_allowlist.cpp
    physical_device.cpp
    driver_identity.cpp
    device.cpp
    memory_block.cpp
    allocator.cpp
    memory.cpp
    huge_pages.cpp
    commands.cpp
    sync.cpp
    pipeline.cpp
    render_pass.cpp
    pipeline_cache.cpp
    sampler.cpp
    swapchain.cpp
  LAYERS core
  PUBLIC_LIBS volk)
