#include "reference/filtered_edge.hpp"

#include "reference/circle.hpp"
#include "reference/cone_trace_ellipse.hpp"
#include "reference/disc_polygon_overlap.hpp"
#include "reference/sized_light.hpp"
#include "reference/sphere.hpp"
#include "reference/polygon.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

double mirror_footprint_width(glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 v, glm::dvec3 n, double a, double b,
                              glm::dvec3 u) {
    const double s = b / (a + b);
    const double g = a / ((a + b) * (a + b)) * glm::dot(v, u);
    const double wx = (1.0 - s) * glm::dot(Fx, u) + g * glm::dot(Fx, n);
    const double wy = (1.0 - s) * glm::dot(Fy, u) + g * glm::dot(Fy, n);
    return std::sqrt((wx * wx + wy * wy) / 3.0);
}

double circle_irradiance_filtered(glm::dvec3 F, glm::dvec3 N, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double I,
                                  double rho, glm::dvec3 P, glm::dvec3 n, double r, double R) {
    const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
    if (a * b <= 0.0 || L.y <= 0.0) return 0.0;
    const glm::dvec3 v = mirror_virtual_light(L, P, n) - F;
    const double d2 = glm::dot(v, v), c = glm::dot(N, v);
    if (!(c > 0.0)) return 0.0;
    const double s = b / (a + b);
    const glm::dvec3 q = (F - P) + s * v;  // Q0 - P, in the plane
    const double q2 = glm::dot(q, q);
    if (q.y + P.y < 0.0) return 0.0;
    // Across the rim: radially; at the center any in-plane direction gives the same overlap.
    const glm::dvec3 u = q2 > 0.0 ? q / std::sqrt(q2)
                                  : glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 t = glm::cross(n, u);  // along the rim
    const double vn = glm::dot(v, n);
    const double uvt = glm::dot(u, v - vn * n), tvt = glm::dot(t, v - vn * n);
    const double k = s * rho / std::sqrt(std::max(1e-300, 1.0 - rho * rho / d2));
    const double wu = mirror_footprint_width(Fx, Fy, v, n, a, b, u), wt = mirror_footprint_width(Fx, Fy, v, n, a, b, t);
    const double h2 = k * k * (1.0 + uvt * uvt / (vn * vn)) + wu * wu;
    const double ht2 = k * k * (1.0 + tvt * tvt / (vn * vn)) + wt * wt;
    const double h = std::sqrt(h2), d = std::sqrt(q2);
    // The rim's bend over the blur along it (ht2/(8 r)), beyond the lens's own disc's (h2/(8 r));
    // under r/50 the rim as straight (the lens's tiny segment is unstable in float).
    const double fraction = h > 0.02 * r ? disc_overlap_fraction(d + (ht2 - h2) / (8.0 * r), h, r)
                          : h > 0.0      ? halfplane_disc_fraction(r - d - ht2 / (8.0 * r), h)
                                         : (q2 <= r * r ? 1.0 : 0.0);
    return fraction > 0.0 ? R * I * c / (d2 * std::sqrt(d2)) * fraction : 0.0;
}

double polygon_irradiance_filtered(glm::dvec3 F, glm::dvec3 N, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double I,
                                   double rho, glm::dvec3 P, glm::dvec3 n, const std::array<glm::dvec3, 16>& V,
                                   int count, double R) {
    const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
    if (a * b <= 0.0 || L.y <= 0.0) return 0.0;
    const glm::dvec3 Lv = mirror_virtual_light(L, P, n), v = Lv - F;
    const double d2 = glm::dot(v, v), c = glm::dot(N, v);
    if (!(c > 0.0)) return 0.0;
    const double s = b / (a + b);
    const glm::dvec3 q = (F - P) + s * v;  // Q0 - P, in the plane
    if (q.y + P.y < 0.0) return 0.0;
    // The light's trace as polygon_irradiance_sized takes it (cone_trace_ellipse, relative to P).
    const double vn = std::abs(glm::dot(v, n));
    const ConeTraceEllipse e = cone_trace_ellipse(F - P, Lv - P, vn - rho > 1e-6 * vn ? rho : 0.0, glm::dvec3(0.0), n);
    const glm::dvec3 X = e.center;
    const double orientation = polygon_orientation(P, n, V, count);
    double lost = 0.0, lone_t = 0.0, lone_h = 0.0;
    glm::dvec3 lone_u(0.0);
    int straddling = 0;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3 m = orientation * glm::cross(n, V[(i + 1) % count] - V[i]);  // inward
        const glm::dvec3 u = m / glm::length(m);
        const double t = glm::dot(u, X - (V[i] - P));
        const double um = glm::dot(u, e.major), uv = glm::dot(u, e.minor);
        const double w = mirror_footprint_width(Fx, Fy, v, n, a, b, u);
        const double h = std::sqrt(um * um + uv * uv + w * w);
        if (t <= -h) return 0.0;
        if (std::abs(t) < h) ++straddling, lone_t = t, lone_h = h, lone_u = u;
        lost += 1.0 - halfplane_disc_fraction(t, h);
    }
    double fraction = 1.0;
    if (straddling > 0) {
        // The blur as the ellipse whose squared support towards every u is h^2 above: the form
        // S = S_light + S_pixel on the plane, S_light = major major^T + minor minor^T, S_pixel =
        // (dQx dQx^T + dQy dQy^T)/3 (dQ as mirror_footprint_width). S = A A^T (Cholesky in e1, e2);
        // A^-1 takes the ellipse to the unit disc.
        const glm::dvec3 e1 = glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
        const glm::dvec3 e2 = glm::cross(n, e1);
        const double g_q = a / ((a + b) * (a + b));
        const glm::dvec3 dQx = (1.0 - s) * Fx + g_q * glm::dot(Fx, n) * v, dQy = (1.0 - s) * Fy + g_q * glm::dot(Fy, n) * v;
        const double M1 = glm::dot(e.major, e1), M2 = glm::dot(e.major, e2), m1 = glm::dot(e.minor, e1), m2 = glm::dot(e.minor, e2);
        const double x1 = glm::dot(dQx, e1), x2 = glm::dot(dQx, e2), y1 = glm::dot(dQy, e1), y2 = glm::dot(dQy, e2);
        const double S11 = M1 * M1 + m1 * m1 + (x1 * x1 + y1 * y1) / 3.0;
        const double S12 = M1 * M2 + m1 * m2 + (x1 * x2 + y1 * y2) / 3.0;
        const double S22 = M2 * M2 + m2 * m2 + (x2 * x2 + y2 * y2) / 3.0;
        const double flat_floor = 1e-12 * (S11 + S22);  // a blur flat to a segment: keep A invertible
        const double l11 = std::sqrt(std::max(S11, flat_floor)), l21 = S12 / l11;
        const double l22 = std::sqrt(std::max(S22 - l21 * l21, flat_floor));
        // The light's weight, linear over its trace with gradient g (polygon_irradiance_sized), seen
        // through the blur: the light's part of an offset is S_light S^-1 of the whole (as for
        // Gaussians), so in the disc's frame the pull is A^-1 S_light g (A^T g without the pixel).
        const glm::dvec3 D = X - (F - P);
        const glm::dvec3 g = N / glm::dot(N, D) - (4.0 / glm::dot(D, D)) * D;
        const glm::dvec3 Sg = glm::dot(g, e.major) * e.major + glm::dot(g, e.minor) * e.minor;
        const double gz1 = glm::dot(Sg, e1) / l11;
        const glm::dvec2 gz(gz1, (glm::dot(Sg, e2) - l21 * gz1) / l22);
        if (straddling == 1) {
            // One edge: its half-plane; the moment along its normal in the disc's frame, A^T u/h.
            const double u1 = glm::dot(lone_u, e1), u2 = glm::dot(lone_u, e2);
            const glm::dvec2 uz = glm::dvec2(l11 * u1 + l21 * u2, l22 * u2) / lone_h;
            const double x = lone_t / lone_h, w2 = std::max(0.0, (1.0 - x) * (1.0 + x));
            fraction = 1.0 - lost + glm::dot(gz, uz) * (2.0 / 3.0) * w2 * std::sqrt(w2) / M_PI;
        } else {
            std::array<glm::dvec2, 16> W{};
            for (int i = 0; i < count; ++i) {
                const glm::dvec3 x = (V[i] - P) - X;
                const double c1 = glm::dot(x, e1) / l11;
                W[i] = glm::dvec2(c1, (glm::dot(x, e2) - l21 * c1) / l22);
            }
            const glm::dvec3 o = disc_polygon_overlap(W, count);
            fraction = o.x + glm::dot(gz, glm::dvec2(o.y, o.z));
        }
        fraction = fraction < 1e-6 ? 0.0 : std::min(fraction, 1.0);  // as polygon_irradiance_sized
    }
    return fraction > 0.0 ? R * I * c / (d2 * std::sqrt(d2)) * fraction : 0.0;
}

double sphere_irradiance_paper_filtered(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double I, double rho,
                                        glm::dvec3 C, double r, double R) {
    const TangencyCircle t = sphere_tangency(L, C, r);
    return circle_irradiance_filtered(F, glm::dvec3(0, 1, 0), Fx, Fy, L, I, rho, t.center, t.normal, t.radius, R);
}

}  // namespace srefl::ref
