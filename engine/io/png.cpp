// PNG encoding into memory (io/png_encode.hpp), then one files::Output: where the picture goes
// (a new or regular file replaced atomically, a link's target so, a device or FIFO in place,
// "-" or a descriptor of ours through it) is the files layer's one policy (files/destination.hpp).
// A failure names the path: "cannot write "PATH": CAUSE".
#include "io/png.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <system_error>
#include <vector>

#include "core/error.hpp"
#include "files/descriptor_name.hpp"
#include "files/error.hpp"
#include "files/output.hpp"
#include "io/png_encode.hpp"

namespace crystals {
namespace {

std::string errnoText(int error) {
    return std::generic_category().message(error);
}

[[noreturn]] void fail(const std::string& path, const std::string& why) {
    throw Error("cannot write \"" + path + "\": " + why);
}

std::filesystem::path folderOf(const std::filesystem::path& path) {
    const std::filesystem::path parent = path.parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}

// A PNG is binary: never written to a terminal.
void refuseTerminal(const files::Destination& destination, int fd) {
    if (destination.kind == files::Destination::Kind::replaced || !::isatty(fd)) return;
    const std::string message =
        "cannot write \"" + destination.label + "\": refusing to write a PNG to a terminal";
    if (destination.kind == files::Destination::Kind::descriptor)
        throw TerminalRefused(message + ": redirect it to a file");
    throw TerminalRefused(message);
}

void writeBytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
    const std::string label = files::outputLabel(path.string());
    try {
        const files::Destination destination = files::resolveDestination(path);
        files::Output out(destination);
        refuseTerminal(destination, out.fd());
        out.write(std::as_bytes(std::span(bytes)));
        out.commit();
    } catch (const files::Error& e) {
        fail(label, e.cause());
    }
}

// The PNG that `encode` makes, with `text`, written to `path`. The bytes are kept from one call
// to the next on this thread (a sequence's encoder threads): only its first frames allocate.
template <typename Encode>
void encodeAndWrite(const std::filesystem::path& path, std::span<const PngTextField> text,
                    Encode encode) {
    thread_local std::vector<uint8_t> encoded;
    try {
        encode(encoded);
        addTextChunks(encoded, text);
    } catch (const Error& e) {
        fail(path.string(), e.what());
    }
    writeBytes(path, encoded);
}

}  // namespace

void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
              std::span<const uint8_t> rgba, bool bottomUp, std::span<const PngTextField> text) {
    encodeAndWrite(path, text, [&](std::vector<uint8_t>& png) {
        encodePng(width, height, rgba, bottomUp, png);
    });
}

void writeFilteredPng(const std::filesystem::path& path, uint32_t width, uint32_t height,
                      std::span<const uint8_t> filtered, std::span<const PngTextField> text) {
    encodeAndWrite(path, text, [&](std::vector<uint8_t>& png) {
        encodeFilteredPng(width, height, filtered, png);
    });
}

// The destination resolved as writePng will; a replaced file's folder must take a new file
// (one is created and removed).
void checkWritable(const std::filesystem::path& path) {
    const std::string label = files::outputLabel(path.string());
    try {
        const files::Destination destination = files::resolveDestination(path);
        if (destination.kind == files::Destination::Kind::descriptor)
            return refuseTerminal(destination, destination.fd);
        if (destination.kind == files::Destination::Kind::inPlace) {
            if (::access(path.c_str(), W_OK) != 0) fail(label, errnoText(errno));
            return;  // written in place: nothing is created beside it
        }
        const std::filesystem::path folder = folderOf(destination.path);
        std::error_code ec;
        if (!std::filesystem::is_directory(folder, ec))
            fail(label, "folder \"" + folder.string() + "\" does not exist");
        files::Replacement probe(destination.path, destination.path.string());
    } catch (const files::Error& e) {
        fail(label, e.cause());
    }
}

}  // namespace crystals
