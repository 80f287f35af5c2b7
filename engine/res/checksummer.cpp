#include "res/checksummer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "core/errno_text.hpp"
#include "files/read.hpp"
#include "res/archive.hpp"
#include "res/bytes.hpp"
#include "res/crc32c.hpp"

namespace res::detail {

void Checksummer::run(std::stop_token stop) {
    try {
        std::vector<std::byte> chunk(1024 * 1024);
        for (std::size_t k = 0; k < jobs_.size() && !stop.stop_requested(); ++k) {
            const Job& job = jobs_[k];
            files::FileDescriptor in = files::openForReading(job.file);
            std::uint32_t crc = 0;
            for (std::uint64_t done = 0; done < job.size && !stop.stop_requested();) {
                const std::size_t want = static_cast<std::size_t>(
                    std::min<std::uint64_t>(chunk.size(), job.size - done));
                const ssize_t n =
                    ::pread(in.get(), chunk.data(), want, static_cast<off_t>(job.offset + done));
                if (n < 0 && errno == EINTR) continue;
                if (n < 0) throw Error(job.origin + ": read failed: " + crystals::errnoText(errno));
                if (n == 0) throw Error(job.origin + ": changed size while being packed");
                crc = crc32c({chunk.data(), static_cast<std::size_t>(n)}, crc);
                done += static_cast<std::uint64_t>(n);
            }
            crcs_[k] = crc;
        }
    } catch (...) {
        error_ = std::current_exception();
    }
}

}  // namespace res::detail
