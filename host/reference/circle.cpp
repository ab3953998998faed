#include "reference/circle.hpp"

#include <glm/geometric.hpp>
#include <cmath>

namespace srefl::ref {

glm::dvec3 mirror_virtual_light(glm::dvec3 L, glm::dvec3 P, glm::dvec3 n) {
    return L - 2.0 * glm::dot(L - P, n) * n;
}

glm::dvec3 circle_patch_paper(glm::dvec3 L, glm::dvec3 P, double r) {
    const double d = P.y;
    const double h = d - L.y;  // docs/physics.md: eq. (4) and (5) disagree on its sign; this is right
    if (h <= 0.0 || L.y <= 0.0) return {0.0, 0.0, -1.0};
    const double xs = P.x - d * (L.x - P.x) / h;  // eq. (2)
    const double zs = P.z - d * (L.z - P.z) / h;
    const double r1 = r * (2.0 * d - L.y) / h;    // eq. (3)
    return {xs, zs, r1};
}

double circle_coverage_paper(glm::dvec3 F, glm::dvec3 L, glm::dvec3 P, double r) {
    const glm::dvec3 spot = circle_patch_paper(L, P, r);  // not "patch": a GLSL reserved word
    const glm::dvec2 q{F.x - spot.x, F.z - spot.y};
    return glm::dot(q, q) <= spot.z * spot.z && spot.z > 0.0 ? 1.0 : 0.0;
}

double disc_coverage(glm::dvec3 F, glm::dvec3 L, glm::dvec3 P, glm::dvec3 n, double r) {
    const double a = glm::dot(L - P, n);  // the light's signed distance to the plane
    const double b = glm::dot(F - P, n);  // the floor point's
    if (a * b <= 0.0 || L.y <= 0.0) return 0.0;  // opposite sides, on the plane, or light underground
    // Q = F + s (L' - F) with (Q - P).n = 0; (L' - F).n = -a - b, so s = b/(a + b) in (0, 1):
    // a sum of two same-sign terms, never a difference, so it cannot cancel as a -> 0.
    const double s = b / (a + b);
    const glm::dvec3 Lv = mirror_virtual_light(L, P, n);
    const glm::dvec3 q = (F - P) + s * (Lv - F);  // Q - P, formed relative to P
    return glm::dot(q, q) <= r * r && q.y + P.y >= 0.0 ? 1.0 : 0.0;
}

double point_irradiance_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 Lv, double I) {
    const glm::dvec3 v = Lv - F;
    const double d2 = glm::dot(v, v), c = glm::dot(N, v);
    return c > 0.0 ? I * c / (d2 * std::sqrt(d2)) : 0.0;
}

double point_irradiance(glm::dvec3 F, glm::dvec3 Lv, double I) { return point_irradiance_at(F, {0.0, 1.0, 0.0}, Lv, I); }

double circle_irradiance_exact_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                                  double r, double R) {
    const double lit = disc_coverage(F, L, P, n, r);
    return lit > 0.0 ? R * point_irradiance_at(F, N, mirror_virtual_light(L, P, n), I) : 0.0;
}

double circle_irradiance_exact(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                               double r, double R) {
    return circle_irradiance_exact_at(F, {0.0, 1.0, 0.0}, L, I, P, n, r, R);
}

double circle_irradiance_patch(glm::dvec3 F, glm::dvec3 spot, glm::dvec3 Lv, double RI) {
    const glm::dvec2 q{F.x - spot.x, F.z - spot.y};
    return glm::dot(q, q) <= spot.z * spot.z && spot.z > 0.0 ? point_irradiance(F, Lv, RI) : 0.0;
}

double circle_irradiance_paper_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P, double r,
                                  double R) {
    // circle_patch_paper's arithmetic with heights from F.y (F.y = 0 gives it exactly); its
    // sentinel L.y <= 0 is the floor's and is tested on L.y itself, so yl < 0 is a receiver above the light.
    // A light above the disc reflects upwards: the same construction mirrored (heights measured
    // downwards, up = -1), for receivers above the disc.
    const double up = L.y < P.y ? 1.0 : -1.0;
    const double d = up * (P.y - F.y), yl = up * (L.y - F.y);
    const double h = d - yl;
    if (h <= 0.0 || L.y <= 0.0 || d <= 0.0) return 0.0;
    const double xs = P.x - d * (L.x - P.x) / h;  // eq. (2)
    const double zs = P.z - d * (L.z - P.z) / h;
    const double r1 = r * (2.0 * d - yl) / h;     // eq. (3)
    const glm::dvec2 q{F.x - xs, F.z - zs};
    return glm::dot(q, q) <= r1 * r1 && r1 > 0.0
               ? point_irradiance_at(F, N, mirror_virtual_light(L, P, {0.0, -1.0, 0.0}), R * I)
               : 0.0;
}

double circle_irradiance_paper(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 P, double r, double R) {
    return circle_irradiance_paper_at(F, {0.0, 1.0, 0.0}, L, I, P, r, R);
}

}  // namespace srefl::ref
