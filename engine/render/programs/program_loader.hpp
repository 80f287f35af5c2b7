// Where each program of the frame comes from, decided outside the render passes:
// - built-in programs (the scene's crystal and skybox, the effects copy, invert, blur) come
//   from the archives (--assets entries replacing the embedded ones), or, with --shader-dir,
//   are compiled at run time from that folder (laid out like shaders/);
// - --effects names that are not built in must be programs of the --assets archive
//   (programs/NAME.vert.spv, .frag.spv, .reflect, as `resgen bake` writes them);
// - --effect files are GL 3.3 fragment shaders compiled at run time with the vertex stage
//   post/fullscreen.vert (the embedded archive's sources/post/fullscreen.vert, or the
//   --shader-dir copy).
// Programs compiled from files are watched: poll() recompiles those whose files changed, each
// on a thread of its own (BackgroundCompile), so that frames keep coming while it compiles.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.hpp"
#include "io/file_watch.hpp"
#include "render/programs/background_compile.hpp"
#include "render/programs/effect_entry.hpp"
#include "render/programs/gpu_program.hpp"

namespace crystals {

class AssetSource;
class Log;

// A --effects name that is neither built in nor a program of the --assets archive.
class UnknownEffect : public Error {
  public:
    using Error::Error;
};

struct LoadedProgram {
    ProgramBinary binary;
    int reloadKey = -1;  // >= 0 when compiled from (watched) files: the key of its reloads
};

// The vertex stage of every effect, as an entry of the embedded archive.
inline constexpr std::string_view kFullscreenVertexEntry = "sources/post/fullscreen.vert";

// Throws crystals::Error when an effect declares an engine uniform or sampler with another
// type. (Those the engine does not fill stay zero, or read a black texture: the chain reports
// them once the --uniform values are known, render/programs/effect_uniforms.hpp's unfilledOf.)
void checkEffectInterface(const ProgramBinary& effect);

class ProgramLoader {
  public:
    ProgramLoader(const AssetSource& assets, std::optional<std::string> shaderDir, const Log& log);
    // Waits a little (kExitWaitSeconds) for compiles still running, never longer.
    ~ProgramLoader();
    ProgramLoader(const ProgramLoader&) = delete;
    ProgramLoader& operator=(const ProgramLoader&) = delete;

    // A shader source file larger than this is refused, and so is one that is not a regular file
    // (a FIFO, /dev/zero, a folder).
    static constexpr uint64_t kMaxSourceBytes = glsl::kMaxSourceBytes;
    // A reload compile running longer than this is reported and abandoned.
    static constexpr double kCompileBudgetSeconds = 10.0;
    static constexpr double kExitWaitSeconds = 2.0;

    // A built-in program by name (crystal, skybox, copy, invert, blur).
    LoadedProgram loadBuiltin(std::string_view name);
    // One post-processing entry. Named ones are checked here: an unknown name throws
    // crystals::Error listing the built-in effects and the --assets archive's programs.
    LoadedProgram loadEffect(const EffectEntry& entry);

    bool watching() const { return !watch_.empty(); }

    struct Reload {
        int reloadKey;  // LoadedProgram::reloadKey
        ProgramBinary binary;
        double compileMs;
    };
    // Starts recompiling, in the background, every program one of whose files changed since the
    // last poll (a newer change supersedes a compile still running), and returns the programs
    // whose compiles ended since. Never waits for a compile. A program that fails to compile is
    // left out (its error is logged as "file:line: message"), as is one still compiling after
    // kCompileBudgetSeconds (logged, naming the file): the caller keeps the last good one.
    std::vector<Reload> poll();

  private:
    struct Stage {
        std::string path;  // a file, or an archive entry when `entry`
        bool entry = false;
    };
    struct WatchedProgram {
        std::string name;
        Stage vertex, fragment;
        bool effect;
    };
    struct Pending {
        size_t watched;
        std::unique_ptr<BackgroundCompile> job;
    };
    LoadedProgram compileWatched(WatchedProgram watched);
    void startReload(size_t watched);
    std::optional<Reload> finishReload(size_t watched, BackgroundCompile::Result result) const;
    ProgramBinary compile(const WatchedProgram& watched) const;
    std::string readStage(const Stage& stage) const;
    Stage effectVertexStage() const;

    const AssetSource* assets_;
    std::optional<std::string> shaderDir_;
    const Log* log_;
    std::vector<WatchedProgram> watched_;
    FileWatch watch_;
    std::vector<Pending> pending_;
};

}  // namespace crystals
