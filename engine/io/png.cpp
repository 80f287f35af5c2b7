// PNG encoding into memory (io/png_encode.hpp), then one files::Output: where the picture goes
// (a new or regular file replaced atomically, a link's target so, a device or FIFO in place,
// "-" or a descriptor of ours through it) is the files layer's one policy (files/destination.hpp).
// A failure names the path: "cannot write "PATH": CAUSE".
#include "io/png.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <vector>

#include "core/errno_text.hpp"
#include "core/error.hpp"
#include "files/descriptor_name.hpp"
#include "files/error.hpp"
#include "files/output.hpp"
#include "files/replacement.hpp"
#include "io/png_encode.hpp"

namespace crystals {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) {
    throw Error("cannot write \"" + path + "\": " + why);
}

// A PNG is binary: never written to a terminal.
void refuseTerminal(const files::Output& out) {
    if (out.kind() == files::Destination::Kind::replaced || !out.isTerminal()) return;
    const std::string message =
        "cannot write \"" + out.label() + "\": refusing to write a PNG to a terminal";
    if (out.kind() == files::Destination::Kind::descriptor)
        throw TerminalRefused(message + ": redirect it to a file");
    throw TerminalRefused(message);
}

files::Destination resolved(const std::filesystem::path& path) {
    try {
        return files::resolveDestination(path);
    } catch (const files::Error& e) {
        fail(files::outputLabel(path.string()), e.cause());
    }
}

void writeBytes(const files::Destination& destination, const std::vector<uint8_t>& bytes) {
    try {
        files::Output out(destination);
        refuseTerminal(out);
        out.write(std::as_bytes(std::span(bytes)));
        out.commit();
    } catch (const files::Error& e) {
        fail(destination.label, e.cause());
    }
}

// The PNG that `encode` makes, with `text`; `label` names the output in a failure. The bytes
// are kept from one call to the next on this thread (a sequence's encoder threads): only its
// first frames allocate.
template <typename Encode>
const std::vector<uint8_t>& encodedWith(const std::string& label,
                                        std::span<const PngTextField> text, Encode encode) {
    thread_local std::vector<uint8_t> png;
    try {
        encode(png);
        addTextChunks(png, text);
    } catch (const Error& e) {
        fail(label, e.what());
    }
    return png;
}

}  // namespace

void writePng(const std::filesystem::path& path, uint32_t width, uint32_t height,
              std::span<const uint8_t> rgba, bool bottomUp, std::span<const PngTextField> text) {
    const auto& bytes = encodedWith(path.string(), text, [&](std::vector<uint8_t>& png) {
        encodePng(width, height, rgba, bottomUp, png);
    });
    writeBytes(resolved(path), bytes);
}

void writePng(const files::Destination& destination, uint32_t width, uint32_t height,
              std::span<const uint8_t> rgba, bool bottomUp, std::span<const PngTextField> text) {
    writeBytes(destination, encodedWith(destination.label, text, [&](std::vector<uint8_t>& png) {
                   encodePng(width, height, rgba, bottomUp, png);
               }));
}

void writeFilteredPng(const std::filesystem::path& path, uint32_t width, uint32_t height,
                      std::span<const uint8_t> filtered, std::span<const PngTextField> text) {
    const auto& bytes = encodedWith(path.string(), text, [&](std::vector<uint8_t>& png) {
        encodeFilteredPng(width, height, filtered, png);
    });
    writeBytes(resolved(path), bytes);
}

// The destination resolved as writePng will; a replaced file's folder must take a new file
// (one is created and removed).
files::Destination checkWritable(const std::filesystem::path& path) {
    files::Destination destination = resolved(path);
    const std::string& label = destination.label;
    try {
        if (destination.kind == files::Destination::Kind::descriptor) {
            refuseTerminal(files::Output(destination));  // opens nothing
            return destination;
        }
        if (destination.kind == files::Destination::Kind::inPlace) {
            if (::access(path.c_str(), W_OK) != 0) fail(label, errnoText(errno));
            return destination;  // written in place: nothing is created beside it
        }
        const std::filesystem::path folder = files::folderOf(destination.path);
        std::error_code ec;
        if (!std::filesystem::is_directory(folder, ec))
            fail(label, "folder \"" + folder.string() + "\" does not exist");
        files::Replacement probe(destination.path, destination.path.string());
    } catch (const files::Error& e) {
        fail(label, e.cause());
    }
    return destination;
}

}  // namespace crystals
