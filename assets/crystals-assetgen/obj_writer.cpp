#include "obj_writer.hpp"

#include <cstdio>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace assetgen {
namespace {

// "%.6f", with "-0.000000" made "0.000000".
std::string number(double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%.6f", value);
    std::string_view s(text);
    if (s == "-0.000000") s.remove_prefix(1);
    return std::string(s);
}

// One attribute array: each distinct text line gets one 1-based index.
class Attribute {
  public:
    explicit Attribute(std::string_view tag) : tag_(tag) {}

    size_t add(std::string key) {
        const auto [it, inserted] = index_.try_emplace(key, lines_.size() + 1);
        if (inserted) lines_.push_back(std::move(key));
        return it->second;
    }
    void appendTo(std::string& out) const {
        for (const std::string& line : lines_) {
            out += tag_;
            out += line;
            out += '\n';
        }
    }
    size_t size() const { return lines_.size(); }

  private:
    std::string_view tag_;
    std::unordered_map<std::string, size_t> index_;
    std::vector<std::string> lines_;
};

}  // namespace

std::string toObj(const Mesh& mesh) {
    Attribute positions("v "), uvs("vt "), normals("vn ");
    std::string faces;
    for (const Triangle& t : mesh.triangles) {
        faces += 'f';
        for (const Corner& c : t) {
            const size_t v = positions.add(number(c.position.x) + ' ' + number(c.position.y) + ' ' +
                                           number(c.position.z));
            const size_t vt = uvs.add(number(c.uv.x) + ' ' + number(c.uv.y));
            const size_t vn = normals.add(number(c.normal.x) + ' ' + number(c.normal.y) + ' ' +
                                          number(c.normal.z));
            faces += ' ' + std::to_string(v) + '/' + std::to_string(vt) + '/' + std::to_string(vn);
        }
        faces += '\n';
    }
    std::string out = "# " + mesh.name +
                      ", made by crystals-assetgen: " + std::to_string(positions.size()) +
                      " positions, " + std::to_string(mesh.triangles.size()) + " triangles\n";
    out += "o " + mesh.name + '\n';
    positions.appendTo(out);
    uvs.appendTo(out);
    normals.appendTo(out);
    out += faces;
    return out;
}

}  // namespace assetgen
