#include "reference/sized_light.hpp"

#include "reference/circle.hpp"
#include "reference/disc_polygon_overlap.hpp"
#include "reference/sphere.hpp"
#include "reference/polygon.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

double circular_segment(double s, double c) {
    // Double keeps digits the float32 twin cannot: the series only where it is exact to double
    // (s <= 0.01: truncation ~1e-21 relative), atan2 elsewhere (cancellation <= 2e-12 relative).
    if (c > 0.0 && s <= 0.01) {
        const double s2 = s * s;
        return s2 * s * (2.0 / 3.0 + s2 * (0.2 + s2 * (3.0 / 28.0 + s2 * (5.0 / 72.0 + s2 * (35.0 / 704.0)))));
    }
    return std::atan2(s, c) - s * c;
}

double disc_overlap_chord_offset(double d, double ri, double rj) {
    const double num = d <= std::min(ri, rj) ? (ri - rj) * (ri + rj) + d * d
                       : ri <= std::min(d, rj) ? (d - rj) * (d + rj) + ri * ri
                                               : d * d + ri * ri - rj * rj;
    return num / (2.0 * d);
}

double disc_overlap_fraction(double d, double r1, double r2) {
    if (d + r1 <= r2) return 1.0;
    if (d >= r1 + r2) return 0.0;
    if (d + r2 <= r1) return r2 * r2 / (r1 * r1);
    // The lens: two circular segments; y the half-chord (from the triangle's area, stable Heron),
    // x1, x2 the signed distances of the chord from each center.
    const double a = std::max({d, r1, r2}), c = std::min({d, r1, r2});
    const double b = std::max(std::min(d, r1), std::min(std::max(d, r1), r2));
    const double K4 = std::sqrt(std::max(0.0, (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c))));
    const double y = 0.5 * K4 / d;
    const double x1 = disc_overlap_chord_offset(d, r1, r2), x2 = disc_overlap_chord_offset(d, r2, r1);
    const double area = r1 * r1 * circular_segment(std::min(y / r1, 1.0), std::clamp(x1 / r1, -1.0, 1.0)) +
                        r2 * r2 * circular_segment(std::min(y / r2, 1.0), std::clamp(x2 / r2, -1.0, 1.0));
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
    const double x = std::abs(t / h);
    const double beyond = circular_segment(std::sqrt((1.0 - x) * (1.0 + x)), x) / M_PI;
    return t > 0.0 ? 1.0 - beyond : beyond;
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
    const double orientation = polygon_orientation(P, n, V, count);
    double lost = 0.0;
    int straddling = 0;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 vi = V[i] - P, edge = V[(i + 1) % count] - V[i];
        const glm::dvec3 m = orientation * glm::cross(n, edge);  // inward, |edge| long
        const double len = glm::length(m);
        const double t = glm::dot(m, q - vi) / len;               // Q0's distance inside the edge
        const double mvt = glm::dot(m, vt) / len;
        const double h = k * std::sqrt(1.0 + mvt * mvt / (vn * vn));  // the trace's support towards the edge
        if (t <= -h) return 0.0;                                       // h = 0: a step
        straddling += std::abs(t) < h;
        lost += 1.0 - halfplane_disc_fraction(t, h);
    }
    double fraction = 1.0 - lost;  // exact while at most one edge crosses the trace
    if (straddling >= 2) {
        // The trace's ellipse (semi-axes k across v_t, k |v|/|v.n| along it) taken to the unit disc:
        // the polygon's image is convex, the area fraction the same.
        const double vt_len = glm::length(vt);
        const glm::dvec3 e2 = vt_len > 1e-9 * std::sqrt(d2)
                                  ? vt / vt_len
                                  : glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
        const glm::dvec3 e1 = glm::cross(n, e2);
        const double sx = 1.0 / k, sy = std::abs(vn) / (std::sqrt(d2) * k);
        std::array<glm::dvec2, 16> W{};
        for (int i = 0; i < count; ++i) {
            const glm::dvec3 x = (V[i] - P) - q;
            W[i] = glm::dvec2(glm::dot(x, e1) * sx, glm::dot(x, e2) * sy);
        }
        fraction = disc_polygon_overlap(W, count).x;
    }
    return fraction > 0.0 ? R * I * c / (d2 * std::sqrt(d2)) * fraction : 0.0;
}

double sphere_irradiance_paper_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 C,
                                     double r, double R) {
    const TangencyCircle t = sphere_tangency(L, C, r);
    return circle_irradiance_sized(F, N, L, I, rho, t.center, t.normal, t.radius, R);
}

}  // namespace srefl::ref
