// The polyhedron: a small stellated dodecahedron, built as a regular dodecahedron carrying a
// pentagonal pyramid (a spike) on each of its 12 faces. The spike over a face ends where the
// planes of the five neighbouring faces meet, so that each of its five triangles lies in a
// neighbour's plane: pairs of spike triangles across a dodecahedron edge form the visible parts of
// the 12 pentagrams. Each of the 60 spike triangles is split into 6 (at its centroid and edge
// midpoints, shared with the neighbours so the surface stays closed): 360 flat triangles.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "mesh.hpp"

namespace assetgen {

Mesh makeStellatedDodecahedron() {
    const double phi = std::numbers::phi;
    const double iphi = 1.0 / phi;

    // The dodecahedron's 20 corners and its 12 face directions (those of the dual icosahedron's
    // corners, the cyclic permutations of (0, +-phi, +-1)).
    std::vector<glm::dvec3> corners;
    for (double x : {-1.0, 1.0}) {
        for (double y : {-1.0, 1.0}) {
            for (double z : {-1.0, 1.0}) corners.emplace_back(x, y, z);
        }
    }
    std::vector<glm::dvec3> faces;
    for (double a : {-1.0, 1.0}) {
        for (double b : {-1.0, 1.0}) {
            corners.emplace_back(0.0, a * iphi, b * phi);
            corners.emplace_back(a * iphi, b * phi, 0.0);
            corners.emplace_back(a * phi, 0.0, b * iphi);
            faces.push_back(glm::normalize(glm::dvec3(0.0, a * phi, b)));
            faces.push_back(glm::normalize(glm::dvec3(a, 0.0, b * phi)));
            faces.push_back(glm::normalize(glm::dvec3(a * phi, b, 0.0)));
        }
    }

    Mesh mesh{"polyhedron", {}};
    const glm::dvec3 centre(0.0);
    for (const glm::dvec3& axis : faces) {
        // The face's five corners are the five nearest to its direction; order them by angle.
        std::vector<glm::dvec3> ring = corners;
        std::partial_sort(ring.begin(), ring.begin() + 5, ring.end(),
                          [&](const glm::dvec3& p, const glm::dvec3& q) {
                              return glm::dot(p, axis) > glm::dot(q, axis);
                          });
        ring.resize(5);
        const glm::dvec3 u = glm::normalize(ring[0] - axis * glm::dot(ring[0], axis));
        const glm::dvec3 w = glm::cross(axis, u);
        std::sort(ring.begin(), ring.end(), [&](const glm::dvec3& p, const glm::dvec3& q) {
            return std::atan2(glm::dot(p, w), glm::dot(p, u)) <
                   std::atan2(glm::dot(q, w), glm::dot(q, u));
        });
        // Adjacent face normals of a dodecahedron make an angle whose cosine is 1/sqrt(5): the
        // neighbours' planes (at the inradius) meet on the axis at sqrt(5) times the inradius.
        const double inradius = glm::dot(ring[0], axis);
        const glm::dvec3 apex = axis * (inradius * std::sqrt(5.0));
        for (int i = 0; i < 5; ++i) {
            const glm::dvec3& a = apex;
            const glm::dvec3& b = ring[i];
            const glm::dvec3& c = ring[(i + 1) % 5];
            // Barycentric split: six triangles around the centroid, all in the spike's plane.
            const glm::dvec3 g = (a + b + c) / 3.0;
            const glm::dvec3 ab = (a + b) * 0.5;
            const glm::dvec3 bc = (b + c) * 0.5;
            const glm::dvec3 ca = (c + a) * 0.5;
            const std::array<std::array<glm::dvec3, 2>, 6> fan = {
                {{a, ab}, {ab, b}, {b, bc}, {bc, c}, {c, ca}, {ca, a}}};
            const glm::dvec3 n = faceNormal(a, b, c);
            const bool flip = glm::dot(n, g - centre) < 0.0;
            for (const auto& [p, q] : fan) {
                Triangle t = {Corner{p, {}, n}, Corner{q, {}, n}, Corner{g, {}, n}};
                if (flip) {
                    std::swap(t[1], t[2]);
                    for (Corner& corner : t) corner.normal = -n;
                }
                mesh.triangles.push_back(t);
            }
        }
    }
    fitToExtent(mesh, kCrystalExtent);
    planarUvs(mesh, kCrystalExtent);
    return mesh;
}

}  // namespace assetgen
