// The generated meshes, read from the build's archive folder through tinyobjloader: well-formed
// triangles, the agreed sizes, closed and consistently wound surfaces, unit normals that agree
// with the winding and point outward (the engine's OBJ reader: obj_reader_test.cpp).
#include <gtest/gtest.h>
#include <tiny_obj_loader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <ostream>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace {

struct Face {
    std::array<int, 3> v;  // welded position indices
    std::array<glm::dvec3, 3> p;
    std::array<glm::dvec3, 3> n;
    glm::dvec3 geometric() const { return glm::cross(p[1] - p[0], p[2] - p[0]); }
    glm::dvec3 centroid() const { return (p[0] + p[1] + p[2]) / 3.0; }
};

struct Loaded {
    std::vector<glm::dvec3> positions;  // welded
    std::vector<Face> faces;
    glm::dvec3 lo{std::numeric_limits<double>::max()};
    glm::dvec3 hi{std::numeric_limits<double>::lowest()};
};

std::string pathOf(const std::string& name) {
    return std::string(CRYSTALS_ARCHIVE_DIR) + "/meshes/" + name + ".obj";
}

// Loads through tinyobjloader, insisting on no warning, one shape, triangles only and every corner
// with a position, a texture coordinate and a normal. Positions are welded within 1e-5.
Loaded load(const std::string& name) {
    tinyobj::ObjReaderConfig config;
    config.triangulate = false;
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    const bool ok = reader.ParseFromFile(pathOf(name), config);
    EXPECT_TRUE(ok) << pathOf(name) << ": " << reader.Error();
    EXPECT_EQ(reader.Error(), "");
    EXPECT_EQ(reader.Warning(), "");
    Loaded out;
    if (!ok) return out;
    const tinyobj::attrib_t& attrib = reader.GetAttrib();
    EXPECT_EQ(reader.GetShapes().size(), 1u);

    std::vector<int> weld(attrib.vertices.size() / 3, -1);
    for (size_t i = 0; i < weld.size(); ++i) {
        const glm::dvec3 p(attrib.vertices[3 * i], attrib.vertices[3 * i + 1],
                           attrib.vertices[3 * i + 2]);
        for (size_t j = 0; j < out.positions.size() && weld[i] < 0; ++j) {
            const glm::dvec3 d = glm::abs(out.positions[j] - p);
            if (std::max({d.x, d.y, d.z}) < 1e-5) weld[i] = static_cast<int>(j);
        }
        if (weld[i] < 0) {
            weld[i] = static_cast<int>(out.positions.size());
            out.positions.push_back(p);
        }
        out.lo = glm::min(out.lo, p);
        out.hi = glm::max(out.hi, p);
    }
    for (const tinyobj::shape_t& shape : reader.GetShapes()) {
        size_t offset = 0;
        for (const unsigned char count : shape.mesh.num_face_vertices) {
            EXPECT_EQ(count, 3) << name << ": a face is not a triangle";
            if (count != 3) return out;
            Face f;
            for (int k = 0; k < 3; ++k) {
                const tinyobj::index_t& index = shape.mesh.indices[offset + k];
                EXPECT_GE(index.texcoord_index, 0) << name << ": a corner has no vt";
                EXPECT_GE(index.normal_index, 0) << name << ": a corner has no vn";
                if (index.vertex_index < 0 || index.normal_index < 0) return out;
                f.v[k] = weld[index.vertex_index];
                f.p[k] = out.positions[f.v[k]];
                const float* n = &attrib.normals[3 * index.normal_index];
                f.n[k] = glm::dvec3(n[0], n[1], n[2]);
            }
            out.faces.push_back(f);
            offset += 3;
        }
    }
    return out;
}

// The generalised winding number of a closed triangle mesh around `point`: 1 inside, 0 outside
// for a surface wound counter-clockwise seen from outside (the sum of the signed solid angles,
// Van Oosterom and Strackee, over 4 pi).
double windingNumber(const Loaded& mesh, const glm::dvec3& point) {
    double sum = 0.0;
    for (const Face& f : mesh.faces) {
        const glm::dvec3 a = f.p[0] - point, b = f.p[1] - point, c = f.p[2] - point;
        const double la = glm::length(a), lb = glm::length(b), lc = glm::length(c);
        const double numerator = glm::dot(a, glm::cross(b, c));
        const double denominator =
            la * lb * lc + glm::dot(a, b) * lc + glm::dot(a, c) * lb + glm::dot(b, c) * la;
        sum += 2.0 * std::atan2(numerator, denominator);
    }
    return sum / (4.0 * std::numbers::pi);
}

struct Expectation {
    std::string name;
    size_t minTriangles, maxTriangles;
    double extent;    // the bounding box's largest side
    bool flat;        // one normal per face, equal to the facet's
    bool starShaped;  // every face seen from the centre: dot(normal, centroid) > 0
};

void PrintTo(const Expectation& e, std::ostream* os) {
    *os << e.name;
}

class MeshTest : public ::testing::TestWithParam<Expectation> {
  protected:
    void SetUp() override { mesh_ = load(GetParam().name); }
    Loaded mesh_;
};

TEST_P(MeshTest, LoadsAsTrianglesInTheExpectedNumber) {
    const Expectation& e = GetParam();
    EXPECT_GE(mesh_.faces.size(), e.minTriangles) << e.name;
    EXPECT_LE(mesh_.faces.size(), e.maxTriangles) << e.name;
    std::printf("%s: %zu distinct positions, %zu triangles\n", e.name.c_str(),
                mesh_.positions.size(), mesh_.faces.size());
}

TEST_P(MeshTest, HasTheAgreedSizeCentredOnTheOrigin) {
    const Expectation& e = GetParam();
    ASSERT_FALSE(mesh_.faces.empty());
    const glm::dvec3 size = mesh_.hi - mesh_.lo;
    const glm::dvec3 centre = (mesh_.hi + mesh_.lo) * 0.5;
    EXPECT_NEAR(std::max({size.x, size.y, size.z}), e.extent, 1e-4) << e.name;
    EXPECT_LT(glm::length(centre), 1e-4) << e.name;
}

TEST_P(MeshTest, IsClosedAndConsistentlyWound) {
    const Expectation& e = GetParam();
    ASSERT_FALSE(mesh_.faces.empty());
    // Every edge is used exactly twice, once in each direction: a closed, oriented surface.
    std::map<std::pair<int, int>, int> directed;
    for (const Face& f : mesh_.faces) {
        EXPECT_GT(glm::length(f.geometric()), 1e-9) << e.name << ": a degenerate triangle";
        for (int k = 0; k < 3; ++k) ++directed[{f.v[k], f.v[(k + 1) % 3]}];
    }
    int bad = 0;
    for (const auto& [edge, count] : directed) {
        const auto reverse = directed.find({edge.second, edge.first});
        if (count != 1 || reverse == directed.end() || reverse->second != 1) ++bad;
    }
    EXPECT_EQ(bad, 0) << e.name << ": edges not shared by exactly two triangles";
    // A closed surface: V - E + F = 2 (a sphere) or 0 (a torus).
    const long euler = static_cast<long>(mesh_.positions.size()) -
                       static_cast<long>(directed.size() / 2) +
                       static_cast<long>(mesh_.faces.size());
    EXPECT_EQ(euler, e.name == "torus_knot" ? 0 : 2) << e.name;
}

TEST_P(MeshTest, NormalsAreUnitAndAgreeWithTheWinding) {
    const Expectation& e = GetParam();
    ASSERT_FALSE(mesh_.faces.empty());
    for (const Face& f : mesh_.faces) {
        const glm::dvec3 g = glm::normalize(f.geometric());
        for (const glm::dvec3& n : f.n) {
            ASSERT_NEAR(glm::length(n), 1.0, 1e-4) << e.name;
            // Counter-clockwise seen from the side the normal points to.
            ASSERT_GT(glm::dot(n, g), e.flat ? 0.9999 : 0.5) << e.name;
        }
    }
}

TEST_P(MeshTest, NormalsPointOutward) {
    const Expectation& e = GetParam();
    ASSERT_FALSE(mesh_.faces.empty());
    if (e.starShaped) {
        for (const Face& f : mesh_.faces) {
            ASSERT_GT(glm::dot(glm::normalize(f.geometric()), f.centroid()), 0.0) << e.name;
        }
    }
    // For any shape: just outside each face (along its normal) is outside the solid, just inside
    // is inside. For the torus knot this says that the normals point away from the tube's core.
    const double step = 1e-3 * e.extent;
    const size_t stride = mesh_.faces.size() > 500 ? 5 : 1;
    for (size_t i = 0; i < mesh_.faces.size(); i += stride) {
        const Face& f = mesh_.faces[i];
        const glm::dvec3 n = glm::normalize(f.n[0] + f.n[1] + f.n[2]);
        ASSERT_NEAR(windingNumber(mesh_, f.centroid() + n * step), 0.0, 1e-6) << e.name;
        ASSERT_NEAR(windingNumber(mesh_, f.centroid() - n * step), 1.0, 1e-6) << e.name;
    }
}

INSTANTIATE_TEST_SUITE_P(Generated, MeshTest,
                         ::testing::Values(Expectation{"emerald", 250, 350, 0.8, true, true},
                                           Expectation{"polyhedron", 300, 420, 0.8, true, true},
                                           Expectation{"torus_knot", 1400, 1800, 0.8, false, false},
                                           Expectation{"skybox_cube", 12, 12, 2.0, true, true}),
                         [](const auto& info) { return info.param.name; });

TEST(Emerald, IsConvex) {
    const Loaded mesh = load("emerald");
    ASSERT_FALSE(mesh.faces.empty());
    for (const Face& f : mesh.faces) {
        const glm::dvec3 g = glm::normalize(f.geometric());
        for (const glm::dvec3& p : mesh.positions) ASSERT_LT(glm::dot(g, p - f.p[0]), 1e-5);
    }
}

TEST(Emerald, TableIsUpAndPavilionDown) {
    const Loaded mesh = load("emerald");
    ASSERT_FALSE(mesh.faces.empty());
    // The table: the largest horizontal facet, on top; the culet: the lowest point, on the axis.
    double tableArea = 0.0;
    for (const Face& f : mesh.faces) {
        const glm::dvec3 g = f.geometric();
        if (glm::normalize(g).y > 0.9999) tableArea += glm::length(g) / 2.0;
    }
    EXPECT_GT(tableArea, 0.05);
    const auto culet =
        std::min_element(mesh.positions.begin(), mesh.positions.end(),
                         [](const glm::dvec3& a, const glm::dvec3& b) { return a.y < b.y; });
    EXPECT_NEAR(culet->x, 0.0, 1e-5);
    EXPECT_NEAR(culet->z, 0.0, 1e-5);
}

TEST(TorusKnot, HasSmoothNormals) {
    const Loaded mesh = load("torus_knot");
    ASSERT_FALSE(mesh.faces.empty());
    // One normal per position, and not the facet's: shading is smooth.
    std::vector<glm::dvec3> normalAt(mesh.positions.size(), glm::dvec3(0.0));
    std::vector<bool> seen(mesh.positions.size(), false);
    int differFromFacet = 0;
    for (const Face& f : mesh.faces) {
        const glm::dvec3 g = glm::normalize(f.geometric());
        for (int k = 0; k < 3; ++k) {
            if (seen[f.v[k]]) {
                ASSERT_LT(glm::length(normalAt[f.v[k]] - f.n[k]), 1e-5);
            }
            seen[f.v[k]] = true;
            normalAt[f.v[k]] = f.n[k];
            if (glm::dot(g, f.n[k]) < 0.999) ++differFromFacet;
        }
    }
    EXPECT_GT(differFromFacet, static_cast<int>(mesh.faces.size()));
}

TEST(SkyboxCube, HasItsCornersAtPlusMinusOne) {
    const Loaded mesh = load("skybox_cube");
    ASSERT_EQ(mesh.positions.size(), 8u);
    for (const glm::dvec3& p : mesh.positions) {
        for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(std::abs(p[k]), 1.0);
    }
}

}  // namespace
