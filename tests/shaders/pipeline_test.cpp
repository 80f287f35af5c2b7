// The built-in programs make the engine's graphics pipelines on lavapipe, under the Khronos
// validation layer: each program loaded as the engine loads it (compiled at run time from the
// source tree, as --shader-dir does, and baked into the embedded archive), its layout derived
// from its reflection (GpuProgram), and its pipeline made by the engine's own scene draws and
// post chain (vk::createGraphicsPipeline) in the engine's render passes, with and without MSAA.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "assets/asset_source.hpp"
#include "core/log.hpp"
#include "render/cubemap.hpp"
#include "render/descriptors.hpp"
#include "render/passes/post_chain.hpp"
#include "render/passes/scene_draws.hpp"
#include "render/passes/scene_pass.hpp"
#include "render/programs/program_loader.hpp"
#include "render/targets.hpp"
#include "render/uniform_ring.hpp"
#include "support/captured_log.hpp"
#include "support/effect_sources.hpp"
#include "support/temp_dir.hpp"
#include "vk/commands.hpp"
#include "vk/device.hpp"
#include "vk/instance.hpp"
#include "vk/physical_device.hpp"

namespace {

using namespace crystals;

using test::CapturedLog;

// The engine's instance with validation, its device on lavapipe (no surface), and what the
// scene draws and the post chain take.
struct Engine {
    explicit Engine(const Log& log)
        : log(&log),
          instance({.validation = true}, log, report),
          gpus(vk::listGpus(instance)),
          device(vk::chooseGpu(gpus, "llvmpipe"), VK_NULL_HANDLE, log),
          assets(std::nullopt),
          uploads(device, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT),
          ring(device, 64 * 1024, 2),
          pool(device, 64),
          cubemap(loadCubemap(device, uploads, assets)) {}

    // The built-in programs compiled from the source tree (as --shader-dir does), or the ones
    // baked into the embedded archive.
    ProgramLoader loader(bool fromSources) const {
        return ProgramLoader(
            assets,
            fromSources ? std::optional<std::string>(CRYSTALS_SHADER_SOURCE_DIR) : std::nullopt,
            *log);
    }
    // The scene's pipelines (crystals, skybox) in the engine's scene pass.
    void makeScene(ProgramBinary crystal, ProgramBinary skybox, VkSampleCountFlagBits samples,
                   bool keepDepth) {
        const ScenePass pass(device, chooseDepthFormat(device, keepDepth), samples, keepDepth);
        const SceneDraws draws(device, std::move(crystal), std::move(skybox), pass.renderPass(),
                               samples, cubemap, pool, ring);
    }
    // One pipeline per effect, in the engine's post-processing pass.
    void makePostChain(std::vector<ProgramBinary> effects) {
        std::vector<ChainEffect> entries;
        for (ProgramBinary& e : effects) {
            const std::string label = e.name;
            entries.push_back({std::move(e), label});
        }
        const PostChain chain(device, std::move(entries), pool, uploads);
    }

    const Log* log;
    vk::ValidationReport report;  // outlives the instance: its destruction is validated too
    vk::Instance instance;
    std::vector<vk::GpuInfo> gpus;
    vk::Device device;
    AssetSource assets;
    vk::CommandPool uploads;
    UniformRing ring;
    DescriptorPool pool;
    Cubemap cubemap;
};

class Pipelines : public testing::Test {
  protected:
    // No validation message so far; else the log's text says which.
    void expectNoValidationMessage(const std::string& what) const {
        EXPECT_EQ(engine_.report.messages, 0u) << what << ":\n" << log_.text();
    }

    CapturedLog log_;
    Engine engine_{log_.log()};
};

TEST_F(Pipelines, BuiltinProgramsMakeValidPipelines) {
    for (const bool fromSources : {true, false}) {
        const std::string origin = fromSources ? "sources" : "embedded archive";
        ProgramLoader programs = engine_.loader(fromSources);
        for (const auto samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT})
            for (const bool keepDepth : {false, true}) {
                ASSERT_NO_THROW(engine_.makeScene(programs.loadBuiltin("crystal").binary,
                                                  programs.loadBuiltin("skybox").binary, samples,
                                                  keepDepth))
                    << origin << ", " << samples << " samples:\n"
                    << log_.text();
                expectNoValidationMessage(origin + ", " + std::to_string(samples) + " samples");
            }
        std::vector<ProgramBinary> effects;
        for (const char* name : {"copy", "invert", "blur"})
            effects.push_back(programs.loadEffect({EffectEntry::Kind::Named, name}).binary);
        ASSERT_NO_THROW(engine_.makePostChain(std::move(effects))) << origin << ":\n"
                                                                   << log_.text();
        expectNoValidationMessage(origin + " effects");
    }
}

TEST_F(Pipelines, GeneratorEffectWithAnUnusedSampler) {
    // screenTexture is declared but never sampled: it is not in the reflection, the layout has
    // only the uniform block, and the pipeline is valid.
    const crystals::test::TempDir dir;
    const auto file = dir / "generator.frag";
    std::ofstream(file) << crystals::test::kGeneratorWithUnusedSampler;
    ProgramLoader programs = engine_.loader(true);
    std::vector<ProgramBinary> effects;
    effects.push_back(programs.loadEffect({EffectEntry::Kind::File, file.string()}).binary);
    ASSERT_TRUE(effects[0].reflection.samplers.empty());
    ASSERT_NO_THROW(engine_.makePostChain(std::move(effects))) << log_.text();
    expectNoValidationMessage("generator");
}

// Proves the tests above can fail: the skybox's sampler left out of its reflection, so out of
// the layout GpuProgram derives from it, is reported when its pipeline is made. The engine
// lets the call reach the driver, which may crash on it: the run is a child process (made
// afresh, with its own device), whose log on stderr must name the binding.
TEST(PipelineValidation, NoticesAMissingSampler) {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(
        {
            const Log log(LogLevel::Warning, stderr);
            Engine engine(log);
            ProgramLoader programs = engine.loader(true);
            ProgramBinary skybox = programs.loadBuiltin("skybox").binary;
            if (skybox.reflection.samplers.empty()) std::_Exit(2);
            skybox.reflection.samplers.clear();
            try {
                engine.makeScene(programs.loadBuiltin("crystal").binary, std::move(skybox),
                                 VK_SAMPLE_COUNT_1_BIT, false);
            } catch (const std::exception&) {
            }
            std::_Exit(0);  // the exit status is not the point: stderr is
        },
        [](int) { return true; }, "vulkan: .*Binding 1");
}

}  // namespace
