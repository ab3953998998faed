#include "reference/sized_light.hpp"

#include "reference/circle.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

double disc_overlap_fraction(double d, double r1, double r2) {
    if (d + r1 <= r2) return 1.0;
    if (d >= r1 + r2) return 0.0;
    if (d + r2 <= r1) return r2 * r2 / (r1 * r1);
    // The lens: two circular segments; c1, c2 the cosines of the half-angles the chord subtends.
    const double c1 = std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0);
    const double c2 = std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0);
    const double area = r1 * r1 * (std::acos(c1) - c1 * std::sqrt(1.0 - c1 * c1)) +
                        r2 * r2 * (std::acos(c2) - c2 * std::sqrt(1.0 - c2 * c2));
    return std::clamp(area / (M_PI * r1 * r1), 0.0, 1.0);
}

double circle_irradiance_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 P,
                               glm::dvec3 n, double r, double R) {
    const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
    if (a * b <= 0.0 || L.y <= 0.0) return 0.0;
    const glm::dvec3 v = mirror_virtual_light(L, P, n) - F;
    const double d2 = glm::dot(v, v), c = glm::dot(N, v);
    if (!(c > 0.0)) return 0.0;
    const double s = b / (a + b);
    const glm::dvec3 q = (F - P) + s * v;  // Q0 - P, in the plane
    const double q2 = glm::dot(q, q);
    if (q.y + P.y < 0.0) return 0.0;  // the axis crosses the plane under the floor (as disc_coverage)
    const double vn = glm::dot(v, n);
    const glm::dvec3 vt = v - vn * n;
    const double k = s * rho / std::sqrt(std::max(1e-300, 1.0 - rho * rho / d2));
    const double uvt2 = q2 > 0.0 ? glm::dot(q, vt) * glm::dot(q, vt) / q2 : 0.0;
    const double h = k * std::sqrt(1.0 + uvt2 / (vn * vn));
    const double fraction = h > 0.0 ? disc_overlap_fraction(std::sqrt(q2), h, r) : (q2 <= r * r ? 1.0 : 0.0);
    return fraction > 0.0 ? R * I * c / (d2 * std::sqrt(d2)) * fraction : 0.0;
}

double halfplane_disc_fraction(double t, double h) {
    if (t >= h) return 1.0;
    if (t <= -h) return 0.0;
    const double x = t / h;
    return 0.5 + (x * std::sqrt(1.0 - x * x) + std::asin(x)) / M_PI;
}

double polygon_irradiance_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 P,
                                glm::dvec3 n, const std::array<glm::dvec3, 16>& V, int count, double R) {
    const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
    if (a * b <= 0.0 || L.y <= 0.0) return 0.0;
    const glm::dvec3 v = mirror_virtual_light(L, P, n) - F;
    const double d2 = glm::dot(v, v), c = glm::dot(N, v);
    if (!(c > 0.0)) return 0.0;
    const double s = b / (a + b);
    const glm::dvec3 q = (F - P) + s * v;  // Q0 - P, in the plane
    if (q.y + P.y < 0.0) return 0.0;
    const double vn = glm::dot(v, n);
    const glm::dvec3 vt = v - vn * n;
    const double k = s * rho / std::sqrt(std::max(1e-300, 1.0 - rho * rho / d2));
    // The winding: the sign of the polygon's area about n, so that every edge's normal points in.
    glm::dvec3 area(0.0);
    for (int i = 0; i < count; ++i) area += glm::cross(V[i] - P, V[(i + 1) % count] - P);
    const double orientation = glm::dot(area, n) > 0.0 ? 1.0 : -1.0;
    double lost = 0.0;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 vi = V[i] - P, edge = V[(i + 1) % count] - V[i];
        const glm::dvec3 m = orientation * glm::cross(n, edge);  // inward, |edge| long
        const double len = glm::length(m);
        const double t = glm::dot(m, q - vi) / len;               // Q0's distance inside the edge
        const double mvt = glm::dot(m, vt) / len;
        const double h = k * std::sqrt(1.0 + mvt * mvt / (vn * vn));  // the trace's support towards the edge
        lost += 1.0 - halfplane_disc_fraction(t, h);  // h = 0: a step
    }
    const double fraction = std::max(0.0, 1.0 - lost);
    return fraction > 0.0 ? R * I * c / (d2 * std::sqrt(d2)) * fraction : 0.0;
}

}  // namespace srefl::ref
