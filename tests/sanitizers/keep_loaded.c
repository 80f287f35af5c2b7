// Preloaded (LD_PRELOAD) into the tests run under the sanitizers: a dlclose that leaves the
// library mapped. The Vulkan loader unloads the driver and the layers in vkDestroyInstance;
// LeakSanitizer reports at exit, when their frames would be "<unknown module>", which no
// suppression can match. Debian's loader (1.3.239) predates its own switch for this,
// VK_LOADER_DISABLE_DYNAMIC_LIBRARY_UNLOADING. See docs/sanitizers.md.
int dlclose(void* handle) {
    (void)handle;
    return 0;
}
