#include "reference/floor_band.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <optional>

namespace srefl::ref {
namespace {

// The lines both tests share, for the mirror plane through P with unit normal n: nullopt where no
// path reflects at F (the forms give 0), else the reflection point Q0 - P and the blur's reach
// from Q0, infinite where the light's cone does not close on the plane (m^2 <= 0 or NaN: near).
struct FloorBand {
    glm::dvec3 q;
    double reach;
};
std::optional<FloorBand> floor_band(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double rho, glm::dvec3 P,
                                    glm::dvec3 n) {
    const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
    const glm::dvec3 v = L - 2.0 * a * n - F;
    const double d2 = glm::dot(v, v), c = v.y;
    if (a * b <= 0.0 || L.y <= 0.0 || c <= 0.0) return std::nullopt;
    const double s = b / (a + b);
    const glm::dvec3 q = (F - P) + s * v;
    if (q.y + P.y < 0.0) return std::nullopt;
    const double g = a / ((a + b) * (a + b));
    const glm::dvec3 dQx = (1.0 - s) * Fx + (g * glm::dot(Fx, n)) * v;
    const glm::dvec3 dQy = (1.0 - s) * Fy + (g * glm::dot(Fy, n)) * v;
    const double vn = glm::dot(v, n), vt2 = std::max(d2 - vn * vn, 0.0);
    const double m2 = (std::abs(vn) - rho) * (std::abs(vn) + rho);
    if (!(m2 > 0.0)) return FloorBand{q, INFINITY};
    const double reach = (std::abs(b) * std::sqrt(vt2 + m2) + std::abs(s) * rho * std::sqrt(vt2)) * rho / m2 +
                         std::sqrt((glm::dot(dQx, dQx) + glm::dot(dQy, dQy)) / 3.0);
    return FloorBand{q, reach};
}

}  // namespace

bool floor_circle_near(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double rho, glm::dvec3 P, glm::dvec3 n,
                       double r) {
    const std::optional<FloorBand> band = floor_band(F, Fx, Fy, L, rho, P, n);
    if (!band) return false;
    return !(std::abs(glm::length(band->q) - r) > 1.001 * band->reach + 1e-5 * r);
}

bool floor_polygon_near(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double rho,
                        const std::vector<glm::dvec3>& V) {
    const size_t count = V.size();
    glm::dvec3 P(0.0);
    for (const glm::dvec3& x : V) P += x / double(count);
    const glm::dvec3 n = glm::normalize(glm::cross(V[1] - V[0], V[2] - V[0]));
    const std::optional<FloorBand> band = floor_band(F, Fx, Fy, L, rho, P, n);
    if (!band) return false;
    glm::dvec3 area(0.0);
    for (size_t i = 0; i < count; ++i) area += glm::cross(V[i] - P, V[(i + 1) % count] - P);
    const double orientation = glm::dot(area, n) > 0.0 ? 1.0 : -1.0;
    double least = 1e300, size = 0.0;
    for (size_t i = 0; i < count; ++i) {
        const glm::dvec3 m = orientation * glm::cross(n, V[(i + 1) % count] - V[i]);
        least = std::min(least, glm::dot(m / glm::length(m), band->q - (V[i] - P)));
        size = std::max(size, glm::dot(m, m));
    }
    return !(std::abs(least) > 1.001 * band->reach + 1e-5 * std::sqrt(size));
}

}  // namespace srefl::ref
