#include "render/passes/scene_draws.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.hpp"
#include "render/gl_conventions.hpp"
#include "scene/animation.hpp"
#include "scene/scene.hpp"
#include "vk/pipeline.hpp"

namespace crystals {
namespace {

// The mesh vertex layout by attribute name: the GLSL inputs are matched to it by reflection.
std::vector<vk::VertexAttribute> vertexAttributes(const GpuProgram& program) {
    std::vector<vk::VertexAttribute> out;
    for (const auto& input : program.reflection().vertexInputs) {
        using T = glsl::UniformType;
        // The attributes are 32-bit floats: an integer input would read their bits undefined.
        if (input.type != T::Float && input.type != T::Vec2 && input.type != T::Vec3 &&
            input.type != T::Vec4)
            throw Error("program " + program.name() + ": vertex input " + input.name +
                        " is declared as " + std::string(glsl::uniformTypeName(input.type)) +
                        "; the mesh provides floats: vec3 position, vec2 texCoord, vec3 normal");
        if (input.name == "position")
            out.push_back({input.location, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)});
        else if (input.name == "texCoord")
            out.push_back({input.location, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)});
        else if (input.name == "normal")
            out.push_back({input.location, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)});
        else
            throw Error("program " + program.name() + ": vertex input " + input.name +
                        " is none of the mesh attributes position, texCoord, normal");
    }
    return out;
}

}  // namespace

vk::UniquePipeline SceneDraws::makePipeline(const GpuProgram& program, bool isSkybox) const {
    vk::PipelineDesc desc;
    desc.vertex = program.vertex();
    desc.fragment = program.fragment();
    desc.layout = program.layout();
    desc.renderPass = pass_;
    desc.samples = samples_;
    desc.vertexStride = sizeof(Vertex);
    desc.attributes = vertexAttributes(program);
    desc.depthTest = true;
    desc.depthWrite = !isSkybox;
    desc.depthCompare = isSkybox ? VK_COMPARE_OP_LESS_OR_EQUAL : VK_COMPARE_OP_LESS;
    desc.frontFace = gl::kFrontFace;
    // The crystals are closed and opaque: their back faces are never seen, and shading them
    // first would double the work where the tube of the torus knot overlaps itself. The
    // skybox is seen from inside.
    desc.cullMode = isSkybox ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
    return vk::createGraphicsPipeline(*device_, desc);
}

SceneDraws::Draw SceneDraws::makeDraw(ProgramBinary binary, bool isSkybox) {
    const vk::Device& device = *device_;
    if (isSkybox) {
        skyVertex_ = binary.vertex;
        skyFragment_ = binary.fragment;
        skyOrigin_ = binary.origin;
    }
    auto program = std::make_unique<GpuProgram>(device, std::move(binary));
    vk::UniquePipeline pipeline = makePipeline(*program, isSkybox);
    DescriptorSet set = pool_->allocate(program->setLayout());
    const SamplerBinding samplers[] = {
        {"skybox", cubemap_->image.view, cubemap_->sampler, cubemap_->layout}};
    writeProgramSet(device, set, *program, ring_->buffer(), samplers);
    UniformBlock uniforms(program->reflection(), program->name());
    return Draw{std::move(program), std::move(pipeline), std::move(set), std::move(uniforms)};
}

SceneDraws::SceneDraws(const vk::Device& device, ProgramBinary crystal, ProgramBinary skybox,
                       VkRenderPass scenePass, VkSampleCountFlagBits samples,
                       const Cubemap& cubemap, DescriptorPool& pool, const UniformRing& ring)
    : device_(&device),
      pass_(scenePass),
      samples_(samples),
      cubemap_(&cubemap),
      pool_(&pool),
      ring_(&ring),
      crystal_(makeDraw(std::move(crystal), false)),
      skybox_(makeDraw(std::move(skybox), true)) {}

void SceneDraws::replaceProgram(ProgramBinary program) {
    const bool isSkybox = program.name == "skybox";
    Draw& old = isSkybox ? skybox_ : crystal_;
    old = makeDraw(std::move(program), isSkybox);  // the old set goes back to the pool
    if (isSkybox) ++skyGeneration_;
}

void SceneDraws::setScenePass(VkRenderPass scenePass, VkSampleCountFlagBits samples) {
    pass_ = scenePass;
    samples_ = samples;
    crystal_.pipeline = makePipeline(*crystal_.program, false);
    skybox_.pipeline = makePipeline(*skybox_.program, true);
    ++skyGeneration_;
}

void SceneDraws::bind(VkCommandBuffer cmd, Draw& draw, UniformRing& ring) {
    uint32_t offset = ring.push(draw.uniforms.bytes());
    const uint32_t offsets = draw.program->reflection().uniformBlockSize ? 1 : 0;
    const VkDescriptorSet set = draw.set;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, draw.program->layout(), 0, 1,
                            &set, offsets, &offset);
}

void SceneDraws::recordCrystals(VkCommandBuffer cmd, UniformRing& ring, const MeshBuffers& meshes,
                                const FrameState& state) {
    meshes.bind(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, crystal_.pipeline);
    UniformBlock& u = crystal_.uniforms;
    u.set("view", state.view);
    u.set("proj", state.projection);
    u.set("lightPosition", kLightPosition);
    u.set("eyePosition", state.eye);
    u.set("refractionRatio", kRefractionRatio);
    for (size_t i = 0; i < kCrystals.size(); ++i) {
        const glm::mat4& model = state.models[i];
        u.set("model", model);
        u.set("normalMatrix", normalMatrix(model));
        u.set("ambient", kCrystals[i].ambient);
        u.set("refractionMix", kCrystals[i].refractionMix);
        bind(cmd, crystal_, ring);
        meshes.draw(cmd, i);
    }
}

float skyLevelOfDetail(uint32_t faceSide, const FrameState& state) {
    // Texels per pixel at the screen's centre: a face spans tan = 1; the screen's half height
    // spans 1 / proj[1][1].
    const float texelsPerPixel =
        float(faceSide) / (state.projection[1][1] * float(state.resolution.y));
    return std::max(0.0f, std::log2(texelsPerPixel));
}

void SceneDraws::setSkyUniforms(const FrameState& state) {
    skybox_.uniforms.set("view", state.skyView);
    skybox_.uniforms.set("proj", state.projection);
    skybox_.uniforms.set("skyLod", skyLevelOfDetail(cubemap_->image.desc.extent.width, state));
}

std::span<const std::byte> SceneDraws::skyKey(const FrameState& state) {
    setSkyUniforms(state);
    const std::span<const std::byte> uniforms = skybox_.uniforms.bytes();
    skyKey_.resize(sizeof skyGeneration_);
    std::memcpy(skyKey_.data(), &skyGeneration_, sizeof skyGeneration_);
    skyKey_.insert(skyKey_.end(), uniforms.begin(), uniforms.end());
    return skyKey_;
}

void SceneDraws::recordSky(VkCommandBuffer cmd, UniformRing& ring, const MeshBuffers& meshes,
                           const FrameState& state) {
    meshes.bind(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, skybox_.pipeline);
    setSkyUniforms(state);
    bind(cmd, skybox_, ring);
    meshes.draw(cmd, kSkyboxMeshIndex);
}

}  // namespace crystals
