#include "reference/polygon.hpp"

#include "reference/circle.hpp"

#include <glm/geometric.hpp>
#include <algorithm>

namespace srefl::ref {

PolygonVertices polygon_vertices(const std::vector<glm::dvec3>& vertices) {
    PolygonVertices V{};
    for (size_t i = 0; i < vertices.size() && i < V.size(); ++i) V[i] = vertices[i];
    return V;
}

double polygon_orientation(glm::dvec3 P, glm::dvec3 n, const PolygonVertices& V, int count) {
    glm::dvec3 area(0.0);
    for (int i = 0; i < count; ++i) area += glm::cross(V[i] - P, V[(i + 1) % count] - P);
    return glm::dot(area, n) > 0.0 ? 1.0 : -1.0;
}

double polygon_coverage(glm::dvec3 F, glm::dvec3 L, glm::dvec3 P, glm::dvec3 n, const PolygonVertices& V, int count) {
    const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
    if (!(a * b > 0.0) || !(L.y > 0.0)) return 0.0;
    const double s = b / (a + b);
    const glm::dvec3 q = (F - P) + s * (mirror_virtual_light(L, P, n) - F);  // Q - P
    if (q.y + P.y < 0.0) return 0.0;  // Q under the floor: the light met the floor first
    double lo = 0.0, hi = 0.0;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 vi = V[i] - P, vj = V[(i + 1) % count] - P;
        const double e = glm::dot(glm::cross(vj - vi, q - vi), n);
        lo = std::min(lo, e), hi = std::max(hi, e);
    }
    return lo >= 0.0 || hi <= 0.0 ? 1.0 : 0.0;
}

double polygon_irradiance_exact_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                                   const PolygonVertices& V, int count, double R) {
    return polygon_coverage(F, L, P, n, V, count) > 0.0 ? R * point_irradiance_at(F, N, mirror_virtual_light(L, P, n), I)
                                                        : 0.0;
}

double polygon_irradiance_exact(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                                const PolygonVertices& V, int count, double R) {
    return polygon_irradiance_exact_at(F, {0.0, 1.0, 0.0}, L, I, P, n, V, count, R);
}

PolygonPatch polygon_patch_paper(glm::dvec3 L, glm::dvec3 P, glm::dvec3 n, const PolygonVertices& V, int count) {
    PolygonPatch patch;
    const glm::dvec3 Lv = mirror_virtual_light(L, P, n);
    patch.virtual_light = Lv;
    if (!(L.y > 0.0) || glm::dot(L - P, n) == 0.0) return patch;
    for (int i = 0; i < count; ++i)
        if (!(V[i].y >= 0.0 && V[i].y < Lv.y)) return patch;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 p = Lv + (V[i] - Lv) * (Lv.y / (Lv.y - V[i].y));
        patch.points[i] = {p.x, 0.0, p.z};
    }
    patch.bounded = true;
    patch.count = count;
    return patch;
}

double polygon_irradiance_patch(glm::dvec3 F, const PolygonVertices& corners, int count, glm::dvec3 Lv, double RI) {
    if (count < 3) return 0.0;
    double lo = 0.0, hi = 0.0;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 p = corners[i], q = corners[(i + 1) % count];
        const double e = (q.x - p.x) * (F.z - p.z) - (q.z - p.z) * (F.x - p.x);
        lo = std::min(lo, e), hi = std::max(hi, e);
    }
    return lo >= 0.0 || hi <= 0.0 ? point_irradiance(F, Lv, RI) : 0.0;
}

double polygon_irradiance_paper(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                                const PolygonVertices& V, int count, double R) {
    const PolygonPatch patch = polygon_patch_paper(L, P, n, V, count);
    return patch.bounded ? polygon_irradiance_patch(F, patch.points, patch.count, patch.virtual_light, R * I)
                         : polygon_irradiance_exact(F, L, I, P, n, V, count, R);
}

}  // namespace srefl::ref
