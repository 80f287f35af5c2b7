// The engine's OBJ reader (parseObj): indices by the OBJ rules, range-checked, coordinates
// finite and bounded, each error naming the entry and the line.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "core/error.hpp"
#include "scene/obj_mesh.hpp"

namespace {

// parseObj's error for `text`, labelled "test.res:meshes/bad.obj"; empty when it is accepted.
std::string objError(const std::string& text) {
    try {
        crystals::parseObj(text, "test.res:meshes/bad.obj");
    } catch (const crystals::Error& e) {
        return e.what();
    }
    return {};
}

#define EXPECT_OBJ_ERROR(text, line, what)                                               \
    do {                                                                                 \
        const std::string e = objError(text);                                            \
        EXPECT_NE(e.find("test.res:meshes/bad.obj: line " line ": "), std::string::npos) \
            << "got \"" << e << "\" for:\n"                                              \
            << (text);                                                                   \
        EXPECT_NE(e.find(what), std::string::npos) << e;                                 \
    } while (0)

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\n";

TEST(ObjReader, NegativeIndicesCountBackFromTheEnd) {
    const auto mesh = crystals::parseObj(kTriangle + "f -3/-1/-1 -2/-1/-1 -1/-1/-1\n", "t");
    ASSERT_EQ(mesh.vertices.size(), 3u);
    EXPECT_EQ(mesh.vertices[0].position, glm::vec3(0, 0, 0));
    EXPECT_EQ(mesh.vertices[2].position, glm::vec3(0, 1, 0));
    EXPECT_EQ(mesh.vertices[1].normal, glm::vec3(0, 0, 1));
    // Relative to the list so far: -1 is the latest position when the face is read.
    const auto later = crystals::parseObj(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\n"
        "f 1 2 -1\n",
        "t");
    ASSERT_EQ(later.indices.size(), 6u);
    EXPECT_EQ(later.vertices[later.indices[5]].position, glm::vec3(5, 5, 5));
}

TEST(ObjReader, IndicesOutOfRangeNameTheLine) {
    EXPECT_OBJ_ERROR("f -1 -1 -1\n", "1", "position -1");
    EXPECT_OBJ_ERROR(kTriangle + "f 1 2 -4\n", "6", "position -4, but 3 are defined so far");
    EXPECT_OBJ_ERROR(kTriangle + "f 1 2 4\n", "6", "position 4");
    EXPECT_OBJ_ERROR(kTriangle + "f 1 2 0\n", "6", "position 0");
    EXPECT_OBJ_ERROR(kTriangle + "f 1/2 2/1 3/1\n", "6", "uv 2");
    EXPECT_OBJ_ERROR(kTriangle + "f 1//-2 2//1 3//1\n", "6", "normal -2");
    EXPECT_OBJ_ERROR(kTriangle + "f 1 2 3 1\n", "6", "expected triangles");
    EXPECT_OBJ_ERROR(kTriangle + "f 1 2 x\n", "6", "\"x\"");
}

// The crystals are lit: a mesh of theirs without normals would be drawn dark, so it is refused.
TEST(ObjReader, RequiredNormalsAreRequired) {
    const std::string plain = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
    std::string e;
    try {
        crystals::parseObj(plain, "mod.res:meshes/emerald.obj", crystals::ObjNormals::Required);
    } catch (const crystals::Error& error) {
        e = error.what();
    }
    EXPECT_NE(e.find("mod.res:meshes/emerald.obj: line 4: "), std::string::npos) << e;
    EXPECT_NE(e.find("vn"), std::string::npos) << e;
    EXPECT_NE(e.find("v//vn or v/vt/vn"), std::string::npos) << e;
    for (const char* face : {"f 1//1 2//1 3//1\n", "f 1/1/1 2/1/1 3/1/1\n"})
        EXPECT_NO_THROW(crystals::parseObj(kTriangle + face, "t", crystals::ObjNormals::Required))
            << face;
    EXPECT_NO_THROW(crystals::parseObj(plain, "t", crystals::ObjNormals::Optional));
}

TEST(ObjReader, FacesMixingNormalsAndNoneAreRefused) {
    EXPECT_OBJ_ERROR(kTriangle + "f 1//1 2//1 3//1\nf 1 2 3\n", "7",
                     "without normals, but the face at line 6 is with them");
    EXPECT_OBJ_ERROR(kTriangle + "f 1/1 2/1 3/1\nf 1/1/1 2/1/1 3/1/1\n", "7",
                     "with normals, but the face at line 6 is without them");
    EXPECT_OBJ_ERROR(kTriangle + "f 1//1 2 3//1\n", "6", "a normal at some corners only");
}

TEST(ObjReader, CoordinatesMustBeFiniteAndBounded) {
    for (const char* bad : {"nan", "inf", "-inf", "1e7", "-1000001", "1e39", "0x"}) {
        SCOPED_TRACE(bad);
        const std::string text = "v 0 0 0\nv 1 0 0\nv 0 " + std::string(bad) + " 0\nf 1 2 3\n";
        EXPECT_OBJ_ERROR(text, "3", bad);
        EXPECT_OBJ_ERROR(kTriangle + "vn 0 " + bad + " 1\nf 1//2 2//2 3//2\n", "6", bad);
    }
    EXPECT_TRUE(objError("v 0 0 0\nv 1e6 0 0\nv 0 -1e6 0\nf 1 2 3\n").empty());
}

// The count limits, each reached exactly (accepted) and then by one more (refused at its line):
// megabytes of text, what an archive could hand in.
TEST(ObjReader, TrianglesBeyondTheLimitAreRefused) {
    std::string text = kTriangle;  // 5 lines, then the faces: one distinct corner triple
    text.reserve(text.size() + 8 * (crystals::kMaxObjTriangles + 1));
    for (size_t i = 0; i < crystals::kMaxObjTriangles; ++i) text += "f 1 2 3\n";
    const auto mesh = crystals::parseObj(text, "t");
    EXPECT_EQ(mesh.indices.size(), 3 * crystals::kMaxObjTriangles);
    text += "f 1 2 3\n";
    EXPECT_EQ(objError(text), "test.res:meshes/bad.obj: line " +
                                  std::to_string(5 + crystals::kMaxObjTriangles + 1) +
                                  ": more than 2097152 triangles, the limit");
}

TEST(ObjReader, DistinctVerticesBeyondTheLimitAreRefused) {
    // 1024 positions by 1024 uvs: each corner "p/t" a distinct vertex, three to a face.
    constexpr size_t kSide = 1024;
    static_assert(kSide * kSide == crystals::kMaxObjVertices);
    std::string text;
    for (size_t i = 0; i < kSide; ++i) text += "v " + std::to_string(i) + " 0 0\n";
    for (size_t i = 0; i <= kSide; ++i) text += "vt 0 " + std::to_string(i) + "\n";
    size_t corners = 0, lines = 2 * kSide + 1;
    // Appended piecewise: GCC 12 warns falsely on chained + (-Wrestrict).
    const auto corner = [&] {
        const size_t k = corners++;
        text.append(" ").append(std::to_string(k / kSide + 1));
        text.append("/").append(std::to_string(k % kSide + 1));
    };
    while (corners + 3 <= crystals::kMaxObjVertices) {
        text += "f";
        for (int c = 0; c < 3; ++c) corner();
        text += "\n";
        ++lines;
    }
    // The last corner of the limit with two known ones, then a face with one beyond it.
    ASSERT_EQ(crystals::kMaxObjVertices - corners, 1u);
    text += "f";
    corner();
    text += " 1/1 1/1\n";
    ++lines;
    const auto mesh = crystals::parseObj(text, "t");
    EXPECT_EQ(mesh.vertices.size(), crystals::kMaxObjVertices);
    text += "f 1/1 1/2 1/1025\n";
    EXPECT_EQ(objError(text), "test.res:meshes/bad.obj: line " + std::to_string(lines + 1) +
                                  ": more than 1048576 distinct vertices, the limit");
}

}  // namespace
