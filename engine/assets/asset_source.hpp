// Where the engine's resources come from: the archive embedded in the executable, with the
// entries of an optional user archive (--assets) replacing those of the same name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "res/archive.hpp"

namespace crystals {

class AssetSource {
  public:
    // The largest --assets archive read (the embedded one is about 6 MB).
    static constexpr std::uint64_t kMaxOverrideBytes = 256ull << 20;

    // The --assets archive is read into memory, not mapped: a file truncated or replaced while
    // the program runs cannot fault its reads (SIGBUS). Throws crystals::Error naming the
    // archive when --assets cannot be read (not a regular file, beyond kMaxOverrideBytes) or
    // verified, or holds an entry the program does not read (assets/asset_names.hpp).
    explicit AssetSource(const std::optional<std::string>& overridePath);

    // The entry's bytes, in place (no copy). Throws crystals::Error naming the entry and the
    // archives searched when it is missing.
    std::span<const std::byte> get(std::string_view name) const;
    // The archive `name` is read from, for messages.
    const std::string& origin(std::string_view name) const;
    // The --assets archive, or nullptr: what it adds (effect programs) is listed from it.
    const res::Archive* overrideArchive() const { return override_ ? &*override_ : nullptr; }

  private:
    res::Archive embedded_;
    std::optional<res::Archive> override_;
};

std::string_view asText(std::span<const std::byte> bytes);

}  // namespace crystals
