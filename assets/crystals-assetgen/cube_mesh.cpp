// The skybox cube: faces at +-1, two triangles each, counter-clockwise seen from outside with
// outward normals like the crystals (a renderer drawing it from inside culls front faces or
// none). Texture coordinates span each face.
#include <array>

#include "mesh.hpp"

namespace assetgen {

Mesh makeSkyboxCube() {
    Mesh mesh{"skybox_cube", {}};
    // For each face: its outward normal and two in-plane axes u, v with u x v = normal.
    struct Face {
        glm::dvec3 normal, u, v;
    };
    const std::array<Face, 6> faces = {{
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    }};
    for (const Face& f : faces) {
        auto corner = [&](double s, double t) {
            return Corner{
                f.normal + f.u * s + f.v * t, {(s + 1.0) / 2.0, (t + 1.0) / 2.0}, f.normal};
        };
        const Corner a = corner(-1, -1), b = corner(1, -1), c = corner(1, 1), d = corner(-1, 1);
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
    }
    return mesh;
}

}  // namespace assetgen
