// The OBJ subset the meshes use, read line by line so that every error names its line: v, vt,
// vn and triangular f statements (v, v/vt, v//vn, v/vt/vn corners); comments, o, g, s, usemtl,
// mtllib and other statements are skipped. Indices follow the OBJ rules: 1-based, negative ones
// relative to the end of the list so far; each is range-checked. Coordinates must be finite and
// within kMaxObjCoordinate.
#include "scene/obj_mesh.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

#include "core/error.hpp"

namespace crystals {
namespace {

struct Lists {
    std::vector<glm::vec3> positions, normals;
    std::vector<glm::vec2> uvs;
};

class LineError {
  public:
    LineError(const std::string& label, size_t line) : label_(label), line_(line) {}
    [[noreturn]] void operator()(const std::string& why) const {
        throw Error(label_ + ": line " + std::to_string(line_) + ": " + why);
    }

  private:
    const std::string& label_;
    size_t line_;
};

// `"word"`, built by appending: `"literal" + std::string` trips GCC 12's false -Wrestrict.
std::string quoted(std::string_view word) {
    std::string text = "\"";
    text += word;
    text += '"';
    return text;
}

std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
        const size_t begin = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r') ++i;
        if (i > begin) out.push_back(line.substr(begin, i - begin));
    }
    return out;
}

float coordinate(std::string_view word, const LineError& fail) {
    double value = 0.0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
    if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value))
        fail(std::string("expected a finite number, got ") + quoted(word));
    if (!(std::abs(value) <= kMaxObjCoordinate))
        fail(std::string("coordinate ") + std::string(word) + " is beyond the bound |x| <= 1e6");
    return static_cast<float>(value);
}

// `count` numbers of a v, vt or vn statement (an optional extra one, w, is ignored).
std::vector<float> coordinates(const std::vector<std::string_view>& w, size_t count,
                               const LineError& fail) {
    if (w.size() != count + 1 && w.size() != count + 2)
        fail(quoted(w[0]) + " expects " + std::to_string(count) + " numbers, got " +
             std::to_string(w.size() - 1));
    std::vector<float> out;
    for (size_t i = 1; i <= count; ++i) out.push_back(coordinate(w[i], fail));
    if (w.size() == count + 2) coordinate(w[count + 1], fail);
    return out;
}

// An OBJ index (1-based, or negative from the end) into a list of `count` so far: 0-based.
int resolve(std::string_view text, size_t count, const char* what, const LineError& fail) {
    long index = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), index);
    if (ec != std::errc() || end != text.data() + text.size() || text.empty())
        fail(std::string("expected a ") + what + " index, got " + quoted(text));
    const long n = static_cast<long>(count);
    const long resolved = index < 0 ? n + index : index - 1;
    if (index == 0 || resolved < 0 || resolved >= n)
        fail(std::string("face refers to ") + what + " " + std::string(text) + ", but " +
             std::to_string(count) + " are defined so far");
    return static_cast<int>(resolved);
}

// One corner "v", "v/vt", "v//vn" or "v/vt/vn": 0-based indices, -1 for none.
std::tuple<int, int, int> corner(std::string_view text, const Lists& lists, const LineError& fail) {
    std::string_view parts[3];
    size_t count = 0;
    for (size_t start = 0;;) {
        const size_t slash = text.find('/', start);
        if (count == 3) fail(std::string("bad face corner ") + quoted(text));
        parts[count++] =
            text.substr(start, slash == std::string_view::npos ? slash : slash - start);
        if (slash == std::string_view::npos) break;
        start = slash + 1;
    }
    const int v = resolve(parts[0], lists.positions.size(), "position", fail);
    const int vt =
        count > 1 && !parts[1].empty() ? resolve(parts[1], lists.uvs.size(), "uv", fail) : -1;
    if (count == 3 && parts[2].empty()) fail(std::string("bad face corner ") + quoted(text));
    const int vn = count == 3 ? resolve(parts[2], lists.normals.size(), "normal", fail) : -1;
    return {v, vt, vn};
}

}  // namespace

// The faces' normals so far: every face has them or none does, and Required asks for them.
class NormalsRule {
  public:
    explicit NormalsRule(ObjNormals rule) : rule_(rule) {}
    void face(bool withNormals, size_t line, const LineError& fail) {
        if (!withNormals && rule_ == ObjNormals::Required)
            fail(
                "a face without normals; this mesh needs them: vn statements and faces as "
                "v//vn or v/vt/vn");
        if (!firstLine_) {
            firstLine_ = line;
            withNormals_ = withNormals;
        } else if (withNormals != withNormals_) {
            fail(std::string("a face ") + (withNormals ? "with" : "without") +
                 " normals, but the face at line " + std::to_string(firstLine_) + " is " +
                 (withNormals_ ? "with" : "without") +
                 " them: every corner of every face needs a normal (v//vn or v/vt/vn), or none");
        }
    }

  private:
    ObjNormals rule_;
    size_t firstLine_ = 0;
    bool withNormals_ = false;
};

MeshData parseObj(std::string_view text, const std::string& label, ObjNormals normals) {
    NormalsRule normalsRule(normals);
    Lists lists;
    MeshData mesh;
    std::map<std::tuple<int, int, int>, uint32_t> corners;
    size_t lineNumber = 0;
    for (size_t start = 0; start < text.size();) {
        size_t end = text.find('\n', start);
        if (end == std::string_view::npos) end = text.size();
        const std::string_view line = text.substr(start, end - start);
        start = end + 1;
        const LineError fail(label, ++lineNumber);
        const std::vector<std::string_view> w = words(line.substr(0, line.find('#')));
        if (w.empty()) continue;
        if (w[0] == "v") {
            const auto c = coordinates(w, 3, fail);
            lists.positions.emplace_back(c[0], c[1], c[2]);
        } else if (w[0] == "vt") {
            const auto c = coordinates(w, 2, fail);
            lists.uvs.emplace_back(c[0], c[1]);
        } else if (w[0] == "vn") {
            const auto c = coordinates(w, 3, fail);
            lists.normals.emplace_back(c[0], c[1], c[2]);
        } else if (w[0] == "f") {
            if (w.size() != 4)
                fail(std::string("a face of ") + std::to_string(w.size() - 1) +
                     " corners; expected triangles");
            if (mesh.indices.size() / 3 == kMaxObjTriangles)
                fail("more than " + std::to_string(kMaxObjTriangles) + " triangles, the limit");
            std::tuple<int, int, int> keys[3];
            for (size_t c = 0; c < 3; ++c) keys[c] = corner(w[c + 1], lists, fail);
            const bool withNormals = std::get<2>(keys[0]) >= 0;
            for (const auto& key : keys)
                if ((std::get<2>(key) >= 0) != withNormals)
                    fail(
                        "a face with a normal at some corners only: every corner needs one "
                        "(v//vn or v/vt/vn), or none");
            normalsRule.face(withNormals, lineNumber, fail);
            for (const auto& key : keys) {
                auto [it, inserted] =
                    corners.try_emplace(key, static_cast<uint32_t>(mesh.vertices.size()));
                if (inserted && mesh.vertices.size() == kMaxObjVertices)
                    fail("more than " + std::to_string(kMaxObjVertices) +
                         " distinct vertices, the limit");
                if (inserted) {
                    const auto [v, vt, vn] = key;
                    Vertex vertex{};
                    vertex.position = lists.positions[static_cast<size_t>(v)];
                    if (vt >= 0) vertex.uv = lists.uvs[static_cast<size_t>(vt)];
                    if (vn >= 0) vertex.normal = lists.normals[static_cast<size_t>(vn)];
                    mesh.vertices.push_back(vertex);
                }
                mesh.indices.push_back(it->second);
            }
        }
    }
    if (mesh.indices.empty()) throw Error(label + ": the mesh has no triangles");
    return mesh;
}

}  // namespace crystals
