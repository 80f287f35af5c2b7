#include "mesh.hpp"

#include <algorithm>
#include <limits>

#include <glm/geometric.hpp>

namespace assetgen {

glm::dvec3 faceNormal(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return glm::normalize(glm::cross(b - a, c - a));
}

void addFlatTriangle(Mesh& mesh, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                     const glm::dvec3& outwardFrom) {
    glm::dvec3 n = faceNormal(a, b, c);
    const glm::dvec3 centroid = (a + b + c) / 3.0;
    Triangle t;
    if (glm::dot(n, centroid - outwardFrom) >= 0.0) {
        t = {Corner{a, {}, n}, Corner{b, {}, n}, Corner{c, {}, n}};
    } else {
        n = -n;
        t = {Corner{a, {}, n}, Corner{c, {}, n}, Corner{b, {}, n}};
    }
    mesh.triangles.push_back(t);
}

void fitToExtent(Mesh& mesh, double extent) {
    glm::dvec3 lo(std::numeric_limits<double>::max());
    glm::dvec3 hi(std::numeric_limits<double>::lowest());
    for (const Triangle& t : mesh.triangles) {
        for (const Corner& c : t) {
            lo = glm::min(lo, c.position);
            hi = glm::max(hi, c.position);
        }
    }
    const glm::dvec3 centre = (lo + hi) * 0.5;
    const glm::dvec3 size = hi - lo;
    const double scale = extent / std::max({size.x, size.y, size.z});
    for (Triangle& t : mesh.triangles) {
        for (Corner& c : t) c.position = (c.position - centre) * scale;
    }
}

void planarUvs(Mesh& mesh, double extent) {
    for (Triangle& t : mesh.triangles) {
        for (Corner& c : t) c.uv = {c.position.x / extent + 0.5, c.position.z / extent + 0.5};
    }
}

}  // namespace assetgen
