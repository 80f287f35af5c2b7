#include "assets/asset_export.hpp"

#include <string>
#include <system_error>

#include "core/error.hpp"
#include "files/output.hpp"
#include "res/archive.hpp"
#include "res/embedded/crystals_assets.hpp"

namespace crystals {
namespace fs = std::filesystem;
namespace {

// DIR must be new or an empty folder, or a symbolic link to one (written through it):
// exporting over a mod in progress would mix the two.
void checkTarget(const fs::path& dir) {
    std::error_code error;
    const bool link = fs::is_symlink(fs::symlink_status(dir, error));
    const fs::file_status status = fs::status(dir, error);
    if (status.type() == fs::file_type::not_found && link)
        throw Error(dir.string() +
                    ": a symbolic link to a missing folder; --export-assets writes into a new "
                    "or empty folder (create the link's target, or name a new folder)");
    if (status.type() == fs::file_type::not_found) return;
    if (error) throw Error(dir.string() + ": " + error.message());
    if (!fs::is_directory(status))
        throw Error(dir.string() +
                    ": not a folder; --export-assets writes into a new or empty "
                    "folder");
    if (!fs::is_empty(dir, error) || error)
        throw Error(dir.string() + ": " +
                    (error ? error.message() : std::string("the folder is not empty")) +
                    "; --export-assets writes into a new or empty folder (nothing written)");
}

void writeEntry(const fs::path& path, std::span<const std::byte> bytes) {
    std::error_code error;
    fs::create_directories(path.parent_path(), error);
    if (error) throw Error(path.parent_path().string() + ": cannot create: " + error.message());
    files::Output out(path);
    out.write(bytes);
    out.commit();
}

}  // namespace

size_t exportEmbeddedAssets(const fs::path& dir) {
    checkTarget(dir);
    const res::Archive embedded =
        res::Archive::view(res::embedded::crystals_assets(), "embedded assets");
    try {
        for (const res::EntryView& entry : embedded.entries())
            writeEntry(dir / fs::path(std::string(entry.name)), entry.data);
    } catch (const res::Error& e) {
        throw Error(e.what());
    }
    return embedded.entries().size();
}

}  // namespace crystals
