#include "reference/sized_light.hpp"

#include "reference/circle.hpp"
#include "reference/cone_trace_ellipse.hpp"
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
    const glm::dvec3 Lv = mirror_virtual_light(L, P, n), v = Lv - F;
    const double d2 = glm::dot(v, v), c = glm::dot(N, v);
    if (!(c > 0.0)) return 0.0;
    const double s = b / (a + b);
    const glm::dvec3 q = (F - P) + s * v;  // Q0 - P, in the plane
    if (q.y + P.y < 0.0) return 0.0;
    // The cone's trace, exactly: an ellipse about a center moved from Q0 along the tilt. A cone
    // that reaches the plane's direction (the light across the plane, F near it) has no bounded
    // trace: the light as a point there.
    const double vn = std::abs(glm::dot(v, n));
    const ConeTraceEllipse e = cone_trace_ellipse(F - P, Lv - P, vn - rho > 1e-6 * vn ? rho : 0.0, glm::dvec3(0.0), n);
    const glm::dvec3 X = e.center;  // relative to P
    const double orientation = polygon_orientation(P, n, V, count);
    double lost = 0.0, lone_h = 0.0, lone_t = 0.0;
    glm::dvec3 lone_u(0.0);
    int straddling = 0;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 vi = V[i] - P, edge = V[(i + 1) % count] - V[i];
        const glm::dvec3 m = orientation * glm::cross(n, edge);  // inward, |edge| long
        const glm::dvec3 u = m / glm::length(m);
        const double t = glm::dot(u, X - vi);  // the trace's center's distance inside the edge
        const double um = glm::dot(u, e.major), uv = glm::dot(u, e.minor);
        const double h = std::sqrt(um * um + uv * uv);  // the trace's support towards the edge
        if (t <= -h) return 0.0;                       // h = 0: a step
        if (std::abs(t) < h) ++straddling, lone_h = h, lone_t = t, lone_u = u;
        lost += 1.0 - halfplane_disc_fraction(t, h);
    }
    double fraction = 1.0;
    if (straddling > 0) {
        // The weight over the trace, per unit area of the plane: (N.D) |n.D|/|D|^4, D = X - F, |n.D|
        // = |b| fixed; linear about the center, w_c (1 + g.(X - X_c)), g = N/(N.D) - 4 D/|D|^2. Its
        // mean over the trace is w_c (the ellipse's moment about its center is 0), so the fraction
        // is f + g.M/area, M the first moment of trace and outline about X_c: in the unit disc's
        // frame (X - X_c = major z1 + minor z2) f + (g.major, g.minor).m.
        const glm::dvec3 D = X - (F - P);
        const glm::dvec3 g = N / glm::dot(N, D) - (4.0 / glm::dot(D, D)) * D;
        const glm::dvec2 gz(glm::dot(g, e.major), glm::dot(g, e.minor));
        if (straddling == 1) {
            // One edge: its half-plane, exact and trig-free; the moment (2/3)(1 - x^2)^(3/2)/pi along
            // the edge's inward normal in the unit disc's frame, (u.major, u.minor)/h, x = t/h.
            const double x = lone_t / lone_h, w2 = std::max(0.0, (1.0 - x) * (1.0 + x));
            const glm::dvec2 uz = glm::dvec2(glm::dot(lone_u, e.major), glm::dot(lone_u, e.minor)) / lone_h;
            fraction = 1.0 - lost + glm::dot(gz, uz) * (2.0 / 3.0) * w2 * std::sqrt(w2) / M_PI;
        } else {
            // Two edges or more: the trace to the unit disc (lines stay lines, the outline convex).
            const double major2 = glm::dot(e.major, e.major), minor2 = glm::dot(e.minor, e.minor);
            std::array<glm::dvec2, 16> W{};
            for (int i = 0; i < count; ++i) {
                const glm::dvec3 x = (V[i] - P) - X;
                W[i] = glm::dvec2(glm::dot(x, e.major) / major2, glm::dot(x, e.minor) / minor2);
            }
            const glm::dvec3 o = disc_polygon_overlap(W, count);
            fraction = o.x + glm::dot(gz, glm::dvec2(o.y, o.z));
        }
        // Under 1e-6 (a trace that grazes the outline): 0, as the exact integral's; the GLSL twin's
        // float rounding is ~1e-7 there, and the maps' edge refinement tests E > 0.
        fraction = fraction < 1e-6 ? 0.0 : std::min(fraction, 1.0);
    }
    return fraction > 0.0 ? R * I * c / (d2 * std::sqrt(d2)) * fraction : 0.0;
}

double sphere_irradiance_paper_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 C,
                                     double r, double R) {
    const TangencyCircle t = sphere_tangency(L, C, r);
    return circle_irradiance_sized(F, N, L, I, rho, t.center, t.normal, t.radius, R);
}

}  // namespace srefl::ref
