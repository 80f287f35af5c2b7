// The emerald: a round brilliant cut with 16-fold symmetry, table up (+Y).
//
// Crown, from the top: an octagon-like table (a 16-gon, fanned from its centre), 16 star facets
// on the table's edges, 16 kite-shaped bezel facets, 32 upper girdle facets. A slightly rounded
// girdle band (three rings). Pavilion: 32 lower girdle facets and 16 kite-shaped main facets
// meeting at the culet. Proportions follow the classic ideal cut (table 57 %, crown 16 %,
// girdle 3 %, pavilion 43 % of the diameter). Every facet is planar: the kites' side points are
// placed on the planes their symmetry defines. 146 distinct positions, 288 triangles.
#include <cmath>
#include <numbers>
#include <vector>

#include "mesh.hpp"

namespace assetgen {
namespace {

glm::dvec3 ring(double radius, double angle, double y) {
    return {radius * std::cos(angle), y, radius * std::sin(angle)};
}

}  // namespace

Mesh makeEmerald() {
    constexpr int n = 16;                 // table corners, bezel and pavilion main facets
    constexpr double girdleR = 1.0;       // girdle radius (its widest ring)
    constexpr double edgeR = 0.985;       // radius of the girdle's top and bottom rings
    constexpr double tableR = 0.57;       // table corner radius
    constexpr double crownH = 0.324;      // 16.2 % of the diameter
    constexpr double girdleH = 0.06;      // 3 %
    constexpr double pavilionH = 0.86;    // 43 %
    constexpr double starLength = 0.5;    // star apex half-way between the table and the girdle
    constexpr double lowerLength = 0.77;  // lower girdle facets reach 77 % toward the culet

    const double pi = std::numbers::pi;
    const double step = 2.0 * pi / n;  // between table corners
    const double half = step / 2.0;
    const double yTop = girdleH / 2.0;  // girdle top ring
    const double yBottom = -girdleH / 2.0;
    const double yTable = yTop + crownH;
    const double yCulet = yBottom - pavilionH;

    std::vector<glm::dvec3> table(n), star(n), top(2 * n), middle(2 * n), bottom(2 * n), lower(n);
    for (int k = 0; k < 2 * n; ++k) {
        top[k] = ring(edgeR, k * half, yTop);
        middle[k] = ring(girdleR, k * half, 0.0);
        bottom[k] = ring(edgeR, k * half, yBottom);
    }
    // A bezel kite k spans table corner k (angle k*step), girdle point 2k and the two star apexes
    // beside it; by symmetry its plane holds the tangent at angle k*step, so the height of a
    // point on it depends only on the point's projection rho on that radial direction.
    const double bezelSlope = (yTop - yTable) / (edgeR - tableR);
    const double pavilionSlope = (yBottom - yCulet) / edgeR;
    const double tableEdge = tableR * std::cos(half);  // radius of a table edge's midpoint
    const double starR = tableEdge + starLength * (edgeR - tableEdge);
    const double lowerR = (1.0 - lowerLength) * edgeR;
    for (int k = 0; k < n; ++k) {
        table[k] = ring(tableR, k * step, yTable);
        const double starRho = starR * std::cos(half);
        star[k] = ring(starR, k * step + half, yTable + (starRho - tableR) * bezelSlope);
        const double lowerRho = lowerR * std::cos(half);
        lower[k] = ring(lowerR, k * step + half, yCulet + lowerRho * pavilionSlope);
    }
    const glm::dvec3 tableCentre(0.0, yTable, 0.0);
    const glm::dvec3 culet(0.0, yCulet, 0.0);
    const glm::dvec3 inside(0.0, 0.0, 0.0);

    Mesh mesh{"emerald", {}};
    auto tri = [&](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
        addFlatTriangle(mesh, a, b, c, inside);
    };
    for (int k = 0; k < n; ++k) {
        const int next = (k + 1) % n;
        const int prev = (k + n - 1) % n;
        const int g = 2 * k;       // girdle point under table corner k
        const int gm = 2 * k + 1;  // girdle point under star k
        const int gn = (2 * k + 2) % (2 * n);
        tri(tableCentre, table[k], table[next]);  // table
        tri(table[k], table[next], star[k]);      // star
        tri(table[k], star[prev], top[g]);        // bezel kite
        tri(table[k], top[g], star[k]);
        tri(star[k], top[g], top[gm]);  // upper girdle
        tri(star[k], top[gm], top[gn]);
        tri(culet, lower[prev], bottom[g]);  // pavilion main
        tri(culet, bottom[g], lower[k]);
        tri(lower[k], bottom[g], bottom[gm]);  // lower girdle
        tri(lower[k], bottom[gm], bottom[gn]);
    }
    for (int k = 0; k < 2 * n; ++k) {  // the girdle band: two strips of quads
        const int next = (k + 1) % (2 * n);
        tri(top[k], middle[k], middle[next]);
        tri(top[k], middle[next], top[next]);
        tri(middle[k], bottom[k], bottom[next]);
        tri(middle[k], bottom[next], middle[next]);
    }
    fitToExtent(mesh, kCrystalExtent);
    planarUvs(mesh, kCrystalExtent);
    return mesh;
}

}  // namespace assetgen
