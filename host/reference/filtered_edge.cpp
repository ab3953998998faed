#include "reference/filtered_edge.hpp"
#include "constants.hpp"

#include "reference/circle.hpp"
#include "reference/cone_trace_ellipse.hpp"
#include "reference/disc_polygon_overlap.hpp"
#include "reference/sized_light.hpp"
#include "reference/sphere.hpp"
#include "reference/polygon.hpp"
#include "reference/polygon_edge_cover.hpp"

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
    const glm::dvec3 Lv = mirror_virtual_light(L, P, n);
    const glm::dvec3 v = Lv - F;
    const double d2 = glm::dot(v, v), c = glm::dot(N, v);
    if (!(c > 0.0)) return 0.0;
    const double s = b / (a + b);
    const glm::dvec3 q = (F - P) + s * v;  // Q0 - P, in the plane
    if (q.y + P.y < 0.0) return 0.0;
    const double E = R * I * c / (d2 * std::sqrt(d2));
    // The light's trace (rho = 0: the point Q0) and the pixel's footprint about its center C.
    const ConeTraceEllipse e = cone_trace_ellipse(F, Lv, std::max(rho, 0.0), P, n);
    const glm::dvec3 m = P - e.center;
    const double dc = glm::length(m), A = glm::length(e.major), B = glm::length(e.minor);
    // Across the rim: towards P; at P any in-plane direction gives the same overlap.
    const glm::dvec3 u = dc > 0.0 ? m / dc
                         : B > 0.0 ? e.minor / B
                                   : glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
    const glm::dvec3 tr = glm::cross(n, u);  // along the rim
    const double wu = mirror_footprint_width(Fx, Fy, v, n, a, b, u), wt = mirror_footprint_width(Fx, Fy, v, n, a, b, tr);
    const double reach = A + std::hypot(wu, wt);
    if (dc + reach <= r) return E;
    if (dc - reach >= r) return 0.0;
    const double dv = std::sqrt(d2);
    const glm::dvec3 w = v / dv;
    const double tau = rho > 0.0 ? rho / std::sqrt((dv - rho) * (dv + rho)) : 0.0;
    // A point light or one whose trace is narrower than the pixel (the pixel dominates: the chart buys nothing, and a light near the mirror's plane
    // would cost it float32's digits), a rim point behind the chart or a light far larger than the
    // disc (as circle_irradiance_sized): the lens of the trace's support circle and the pixel in
    // quadrature, in the mirror's plane, the rim's bend over the blur along it ((ht2 - h2)/(8 r));
    // under h = r/50 the rim as straight.
    const double hl2 = std::pow(glm::dot(u, e.major), 2) + std::pow(glm::dot(u, e.minor), 2);  // the light's
    const bool light = tau > 0.0 && hl2 >= wu * wu;  // the chart where the light's trace outweighs the pixel
    const DiscRimGnomonic g = light ? disc_rim_gnomonic(F, w, P, n, r, u) : DiscRimGnomonic{};
    if (!light || !(g.k > 0.0) || (B > 0.0 && dc + r <= B) || g.kappa * tau > 1.75) {
        const double h2 = std::pow(glm::dot(u, e.major), 2) + std::pow(glm::dot(u, e.minor), 2) + wu * wu;
        const double ht2 = std::pow(glm::dot(tr, e.major), 2) + std::pow(glm::dot(tr, e.minor), 2) + wt * wt;
        const double h = std::sqrt(h2);
        const double fraction = h > 0.02 * r ? disc_overlap_fraction(dc + (ht2 - h2) / (8.0 * r), h, r)
                              : h > 0.0      ? halfplane_disc_fraction(r - dc - ht2 / (8.0 * r), h)
                                             : (dc <= r ? 1.0 : 0.0);
        return fraction > 0.0 ? E * fraction : 0.0;
    }
    // circle_irradiance_sized's chart (the cap of radius tau, the rim's osculating circle), the
    // pixel's footprint carried into the chart along nu and along the rim: a step dX of the plane
    // moves the chart by ((dX.nu) + t (dX.w))/k along nu, so mirror_footprint_width towards
    // (nu + t w)/k (its length scales the width) is the pixel's width there.
    const double t = -glm::dot(g.nu, g.xi);
    const glm::dvec3 T = glm::cross(w, g.nu);
    const double l = glm::dot(T, g.xi);
    const double pn = mirror_footprint_width(Fx, Fy, v, n, a, b, (g.nu + t * w) / g.k);
    const double pt = mirror_footprint_width(Fx, Fy, v, n, a, b, (T - l * w) / g.k);
    const double h2 = tau * tau + pn * pn, ht2 = tau * tau + pt * pt, h = std::sqrt(h2);
    if (!(h > 0.0)) return t >= 0.0 ? E : 0.0;
    const double rc = g.kappa > 1e-6 / h ? 1.0 / g.kappa : 1e6 * h;
    const double base = std::max(rc - t, 0.5 * rc), xx = l * l / (base * base);
    const double t_eff = t - base * xx / (std::sqrt(1.0 + xx) + 1.0);
    const glm::dvec3 z = glm::normalize(g.nu + g.xi / rc);
    // The light's weight, diluted by the blur: its slope keeps the mean shift (slope tau^2/4 = slope'
    // h^2/4), its radial term its share of the spread.
    const double share = tau * tau / h2;
    const double slope = tau > 0.0 ? share * std::clamp(glm::dot(N, z) / glm::dot(N, w), -1.0 / tau, 1.0 / tau) : 0.0;
    const double curv = tau > 0.0 ? share * share * std::min(2.0, 0.5 / (tau * tau)) : 0.0;
    // The rim bends away by x^2/(2 rc) along it: a blur wider along the rim (ht2) than across (h2)
    // meets it as if (ht2 - h2)/(8 rc) further off.
    const double fraction = disc_rim_fraction(t_eff - (ht2 - h2) / (8.0 * rc), h, rc, slope, curv);
    return fraction > 0.0 ? E * fraction : 0.0;
}

double polygon_irradiance_filtered(glm::dvec3 F, glm::dvec3 N, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double I,
                                   double rho, glm::dvec3 P, glm::dvec3 n, const std::array<glm::dvec3, 16>& V,
                                   int count, double R) {
    const PolygonMirrorLit lit = polygon_mirror_lit(F, N, L, rho, P, n);
    if (!lit.lit) return 0.0;
    const ConeTraceEllipse& e = lit.e;  // the light's trace as polygon_irradiance_sized takes it (relative to P)
    const glm::dvec3 X = e.center, v = lit.v;
    const double a = lit.a, b = lit.b, s = b / (a + b);
    // The pixel's footprint carried onto the plane (mirror_footprint_width's dQ: its width towards u
    // is |(u.dQx, u.dQy)|/sqrt(3)).
    const double g_q = a / ((a + b) * (a + b));
    const glm::dvec3 dQx = (1.0 - s) * Fx + g_q * glm::dot(Fx, n) * v, dQy = (1.0 - s) * Fy + g_q * glm::dot(Fy, n) * v;
    const auto [outside, lost, straddling, lone_t, lone_h, lone_u] = polygon_edge_cover(e, dQx, dQy, P, n, V, count);
    if (outside) return 0.0;
    double fraction = 1.0;
    if (straddling > 0) {
        // The blur as the ellipse whose squared support towards every u is h^2 above: the form
        // S = S_light + S_pixel on the plane, S_light = major major^T + minor minor^T, S_pixel =
        // (dQx dQx^T + dQy dQy^T)/3 (dQ as mirror_footprint_width). S = A A^T (Cholesky in e1, e2);
        // A^-1 takes the ellipse to the unit disc.
        const glm::dvec3 e1 = glm::normalize(glm::cross(n, std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0)));
        const glm::dvec3 e2 = glm::cross(n, e1);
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
            fraction = 1.0 - lost + glm::dot(gz, uz) * (2.0 / 3.0) * w2 * std::sqrt(w2) / kPi;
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
    const double d2 = glm::dot(v, v);
    return fraction > 0.0 ? R * I * glm::dot(N, v) / (d2 * std::sqrt(d2)) * fraction : 0.0;
}

double sphere_irradiance_paper_filtered(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double I, double rho,
                                        glm::dvec3 C, double r, double R) {
    const TangencyCircle t = sphere_tangency(L, C, r);
    return circle_irradiance_filtered(F, glm::dvec3(0, 1, 0), Fx, Fy, L, I, rho, t.center, t.normal, t.radius, R);
}

}  // namespace srefl::ref
