// The pipeline cache kept between runs (docs/portability.md#pipeline-cache): one file per device
// and driver, $XDG_CACHE_HOME/crystals/pipelines-VENDOR-DEVICE-UUID.bin (~/.cache when
// XDG_CACHE_HOME is unset or not absolute), read before the device is made and written at exit
// when it changed. Nothing about it is an error: a file that cannot be used is ignored, and one
// that cannot be written is left, each with one warning naming the file and why.
#pragma once

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/log.hpp"
#include "core/non_copyable.hpp"
#include "vk/device.hpp"

namespace crystals {

// A cache file is at most this big, read or written. Ours holds a few dozen pipelines (the
// scene's two per MSAA count, one per effect, the overlay's, and each hot reload's new
// versions); drivers keep tens to hundreds of KiB per pipeline, so a few MiB in practice. The
// cap bounds what a start reads into memory, whatever lies at that name.
inline constexpr std::uint64_t kPipelineCacheMaxBytes = 32u << 20;

// The folder of the cache files: XDG_CACHE_HOME/crystals when that is an absolute path, else
// HOME/.cache/crystals; nullopt when neither is absolute (either may be null: unset).
std::optional<std::filesystem::path> pipelineCacheFolder(const char* xdgCacheHome,
                                                         const char* home);
// "pipelines-10005-0-UUID.bin": vendor and device ID in hex, the pipelineCacheUUID's 32 digits.
std::string pipelineCacheFileName(const VkPhysicalDeviceProperties& device);

class PipelineCacheFile {
  public:
    // Reads the device's file unless `enabled` is false (--no-pipeline-cache), from the folder
    // the environment gives.
    PipelineCacheFile(bool enabled, const VkPhysicalDeviceProperties& device, const Log& log);

    // For vk::Device: what was read (empty for a new cache); nullopt when the cache is off.
    std::optional<std::span<const std::byte>> initialData() const;
    // Writes the device's cache (temporary file, then rename) when it differs from what was
    // read. A failure is a warning; it never throws.
    void save(const vk::Device& device) const noexcept;

  private:
    // The file's bytes; nullopt when there is none, or (with a warning) it cannot be read.
    std::optional<std::vector<std::byte>> read() const;
    std::string ignoredText() const;  // the start of a warning that the file is ignored

    const Log* log_;
    bool enabled_;
    std::optional<std::filesystem::path> path_;  // nullopt: no folder to keep it in
    std::vector<std::byte> loaded_;
};

// Saves `file` from `device` when it goes out of scope, unless an exception is on its way: a
// run that ended, by its end or by a signal, keeps what it compiled. Made after the device.
class PipelineCacheSave : NonMovable {
  public:
    PipelineCacheSave(const PipelineCacheFile& file, const vk::Device& device)
        : file_(file), device_(device) {}
    ~PipelineCacheSave() {
        if (std::uncaught_exceptions() == exceptions_) file_.save(device_);
    }

  private:
    const PipelineCacheFile& file_;
    const vk::Device& device_;
    int exceptions_ = std::uncaught_exceptions();
};

}  // namespace crystals
