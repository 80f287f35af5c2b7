#include "output.hpp"

#include <cerrno>
#include <cstdio>
#include <string>
#include <system_error>

namespace assetgen {
namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path,
                       const std::string& why) {
    throw OutputError("cannot " + what + " \"" + path.string() + "\": " + why);
}

std::string errnoText(int error) {
    return std::generic_category().message(error);
}

}  // namespace

void makeFolder(const std::filesystem::path& folder) {
    std::error_code error;
    std::filesystem::create_directories(folder, error);
    if (error) fail("create the folder", folder, error.message());
    if (!std::filesystem::is_directory(folder, error))
        fail("create the folder", folder, "not a folder");
}

void writeFileAtomic(const std::filesystem::path& path, std::string_view bytes) {
    std::filesystem::path temp = path;
    temp += ".tmp";
    std::FILE* file = std::fopen(temp.c_str(), "wb");
    if (file == nullptr) fail("write", path, errnoText(errno));
    const size_t written = std::fwrite(bytes.data(), 1, bytes.size(), file);
    const int writeError = written == bytes.size() ? 0 : (errno != 0 ? errno : EIO);
    const bool closed = std::fclose(file) == 0;
    const int closeError = closed ? 0 : errno;
    if (writeError != 0 || !closed) {
        std::remove(temp.c_str());
        fail("write", path, errnoText(writeError != 0 ? writeError : closeError));
    }
    std::error_code error;
    std::filesystem::rename(temp, path, error);
    if (error) {
        std::remove(temp.c_str());
        fail("write", path, error.message());
    }
}

}  // namespace assetgen
