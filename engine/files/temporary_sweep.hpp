// The temporaries that a killed writer leaves beside its destinations (files::Replacement's
// ".NAME.tmp-PID-N"), removed when no process holds them: every live Replacement keeps its
// temporary locked (flock) from its creation to its rename, so that processes sharing a folder
// (pieces of one render under GNU parallel or a Slurm array, on one machine or over NFS) never
// lose a file another one is writing.
#pragma once

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace files {

struct TemporarySweep {
    size_t removed = 0;  // left by processes that are gone
    size_t held = 0;     // locked by a live process: left alone
    // Left alone because no lock could be tried (a file system without locks): "PATH: cause".
    std::vector<std::string> untested;
};

// Removes the temporaries of `destinations` (those paths' own, no others) that no process
// holds. Folders that cannot be read are passed over.
TemporarySweep sweepTemporaries(std::span<const std::filesystem::path> destinations);

}  // namespace files
