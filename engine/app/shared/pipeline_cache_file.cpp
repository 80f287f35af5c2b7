#include "app/shared/pipeline_cache_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>

#include "core/errno_text.hpp"
#include "files/error.hpp"
#include "files/output.hpp"
#include "files/read.hpp"

namespace crystals {
namespace {

std::string quoted(const std::filesystem::path& path) {
    std::string text(1, '"');  // appended, not "\"" + ...: GCC 12 warns wrongly (-Wrestrict)
    text += path.string();
    text += '"';
    return text;
}

std::string bytes(size_t size) {
    return std::to_string(size) + " bytes";
}

// mkdir -p with the mode the XDG spec asks for (0700); "FOLDER: CAUSE" when it cannot.
std::optional<std::string> makeFolders(const std::filesystem::path& folder) {
    std::filesystem::path prefix;
    for (const auto& part : folder) {
        prefix /= part;
        if (::mkdir(prefix.c_str(), 0700) == 0 || errno == EEXIST) continue;
        return quoted(prefix) + ": " + crystals::errnoText(errno);
    }
    struct stat st {};
    if (::stat(folder.c_str(), &st) != 0) return quoted(folder) + ": " + crystals::errnoText(errno);
    if (!S_ISDIR(st.st_mode)) return quoted(folder) + ": not a folder";
    return std::nullopt;
}

// Why a folder that exists is not to be trusted with files a driver parses: another user can
// write in it, or owns it (ssh's rule for ~/.ssh). nullopt when it is ours alone or absent.
std::optional<std::string> untrustedBecause(const std::filesystem::path& folder) {
    struct stat st {};
    if (::stat(folder.c_str(), &st) != 0) return std::nullopt;  // made at exit, mode 0700
    if (st.st_uid != ::geteuid())
        return "it belongs to user " + std::to_string(st.st_uid) + ", not to this one (" +
               std::to_string(::geteuid()) + ")";
    if ((st.st_mode & (S_IWGRP | S_IWOTH)) != 0) {
        char mode[8];
        std::snprintf(mode, sizeof mode, "%04o", unsigned(st.st_mode & 07777));
        return std::string("other users can write in it (mode ") + mode + "; chmod go-w " +
               quoted(folder) + " makes it private)";
    }
    return std::nullopt;
}

}  // namespace

std::optional<std::filesystem::path> pipelineCacheFolder(const char* xdgCacheHome,
                                                         const char* home) {
    // The XDG base directory spec: a relative XDG_CACHE_HOME is invalid and ignored.
    if (xdgCacheHome && std::filesystem::path(xdgCacheHome).is_absolute())
        return std::filesystem::path(xdgCacheHome) / "crystals";
    if (home && std::filesystem::path(home).is_absolute())
        return std::filesystem::path(home) / ".cache" / "crystals";
    return std::nullopt;
}

std::string pipelineCacheFileName(const VkPhysicalDeviceProperties& device) {
    char ids[40];
    std::snprintf(ids, sizeof ids, "pipelines-%x-%x-", device.vendorID, device.deviceID);
    std::string name = ids;
    for (const uint8_t byte : device.pipelineCacheUUID) {
        char digits[3];
        std::snprintf(digits, sizeof digits, "%02x", byte);
        name += digits;
    }
    return name + ".bin";
}

PipelineCacheFile::PipelineCacheFile(bool enabled, const VkPhysicalDeviceProperties& device,
                                     const Log& log)
    : log_(&log), enabled_(enabled) {
    if (!enabled_) {
        log.debug("pipeline cache: off (--no-pipeline-cache)");
        return;
    }
    const auto folder = pipelineCacheFolder(std::getenv("XDG_CACHE_HOME"), std::getenv("HOME"));
    if (!folder) {
        log.warning(
            "pipeline cache off: neither XDG_CACHE_HOME nor HOME is an absolute path, so there is "
            "no folder to keep it in");
        return;
    }
    if (const auto because = untrustedBecause(*folder)) {
        log.warning("pipeline cache off: the folder " + quoted(*folder) +
                    " is not trusted with files the driver parses: " + *because);
        return;
    }
    path_ = *folder / pipelineCacheFileName(device);
    std::optional<std::vector<std::byte>> data = read();
    if (!data) return;
    if (const auto problem = vk::pipelineCacheProblem(*data, device)) {
        log.warning(ignoredText() + *problem);
        return;
    }
    loaded_ = std::move(*data);
    log.info("pipeline cache: read " + quoted(*path_) + " (" + bytes(loaded_.size()) + ")");
}

std::string PipelineCacheFile::ignoredText() const {
    return "pipeline cache " + quoted(*path_) + " ignored (a new one is written at exit): ";
}

std::optional<std::vector<std::byte>> PipelineCacheFile::read() const {
    struct stat st {};
    if (::lstat(path_->c_str(), &st) != 0) {
        if (errno == ENOENT || errno == ENOTDIR)
            log_->debug("pipeline cache: none yet at " + quoted(*path_));
        else
            log_->warning(ignoredText() + crystals::errnoText(errno));
        return std::nullopt;
    }
    // A name crystals made up is never followed: whatever a planted link points to is not read,
    // and the file written at exit replaces the link itself (files::Output::ownFile).
    if (S_ISLNK(st.st_mode)) {
        log_->warning(ignoredText() + "a symbolic link, which crystals never makes there");
        return std::nullopt;
    }
    if (S_ISREG(st.st_mode) && st.st_uid != ::geteuid()) {
        log_->warning(ignoredText() + "it belongs to user " + std::to_string(st.st_uid) +
                      ", not to this one");
        return std::nullopt;
    }
    if (S_ISREG(st.st_mode) && std::uint64_t(st.st_size) > kPipelineCacheMaxBytes) {
        log_->warning(ignoredText() + "too large: " + bytes(size_t(st.st_size)) +
                      ", over the cap of " + bytes(kPipelineCacheMaxBytes));
        return std::nullopt;
    }
    try {
        return files::readRegularFile(*path_, kPipelineCacheMaxBytes);
    } catch (const files::Error& e) {
        log_->warning(ignoredText() + e.cause());
        return std::nullopt;
    }
}

std::optional<std::span<const std::byte>> PipelineCacheFile::initialData() const {
    if (!enabled_) return std::nullopt;
    return std::span<const std::byte>(loaded_);
}

void PipelineCacheFile::save(const vk::Device& device) const noexcept {
    if (!path_) return;
    const std::string notWritten = "pipeline cache " + quoted(*path_) + " not written: ";
    try {
        const std::optional<std::vector<std::byte>> data = device.pipelineCacheData();
        if (!data) return;
        if (*data == loaded_) {
            log_->debug("pipeline cache: unchanged, " + quoted(*path_) + " left as it is");
            return;
        }
        if (data->size() > kPipelineCacheMaxBytes) {
            log_->warning(notWritten + bytes(data->size()) + ", over the cap of " +
                          bytes(kPipelineCacheMaxBytes));
            return;
        }
        if (const auto problem = makeFolders(path_->parent_path())) {
            log_->warning(notWritten + "cannot create the folder " + *problem);
            return;
        }
        files::Output out = files::Output::ownFile(*path_);
        out.write(*data);
        out.commit();
        log_->info("pipeline cache: wrote " + quoted(*path_) + " (" + bytes(data->size()) + ")");
    } catch (const files::Error& e) {
        log_->warning(notWritten + e.cause());
    } catch (const std::exception& e) {
        log_->warning(notWritten + e.what());
    }
}

}  // namespace crystals
