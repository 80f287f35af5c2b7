// The profile file: one setting per line, `KEY VALUE...`, `#` to the end of a line a comment.
// Numbers are decimal or 0x hexadecimal; tests/device_profiles/README.md lists every key.
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "profile.hpp"

namespace device_profile {
namespace {

struct Line {
    const std::string& path;
    int number;
    std::string key;
    std::vector<std::string> words;

    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(path + ":" + std::to_string(number) + ": " + key + ": " + what);
    }
    void expect(size_t n, const char* form) const {
        if (words.size() != n) fail(std::string("expected ") + form);
    }
    uint64_t number64(size_t i) const {
        if (i >= words.size()) fail("missing value " + std::to_string(i + 1));
        char* end = nullptr;
        const uint64_t v = std::strtoull(words[i].c_str(), &end, 0);
        if (words[i].empty() || *end) fail("\"" + words[i] + "\" is not a number");
        return v;
    }
    uint32_t number32(size_t i) const { return static_cast<uint32_t>(number64(i)); }
    std::string rest() const {
        std::string text;
        for (const std::string& w : words) text += (text.empty() ? "" : " ") + w;
        return text;
    }
};

uint32_t parseVersion(const Line& line) {
    line.expect(1, "MAJOR.MINOR.PATCH");
    unsigned major = 0, minor = 0, patch = 0;
    if (std::sscanf(line.words[0].c_str(), "%u.%u.%u", &major, &minor, &patch) != 3)
        line.fail("expected MAJOR.MINOR.PATCH");
    return VK_MAKE_API_VERSION(0, major, minor, patch);
}

std::array<uint8_t, VK_UUID_SIZE> parseUuid(const Line& line) {
    line.expect(1, "32 hexadecimal digits");
    const std::string& hex = line.words[0];
    if (hex.size() != 2 * VK_UUID_SIZE) line.fail("expected 32 hexadecimal digits");
    std::array<uint8_t, VK_UUID_SIZE> uuid{};
    for (size_t i = 0; i < VK_UUID_SIZE; ++i) {
        char* end = nullptr;
        const std::string byte = hex.substr(2 * i, 2);
        uuid[i] = static_cast<uint8_t>(std::strtoul(byte.c_str(), &end, 16));
        if (*end) line.fail("\"" + byte + "\" is not hexadecimal");
    }
    return uuid;
}

VkPhysicalDeviceType parseType(const Line& line) {
    line.expect(1, "discrete, integrated, virtual, cpu or other");
    const std::string& t = line.words[0];
    if (t == "discrete") return VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU;
    if (t == "integrated") return VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU;
    if (t == "virtual") return VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU;
    if (t == "cpu") return VK_PHYSICAL_DEVICE_TYPE_CPU;
    if (t == "other") return VK_PHYSICAL_DEVICE_TYPE_OTHER;
    line.fail("expected discrete, integrated, virtual, cpu or other");
}

void parseLimit(const Line& line, Profile& p) {
    if (line.words.size() < 2) line.fail("expected NAME VALUE...");
    LimitSetting s{line.words[0], {}};
    for (size_t i = 1; i < line.words.size(); ++i) {
        char* end = nullptr;
        s.values.push_back(std::strtod(line.words[i].c_str(), &end));
        if (*end) line.fail("\"" + line.words[i] + "\" is not a number");
    }
    VkPhysicalDeviceLimits probe{};
    if (!applyLimit(probe, s)) line.fail("no limit " + s.name + " with that many values");
    p.limits.push_back(s);
}

void parseMemory(const Line& line, Profile& p) {
    VkPhysicalDeviceMemoryProperties& m = p.memory;
    if (line.key == "heap") {
        line.expect(2, "SIZE FLAGS");
        if (m.memoryHeapCount == VK_MAX_MEMORY_HEAPS) line.fail("too many heaps");
        m.memoryHeaps[m.memoryHeapCount++] = {line.number64(0), line.number32(1)};
    } else {
        line.expect(2, "HEAP FLAGS");
        if (m.memoryTypeCount == VK_MAX_MEMORY_TYPES) line.fail("too many memory types");
        if (line.number32(0) >= m.memoryHeapCount) line.fail("no such heap (heaps come first)");
        m.memoryTypes[m.memoryTypeCount++] = {line.number32(1), line.number32(0)};
    }
}

void parseQueueFamily(const Line& line, Profile& p) {
    line.expect(7, "FLAGS COUNT TIMESTAMP_BITS GRANULARITY_W H D present|no-present");
    QueueFamily f;
    f.properties.queueFlags = line.number32(0);
    f.properties.queueCount = line.number32(1);
    f.properties.timestampValidBits = line.number32(2);
    f.properties.minImageTransferGranularity = {line.number32(3), line.number32(4),
                                                line.number32(5)};
    if (line.words[6] != "present" && line.words[6] != "no-present")
        line.fail("expected present or no-present last");
    f.present = line.words[6] == "present";
    p.queueFamilies.push_back(f);
}

bool parseSurface(const Line& line, Profile& p) {
    SurfaceProfile& s = p.surface;
    if (line.key == "surface-images") {
        line.expect(2, "MIN MAX (MAX 0: no limit)");
        s.minImageCount = line.number32(0);
        s.maxImageCount = line.number32(1);
    } else if (line.key == "surface-extent") {
        line.expect(1, "window or current");
        if (line.words[0] != "window" && line.words[0] != "current")
            line.fail("expected window or current");
        s.extentFromWindow = line.words[0] == "window";
    } else if (line.key == "surface-format") {
        line.expect(2, "FORMAT COLOR_SPACE");
        s.formats.push_back({VkFormat(line.number32(0)), VkColorSpaceKHR(line.number32(1))});
    } else if (line.key == "present-mode") {
        line.expect(1, "MODE");
        s.presentModes.push_back(VkPresentModeKHR(line.number32(0)));
    } else {
        return false;
    }
    return true;
}

bool parsePortability(const Line& line, Profile& p) {
    if (line.key == "portability-feature") {
        line.expect(1, "NAME");
        VkBool32* f = portabilityFeature(p.portability.features, line.words[0]);
        if (!f) line.fail("no portability-subset feature " + line.words[0]);
        *f = VK_TRUE;
    } else if (line.key == "portability-vertex-stride-alignment") {
        line.expect(1, "BYTES");
        p.portability.vertexStrideAlignment = line.number32(0);
    } else {
        return false;
    }
    return true;
}

void parseLine(const Line& line, Profile& p) {
    const std::string& k = line.key;
    if (k == "name")
        p.name = line.rest();
    else if (k == "vendor-id")
        p.vendorID = (line.expect(1, "ID"), line.number32(0));
    else if (k == "device-id")
        p.deviceID = (line.expect(1, "ID"), line.number32(0));
    else if (k == "api-version")
        p.apiVersion = parseVersion(line);
    else if (k == "driver-version")
        p.driverVersion = (line.expect(1, "N"), line.number32(0));
    else if (k == "device-type")
        p.type = parseType(line);
    else if (k == "pipeline-cache-uuid")
        p.pipelineCacheUUID = parseUuid(line);
    else if (k == "driver-id")
        p.driverID = VkDriverId((line.expect(1, "ID"), line.number32(0)));
    else if (k == "driver-name")
        p.driverName = line.rest();
    else if (k == "driver-info")
        p.driverInfo = line.rest();
    else if (k == "limit")
        parseLimit(line, p);
    else if (k == "feature") {
        line.expect(1, "NAME");
        const int i = featureIndex(line.words[0]);
        if (i < 0) line.fail("no VkPhysicalDeviceFeatures member " + line.words[0]);
        p.features[i] = VK_TRUE;
    } else if (k == "extension") {
        line.expect(2, "NAME SPEC_VERSION");
        p.extensions[line.words[0]] = line.number32(1);
    } else if (k == "format") {
        line.expect(4, "FORMAT LINEAR OPTIMAL BUFFER");
        p.formats[VkFormat(line.number32(0))] = {line.number32(1), line.number32(2),
                                                 line.number32(3)};
    } else if (k == "heap" || k == "memory-type")
        parseMemory(line, p);
    else if (k == "buffer-memory-types")
        p.bufferMemoryTypes = line.number32(0);
    else if (k == "image-memory-types")
        p.imageMemoryTypes = line.number32(0);
    else if (k == "queue-family")
        parseQueueFamily(line, p);
    else if (!parseSurface(line, p) && !parsePortability(line, p))
        line.fail("unknown key");
}

}  // namespace

Profile readProfile(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot be read");
    Profile p;
    p.path = path;
    std::string text;
    for (int number = 1; std::getline(in, text); ++number) {
        text = text.substr(0, text.find('#'));
        std::istringstream words(text);
        std::string key;
        if (!(words >> key)) continue;
        Line line{path, number, key, {}};
        for (std::string w; words >> w;) line.words.push_back(w);
        parseLine(line, p);
    }
    if (p.name.empty()) throw std::runtime_error(path + ": no name line");
    if (p.queueFamilies.empty()) throw std::runtime_error(path + ": no queue-family line");
    if (p.memory.memoryTypeCount == 0) throw std::runtime_error(path + ": no memory-type line");
    p.portability.offered = p.extensions.count("VK_KHR_portability_subset") != 0;
    return p;
}

}  // namespace device_profile
