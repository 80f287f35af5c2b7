// The torus knot: a tube around a trefoil, the (2, 3) torus knot
//   C(t) = ((R + r cos 3t) cos 2t, (R + r cos 3t) sin 2t, r sin 3t),  t in [0, 2 pi),
// with R = 2, r = 1 and a tube radius of 0.5 (strands stay 1.66 apart and the curve's radius
// of curvature is at least 1.43, so the tube never meets itself). The knot lies in the XY plane,
// turned so that its two-fold symmetry axis is +Y: its bounding box is then symmetric in X and Z,
// and a turn about +Y through the origin keeps the knot in place. 100 rings of 8 vertices,
// 1,600 triangles, smooth normals (exactly radial for a tube).
#include <cmath>
#include <numbers>
#include <vector>

#include <glm/geometric.hpp>

#include "mesh.hpp"

namespace assetgen {
namespace {

constexpr double kMajor = 2.0;
constexpr double kMinor = 1.0;
constexpr double kTube = 0.5;
constexpr int kRings = 100;
constexpr int kSides = 8;

struct Frame {
    glm::dvec3 point;
    glm::dvec3 normal;    // unit, perpendicular to the tangent
    glm::dvec3 binormal;  // tangent x normal
};

// The curve turned by +90 degrees about Z: (x, y) -> (-y, x).
glm::dvec3 turn(const glm::dvec3& p) {
    return {-p.y, p.x, p.z};
}

Frame frameAt(double t) {
    const double rho = kMajor + kMinor * std::cos(3.0 * t);
    const double c2 = std::cos(2.0 * t);
    const double s2 = std::sin(2.0 * t);
    const glm::dvec3 point(rho * c2, rho * s2, kMinor * std::sin(3.0 * t));
    const double drho = -3.0 * kMinor * std::sin(3.0 * t);
    const glm::dvec3 tangent = glm::normalize(glm::dvec3(
        drho * c2 - 2.0 * rho * s2, drho * s2 + 2.0 * rho * c2, 3.0 * kMinor * std::cos(3.0 * t)));
    // The offset from the torus' core circle is never parallel to the tangent (the tangent always
    // has a component along the core), so this frame is smooth and periodic, without a twist seam.
    const glm::dvec3 offset = point - glm::dvec3(kMajor * c2, kMajor * s2, 0.0);
    const glm::dvec3 normal = glm::normalize(offset - tangent * glm::dot(offset, tangent));
    return {turn(point), turn(normal), turn(glm::cross(tangent, normal))};
}

}  // namespace

Mesh makeTorusKnot() {
    const double pi = std::numbers::pi;
    std::vector<Frame> frames(kRings);
    for (int i = 0; i < kRings; ++i) frames[i] = frameAt(2.0 * pi * i / kRings);

    // Vertex (i, j): ring i along the curve, side j around the tube; the last ring and side
    // repeat the first ones' positions exactly, with their own texture coordinates.
    auto corner = [&](int i, int j) {
        const Frame& f = frames[i % kRings];
        const double angle = 2.0 * pi * (j % kSides) / kSides;
        const glm::dvec3 n = f.normal * std::cos(angle) + f.binormal * std::sin(angle);
        return Corner{f.point + n * kTube,
                      {static_cast<double>(i) / kRings * 8.0, static_cast<double>(j) / kSides},
                      n};
    };
    Mesh mesh{"torus_knot", {}};
    for (int i = 0; i < kRings; ++i) {
        for (int j = 0; j < kSides; ++j) {
            const Corner a = corner(i, j);
            const Corner b = corner(i + 1, j);
            const Corner c = corner(i + 1, j + 1);
            const Corner d = corner(i, j + 1);
            // d(P)/d(angle) x d(P)/dt points out of the tube: go around the side first.
            mesh.triangles.push_back({a, d, c});
            mesh.triangles.push_back({a, c, b});
        }
    }
    fitToExtent(mesh, kCrystalExtent);
    return mesh;
}

}  // namespace assetgen
