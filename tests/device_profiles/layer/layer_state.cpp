#include "layer_state.hpp"

#include <cstring>

namespace device_profile {

State& state() {
    static State s;  // the loader may call in before any static initialiser order holds
    return s;
}

InstanceNext& instanceNext(void* k) {
    std::lock_guard lock(state().mutex);
    return state().instances.at(k);
}

DeviceState& deviceState(void* k) {
    std::lock_guard lock(state().mutex);
    return state().devices.at(k);
}

const Profile& profile() {
    return *state().profile;
}

bool emulates(VkPhysicalDevice physical) {
    State& s = state();
    std::lock_guard lock(s.mutex);
    if (!s.profile) return false;
    auto found = s.isLavapipe.find(physical);
    if (found != s.isLavapipe.end()) return found->second;
    VkPhysicalDeviceProperties real{};
    instanceNext(key(physical)).GetPhysicalDeviceProperties(physical, &real);
    const bool lavapipe = std::strstr(real.deviceName, "llvmpipe") != nullptr;
    s.isLavapipe[physical] = lavapipe;
    return lavapipe;
}

void reject(const char* call, const std::string& rule) {
    std::fprintf(stderr, "device profile: %s: %s (%s)\n", call, rule.c_str(),
                 state().profile ? state().profile->name.c_str() : "no profile");
    std::fflush(stderr);
}

}  // namespace device_profile
