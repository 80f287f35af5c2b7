// All meshes of the scene in one vertex buffer and one index buffer, drawn by range.
#pragma once

#include <span>
#include <vector>

#include "scene/obj_mesh.hpp"
#include "vk/commands.hpp"
#include "vk/memory.hpp"

namespace crystals {

struct MeshRange {
    uint32_t firstIndex, indexCount;
    int32_t vertexOffset;
};

class MeshBuffers {
  public:
    MeshBuffers(const vk::Device& device, vk::CommandPool& pool, std::span<const MeshData> meshes);
    void bind(VkCommandBuffer cmd) const;
    const MeshRange& range(size_t mesh) const { return ranges_[mesh]; }
    void draw(VkCommandBuffer cmd, size_t mesh) const;

  private:
    vk::Buffer vertices_, indices_;
    std::vector<MeshRange> ranges_;
};

}  // namespace crystals
