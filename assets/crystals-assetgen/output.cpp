#include "output.hpp"

#include <string>
#include <system_error>

#include "files/error.hpp"
#include "files/output.hpp"

namespace assetgen {
namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path,
                       const std::string& why) {
    throw OutputError("cannot " + what + " \"" + path.string() + "\": " + why);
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
    try {
        files::Output out(path);  // the programs' one policy (docs/architecture.md#file-outputs)
        out.write(std::as_bytes(std::span(bytes.data(), bytes.size())));
        out.commit();
    } catch (const files::Error& e) {
        fail("write", path, e.cause());
    }
}

}  // namespace assetgen
