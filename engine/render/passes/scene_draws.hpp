// The draws of the scene pass: the three crystals (Phong, reflection and refraction of the
// skybox) and then the skybox, drawn last at depth 1 with a LESS_OR_EQUAL test so that it
// never covers a crystal and no skybox fragment is shaded behind one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "render/cubemap.hpp"
#include "render/descriptors.hpp"
#include "render/frame_state.hpp"
#include "render/mesh_buffers.hpp"
#include "render/programs/gpu_program.hpp"
#include "render/programs/uniforms.hpp"
#include "render/uniform_ring.hpp"

namespace crystals {

// Mesh indices in the MeshBuffers the scene is built with.
inline constexpr size_t kSkyboxMeshIndex = 3;  // after the three crystals

// The sky's level of detail, one for the whole screen (skybox.frag's skyLod) for faces of
// `faceSide` texels: sampling with derivatives costs llvmpipe a third of the sky's time for the
// same picture.
float skyLevelOfDetail(uint32_t faceSide, const FrameState& state);

class SceneDraws {
  public:
    // `crystal` and `skybox`: the two programs, loaded by the caller (archive or run-time
    // compile, see render/programs/program_loader).
    SceneDraws(const vk::Device& device, ProgramBinary crystal, ProgramBinary skybox,
               VkRenderPass scenePass, VkSampleCountFlagBits samples, const Cubemap& cubemap,
               DescriptorPool& pool, const UniformRing& ring);
    // Hot reload of the program named "crystal" or "skybox" (the device must be idle).
    void replaceProgram(ProgramBinary program);
    // A scene pass of another sample count (MSAA changed): the pipelines are made again for
    // it; the device must be idle.
    void setScenePass(VkRenderPass scenePass, VkSampleCountFlagBits samples);
    // Record inside the scene pass: the crystals first, writing depth, then the sky.
    void recordCrystals(VkCommandBuffer cmd, UniformRing& ring, const MeshBuffers& meshes,
                        const FrameState& state);
    void recordSky(VkCommandBuffer cmd, UniformRing& ring, const MeshBuffers& meshes,
                   const FrameState& state);
    // Whether the skybox program drawn has the SPIR-V of `program` (render/passes/host_sky_frames
    // stands in for the built-in one only).
    bool skyProgramIs(const ProgramBinary& program) const {
        return skyVertex_ == program.vertex && skyFragment_ == program.fragment;
    }
    const std::string& skyOrigin() const { return skyOrigin_; }
    // Everything the sky's pixels depend on in `state`'s frame (render/passes/sky_cache): its
    // program and pipeline, counted, and its uniform values. Valid until the next call.
    std::span<const std::byte> skyKey(const FrameState& state);

  private:
    struct Draw {
        std::unique_ptr<GpuProgram> program;  // stable: the uniform block points at it
        vk::UniquePipeline pipeline;
        DescriptorSet set;
        UniformBlock uniforms;
    };
    vk::UniquePipeline makePipeline(const GpuProgram& program, bool isSkybox) const;
    Draw makeDraw(ProgramBinary binary, bool isSkybox);
    void bind(VkCommandBuffer cmd, Draw& draw, UniformRing& ring);
    void setSkyUniforms(const FrameState& state);

    const vk::Device* device_;
    VkRenderPass pass_;
    VkSampleCountFlagBits samples_;
    const Cubemap* cubemap_;
    DescriptorPool* pool_;
    const UniformRing* ring_;

    std::vector<uint32_t> skyVertex_, skyFragment_;  // the skybox program's SPIR-V
    std::string skyOrigin_;
    Draw crystal_, skybox_;
    uint64_t skyGeneration_ = 0;  // counts the sky's programs and pipelines
    std::vector<std::byte> skyKey_;
};

}  // namespace crystals
