#include "render/programs/program_loader.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "assets/asset_source.hpp"
#include "core/error.hpp"
#include "core/log.hpp"
#include "files/read.hpp"
#include "glsl/gl_dialect.hpp"
#include "render/programs/builtin_effects.hpp"
#include "render/programs/engine_uniforms.hpp"

namespace crystals {
namespace {

bool isBuiltinEffect(std::string_view name) {
    const auto names = builtinEffectNames();
    return std::find(names.begin(), names.end(), name) != names.end();
}

// The effect programs of an archive: NAME for each programs/NAME.frag.spv.
std::vector<std::string> archivePrograms(const res::Archive& archive) {
    std::vector<std::string> names;
    constexpr std::string_view prefix = "programs/", suffix = ".frag.spv";
    for (const res::EntryView& e : archive.entries()) {
        const std::string_view n = e.name;
        if (n.size() > prefix.size() + suffix.size() && n.substr(0, prefix.size()) == prefix &&
            n.substr(n.size() - suffix.size()) == suffix)
            names.emplace_back(n.substr(prefix.size(), n.size() - prefix.size() - suffix.size()));
    }
    return names;
}

std::string joined(const std::vector<std::string>& items) {
    std::string s;
    for (const auto& i : items) s += (s.empty() ? "" : ", ") + i;
    return s;
}

// An effect without an output leaves its target undefined (stripes on lavapipe).
void checkHasOutput(const ProgramBinary& effect, const std::string& where) {
    if (effect.reflection.fragmentOutputs == 0)
        throw Error(where + ": effect " + effect.name +
                    " declares no fragment output (expected one `out vec4`, at location 0)");
}

// What the chain's draw cannot feed, refused before any pipeline: no output, a vertex input.
void checkEffectStages(const ProgramBinary& effect, const std::string& vertexWhere,
                       const std::string& fragmentWhere) {
    checkHasOutput(effect, fragmentWhere);
    if (const std::string problem = glsl::effectVertexInputProblem(effect.reflection, vertexWhere);
        !problem.empty())
        throw Error(problem);
}

}  // namespace

void checkEffectInterface(const ProgramBinary& effect) {
    const glsl::Reflection& r = effect.reflection;
    for (const glsl::Uniform& u : r.uniforms) {
        const auto known = std::find_if(std::begin(kEngineUniforms), std::end(kEngineUniforms),
                                        [&](const EngineUniform& e) { return u.name == e.name; });
        if (known != std::end(kEngineUniforms) && (known->type != u.type || u.arrayCount != 1))
            throw Error("effect " + effect.name + ": uniform " + u.name + " is declared as " +
                        std::string(glsl::uniformTypeName(u.type)) +
                        (u.arrayCount != 1 ? "[" + std::to_string(u.arrayCount) + "]" : "") +
                        "; the engine fills it as a " +
                        std::string(glsl::uniformTypeName(known->type)));
    }
    for (const glsl::Sampler& s : r.samplers) {
        const bool known = std::any_of(std::begin(kEngineSamplers), std::end(kEngineSamplers),
                                       [&](const char* e) { return s.name == e; });
        if (known && s.kind != glsl::SamplerKind::Sampler2D)
            throw Error("effect " + effect.name + ": " + s.name + " is declared as a " +
                        std::string(glsl::samplerKindName(s.kind)) +
                        "; the engine binds a sampler2D");
    }
}

ProgramLoader::ProgramLoader(const AssetSource& assets, std::optional<std::string> shaderDir,
                             const Log& log)
    : assets_(&assets), shaderDir_(std::move(shaderDir)), log_(&log) {}

std::string ProgramLoader::readStage(const Stage& stage) const {
    if (stage.entry) return std::string(asText(assets_->get(stage.path)));
    // A files::Error is a crystals::Error, naming the file.
    const std::vector<std::byte> bytes = files::readRegularFile(stage.path, kMaxSourceBytes);
    return std::string(asText(bytes));
}

ProgramBinary ProgramLoader::compile(const WatchedProgram& watched) const {
    const std::string fragment = readStage(watched.fragment);
    std::string vertex = readStage(watched.vertex);
    if (watched.effect) vertex = glsl::fullscreenVertexFor(std::move(vertex), fragment);
    glsl::Program program;
    try {
        if (watched.effect) glsl::checkGlOnlyFeatures(fragment, watched.fragment.path);
        program =
            glsl::compileProgram({watched.vertex.path, vertex}, {watched.fragment.path, fragment});
    } catch (const glsl::CompileError& e) {
        throw Error(e.what());
    }
    for (const std::string& w : program.warnings) log_->warning(w);
    ProgramBinary binary{watched.name, std::move(program.vertexSpirv),
                         std::move(program.fragmentSpirv), std::move(program.reflection),
                         watched.fragment.path};
    if (watched.effect) {
        checkEffectStages(binary, watched.vertex.path, watched.fragment.path);
        checkEffectInterface(binary);
    }
    return binary;
}

LoadedProgram ProgramLoader::compileWatched(WatchedProgram watched) {
    LoadedProgram loaded{compile(watched), static_cast<int>(watched_.size())};
    for (const Stage* stage : {&watched.vertex, &watched.fragment})
        if (!stage->entry) watch_.add(stage->path);
    watched_.push_back(std::move(watched));
    return loaded;
}

ProgramLoader::Stage ProgramLoader::effectVertexStage() const {
    if (shaderDir_) return {*shaderDir_ + "/post/fullscreen.vert", false};
    return {std::string(kFullscreenVertexEntry), true};
}

LoadedProgram ProgramLoader::loadBuiltin(std::string_view name) {
    if (!shaderDir_) return {loadProgram(*assets_, name), -1};
    const std::string n(name);
    const std::string dir = *shaderDir_;
    WatchedProgram watched;
    watched.name = n;
    watched.effect = isBuiltinEffect(name);
    if (watched.effect) {
        watched.vertex = effectVertexStage();
        watched.fragment = {dir + "/post/" + n + ".frag", false};
    } else {
        watched.vertex = {dir + "/scene/" + n + ".vert", false};
        watched.fragment = {dir + "/scene/" + n + ".frag", false};
    }
    return compileWatched(std::move(watched));
}

LoadedProgram ProgramLoader::loadEffect(const EffectEntry& entry) {
    if (entry.kind == EffectEntry::Kind::File) {
        WatchedProgram watched{entry.value, effectVertexStage(), {entry.value, false}, true};
        return compileWatched(std::move(watched));
    }
    const res::Archive* extra = assets_->overrideArchive();
    const std::vector<std::string> archived =
        extra ? archivePrograms(*extra) : std::vector<std::string>{};
    const bool inArchive =
        std::find(archived.begin(), archived.end(), entry.value) != archived.end();
    if (isBuiltinEffect(entry.value) && !(inArchive && !shaderDir_)) {
        LoadedProgram loaded = loadBuiltin(entry.value);
        if (loaded.reloadKey < 0) {
            const std::string base = "programs/" + entry.value;
            checkEffectStages(loaded.binary,
                              assets_->origin(base + ".vert.spv") + ": " + base + ".vert.spv",
                              assets_->origin(base + ".frag.spv") + ": " + base + ".frag.spv");
            checkEffectInterface(loaded.binary);
        }
        return loaded;
    }
    if (!inArchive) {
        std::vector<std::string> builtins;
        for (const char* b : builtinEffectNames()) builtins.emplace_back(b);
        std::string message =
            "unknown effect \"" + entry.value + "\"; the built-in effects are " + joined(builtins);
        if (!extra)
            message += " (programs baked by resgen bake load with --assets ARCHIVE)";
        else if (archived.empty())
            message += "; the archive " + extra->label() + " holds no effect program";
        else
            message += "; the archive " + extra->label() + " holds " + joined(archived);
        throw UnknownEffect(message);
    }
    ProgramBinary binary = loadProgram(*assets_, entry.value);
    if (binary.reflection.fragmentOutputs > 1)
        throw Error(extra->label() + ": program " + entry.value + " has " +
                    std::to_string(binary.reflection.fragmentOutputs) +
                    " fragment outputs; exactly one is supported");
    const std::string base = extra->label() + ": programs/" + entry.value;
    checkEffectStages(binary, base + ".vert.spv", base + ".frag.spv");
    checkEffectInterface(binary);
    return {std::move(binary), -1};
}

ProgramLoader::~ProgramLoader() {
    if (!pending_.empty() && !BackgroundCompile::waitForAll(kExitWaitSeconds))
        log_->warning("a shader compile is still running at exit; not waiting for it");
}

void ProgramLoader::startReload(size_t i) {
    const WatchedProgram& watched = watched_[i];
    try {
        const std::string fragment = readStage(watched.fragment);
        std::string vertex = readStage(watched.vertex);
        if (watched.effect) vertex = glsl::fullscreenVertexFor(std::move(vertex), fragment);
        // A compile still running for this program is superseded: its result is dropped.
        std::erase_if(pending_, [&](const Pending& p) { return p.watched == i; });
        pending_.push_back({i, std::make_unique<BackgroundCompile>(
                                   glsl::Source{watched.vertex.path, std::move(vertex)},
                                   glsl::Source{watched.fragment.path, fragment}, watched.effect)});
    } catch (const std::exception& e) {
        log_->error(std::string(e.what()) + "\n" + watched.name +
                    ": reload failed; the last good version keeps running");
    }
}

std::optional<ProgramLoader::Reload> ProgramLoader::finishReload(
    size_t i, BackgroundCompile::Result result) const {
    const WatchedProgram& watched = watched_[i];
    try {
        if (!result.program) throw Error(result.error);
        for (const std::string& w : result.program->warnings) log_->warning(w);
        ProgramBinary binary{watched.name, std::move(result.program->vertexSpirv),
                             std::move(result.program->fragmentSpirv),
                             std::move(result.program->reflection), watched.fragment.path};
        if (watched.effect) {
            checkEffectStages(binary, watched.vertex.path, watched.fragment.path);
            checkEffectInterface(binary);
        }
        return Reload{static_cast<int>(i), std::move(binary), result.compileMs};
    } catch (const std::exception& e) {
        log_->error(std::string(e.what()) + "\n" + watched.name +
                    ": reload failed; the last good version keeps running");
        return std::nullopt;
    }
}

std::vector<ProgramLoader::Reload> ProgramLoader::poll() {
    std::vector<Reload> reloads;
    if (watch_.empty()) return reloads;
    const std::vector<std::string> changed = watch_.poll();
    for (size_t i = 0; i < watched_.size() && !changed.empty(); ++i) {
        const WatchedProgram& watched = watched_[i];
        const bool touched = std::any_of(changed.begin(), changed.end(), [&](const std::string& p) {
            return (!watched.vertex.entry && p == watched.vertex.path) ||
                   p == watched.fragment.path;
        });
        if (touched) startReload(i);
    }
    for (auto p = pending_.begin(); p != pending_.end();) {
        std::optional<BackgroundCompile::Result> result = p->job->take();
        if (result) {
            if (std::optional<Reload> reload = finishReload(p->watched, std::move(*result)))
                reloads.push_back(std::move(*reload));
        } else if (p->job->secondsRunning() > kCompileBudgetSeconds) {
            const WatchedProgram& watched = watched_[p->watched];
            char seconds[32];
            std::snprintf(seconds, sizeof seconds, "%.0f", kCompileBudgetSeconds);
            log_->error(watched.fragment.path + ": the compile of " + watched.name +
                        " is still running after " + seconds +
                        " s: abandoned (its result will be dropped); the last good version "
                        "keeps running");
        } else {
            ++p;
            continue;
        }
        p = pending_.erase(p);
    }
    return reloads;
}

}  // namespace crystals
