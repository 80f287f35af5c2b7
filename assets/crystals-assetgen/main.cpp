// crystals-assetgen OUTDIR [--threads N]
//
// Writes the project's generated assets under OUTDIR: meshes/{emerald,polyhedron,torus_knot,
// skybox_cube}.obj and textures/skybox/{right,left,top,bottom,front,back}.png. The bytes depend
// on nothing but this program (no clock, no unseeded randomness, fixed number formats, and the
// same pixels whatever the number of threads). Each file is written atomically; on any error the
// program names the file and exits with status 1 (2 for a usage error).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "mesh.hpp"
#include "obj_writer.hpp"
#include "output.hpp"
#include "sky_cubemap.hpp"

namespace {

int usage() {
    std::fprintf(stderr, "usage: crystals-assetgen OUTDIR [--threads N]\n");
    return 2;
}

// Runs fn(0) .. fn(count - 1) on `threads` workers.
template <typename Fn>
void parallelFor(int count, int threads, Fn fn) {
    std::atomic<int> next{0};
    std::exception_ptr failure;
    std::atomic<bool> failed{false};
    auto work = [&] {
        for (int i = next++; i < count; i = next++) {
            try {
                fn(i);
            } catch (...) {
                if (!failed.exchange(true)) failure = std::current_exception();
            }
        }
    };
    std::vector<std::thread> workers;
    for (int i = 1; i < std::min(threads, count); ++i) workers.emplace_back(work);
    work();
    for (std::thread& t : workers) t.join();
    if (failure) std::rethrow_exception(failure);
}

void generate(const std::filesystem::path& out, int threads) {
    using assetgen::makeFolder;
    using assetgen::writeFileAtomic;
    const auto start = std::chrono::steady_clock::now();

    const std::filesystem::path meshes = out / "meshes";
    makeFolder(meshes);
    for (const assetgen::Mesh& mesh :
         {assetgen::makeEmerald(), assetgen::makeStellatedDodecahedron(), assetgen::makeTorusKnot(),
          assetgen::makeSkyboxCube()}) {
        writeFileAtomic(meshes / (mesh.name + ".obj"), assetgen::toObj(mesh));
    }

    const std::filesystem::path sky = out / "textures" / "skybox";
    makeFolder(sky);
    const auto rendering = std::chrono::steady_clock::now();
    const auto faces = assetgen::renderSkybox(assetgen::kSkyFaceSize, threads);
    const auto encoding = std::chrono::steady_clock::now();
    std::vector<std::string> pngs(faces.size());
    parallelFor(static_cast<int>(faces.size()), threads,
                [&](int i) { pngs[i] = assetgen::encodePng(faces[i], assetgen::kSkyFaceSize); });
    for (size_t i = 0; i < faces.size(); ++i) {
        writeFileAtomic(sky / (std::string(assetgen::kSkyFaceNames[i]) + ".png"), pngs[i]);
    }

    const auto end = std::chrono::steady_clock::now();
    auto seconds = [](auto from, auto to) {
        return std::chrono::duration<double>(to - from).count();
    };
    std::printf(
        "crystals-assetgen: wrote 4 meshes and 6 sky faces to %s in %.2f s (meshes %.2f s, sky "
        "%.2f s, PNG %.2f s; %d threads)\n",
        out.string().c_str(), seconds(start, end), seconds(start, rendering),
        seconds(rendering, encoding), seconds(encoding, end), threads);
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string_view> args(argv + 1, argv + argc);
    int threads = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
    std::string outDir;
    for (size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--threads" && i + 1 < args.size()) {
            threads = std::atoi(std::string(args[++i]).c_str());
            if (threads < 1 || threads > 64) return usage();
        } else if (outDir.empty() && !args[i].empty() && !args[i].starts_with("--")) {
            outDir = args[i];
        } else {
            return usage();
        }
    }
    if (outDir.empty()) return usage();
    try {
        generate(outDir, threads);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "crystals-assetgen: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
