#include "render/mesh_buffers.hpp"

namespace crystals {

MeshBuffers::MeshBuffers(const vk::Device& device, vk::CommandPool& pool,
                         std::span<const MeshData> meshes) {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
    for (const auto& mesh : meshes) {
        ranges_.push_back({static_cast<uint32_t>(indices.size()),
                           static_cast<uint32_t>(mesh.indices.size()),
                           static_cast<int32_t>(vertices.size())});
        vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
        indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    }
    vertices_ = vk::createDeviceBuffer(device, pool, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                       std::as_bytes(std::span(vertices)));
    indices_ = vk::createDeviceBuffer(device, pool, VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                      std::as_bytes(std::span(indices)));
}

void MeshBuffers::bind(VkCommandBuffer cmd) const {
    VkBuffer buffer = vertices_.buffer;
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
    vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
}

void MeshBuffers::draw(VkCommandBuffer cmd, size_t mesh) const {
    const MeshRange& r = ranges_[mesh];
    vkCmdDrawIndexed(cmd, r.indexCount, 1, r.firstIndex, r.vertexOffset, 0);
}

}  // namespace crystals
