#include "scene/obj_mesh.hpp"

#include <map>
#include <tuple>

#include <tiny_obj_loader.h>

#include "core/error.hpp"

namespace crystals {
namespace {

void checkIndex(const std::string& label, size_t face, int index, size_t count, const char* what) {
    if (index >= static_cast<int>(count) || index < -1)
        throw Error(label + ": face " + std::to_string(face + 1) + " refers to " + what + " " +
                    std::to_string(index + 1) + " of " + std::to_string(count));
}

}  // namespace

MeshData parseObj(std::string_view text, const std::string& label) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = false;  // the format is triangles only: anything else is an error
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    if (!reader.ParseFromString(std::string(text), std::string(), config))
        throw Error(label + ": not a valid OBJ mesh: " + reader.Error());
    const auto& attrib = reader.GetAttrib();
    MeshData mesh;
    std::map<std::tuple<int, int, int>, uint32_t> corners;
    for (const auto& shape : reader.GetShapes()) {
        size_t offset = 0;
        for (size_t face = 0; face < shape.mesh.num_face_vertices.size(); ++face) {
            if (shape.mesh.num_face_vertices[face] != 3)
                throw Error(label + ": face " + std::to_string(face + 1) + " of \"" + shape.name +
                            "\" has " + std::to_string(shape.mesh.num_face_vertices[face]) +
                            " corners; expected triangles");
            for (size_t c = 0; c < 3; ++c) {
                const tinyobj::index_t& idx = shape.mesh.indices[offset + c];
                checkIndex(label, face, idx.vertex_index, attrib.vertices.size() / 3, "position");
                checkIndex(label, face, idx.texcoord_index, attrib.texcoords.size() / 2, "uv");
                checkIndex(label, face, idx.normal_index, attrib.normals.size() / 3, "normal");
                auto key = std::make_tuple(idx.vertex_index, idx.texcoord_index, idx.normal_index);
                auto [it, inserted] =
                    corners.try_emplace(key, static_cast<uint32_t>(mesh.vertices.size()));
                if (inserted) {
                    Vertex v{};
                    v.position = {attrib.vertices[3 * idx.vertex_index + 0],
                                  attrib.vertices[3 * idx.vertex_index + 1],
                                  attrib.vertices[3 * idx.vertex_index + 2]};
                    if (idx.texcoord_index >= 0)
                        v.uv = {attrib.texcoords[2 * idx.texcoord_index + 0],
                                attrib.texcoords[2 * idx.texcoord_index + 1]};
                    if (idx.normal_index >= 0)
                        v.normal = {attrib.normals[3 * idx.normal_index + 0],
                                    attrib.normals[3 * idx.normal_index + 1],
                                    attrib.normals[3 * idx.normal_index + 2]};
                    mesh.vertices.push_back(v);
                }
                mesh.indices.push_back(it->second);
            }
            offset += 3;
        }
    }
    if (mesh.indices.empty()) throw Error(label + ": the mesh has no triangles");
    return mesh;
}

}  // namespace crystals
