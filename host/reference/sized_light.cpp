#include "reference/sized_light.hpp"
#include "constants.hpp"

#include "reference/circle.hpp"
#include "reference/cone_trace_ellipse.hpp"
#include "reference/disc_polygon_overlap.hpp"
#include "reference/sphere.hpp"
#include "reference/polygon.hpp"
#include "reference/polygon_edge_cover.hpp"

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
    return std::clamp(area / (kPi * r1 * r1), 0.0, 1.0);
}

double disc_rim_fraction(double t, double h, double rc, double slope, double curv) {
    if (t >= h) return 1.0;
    if (t <= -h) return 0.0;
    const double d = rc - t;  // the disc's center from the circle's
    double area, moment, polar;  // the lens's integrals of 1, x and |xi|^2 about the circle's center
    if (2.0 * rc - t <= h) {     // the disc wholly inside the circle
        area = kPi * rc * rc, moment = d * area, polar = area * (0.5 * rc * rc + d * d);
    } else {
        // The chord's signed offsets x1 (from the circle's center, towards the disc's) and x2 = d -
        // x1 (from the disc's center, back), from t: (d^2 + h^2 - rc^2)/(2 d) = (h^2 - t (2 rc - t))/(2 d).
        const double x1 = std::clamp((h * h - t * (2.0 * rc - t)) / (2.0 * d), -h, h), x2 = d - x1;
        const double y = std::sqrt(std::max(0.0, (h - x1) * (h + x1)));  // the half-chord
        const double A1 = h * h * circular_segment(std::min(y / h, 1.0), x1 / h);
        const double A2 = rc * rc * circular_segment(std::min(y / rc, 1.0), std::clamp(x2 / rc, -1.0, 1.0));
        area = A1 + A2;
        moment = d * A2;  // the circle's segment's (2/3) y^3 and the disc's -(2/3) y^3 cancel
        const double y3 = y * y * y;
        // The disc's segment about the circle's center: exactly (rc^2/2 + d^2) A2 + y^3 x2/3 - 4 d y^3/3
        // (a difference of terms ~ rc y^3); past rc = 30 h its thin sliver's A2 (x1^2 + y^2/5).
        const double polar2 = rc <= 30.0 * h ? (0.5 * rc * rc + d * d) * A2 + y3 * x2 / 3.0 - 4.0 * d * y3 / 3.0
                                             : A2 * (x1 * x1 + 0.2 * y * y);
        polar = 0.5 * h * h * A1 + y3 * x1 / 3.0 + polar2;
    }
    const double whole = kPi * h * h * (1.0 - 0.5 * curv * h * h);
    return std::clamp((area + slope * moment - curv * polar) / whole, 0.0, 1.0);
}

DiscRimGnomonic disc_rim_gnomonic(glm::dvec3 F, glm::dvec3 w, glm::dvec3 P, glm::dvec3 n, double r, glm::dvec3 u) {
    // X(phi) = P - r (u cos phi - t sin phi): X(0) = P - r u, X' = r t, X'' = r u (inwards).
    const glm::dvec3 t = glm::cross(n, u);
    const glm::dvec3 Y = P - r * u - F, Y1 = r * t, Y2 = r * u;
    const double k = glm::dot(w, Y), k1 = glm::dot(w, Y1), k2 = glm::dot(w, Y2);
    // xi = Y/k - w and its derivatives along the rim (the chart is the projection from F).
    const glm::dvec3 xi = (Y - k * w) / k;
    const glm::dvec3 xi1 = (Y1 - k1 * (xi + w)) / k;
    const glm::dvec3 xi2 = (Y2 - 2.0 * k1 * xi1 - k2 * (xi + w)) / k;
    const double sp2 = glm::dot(xi1, xi1);
    // Inwards: the image of a step along u, less its part along the image's tangent.
    const glm::dvec3 in = (u - glm::dot(w, u) * (xi + w)) / k;
    const glm::dvec3 nu = glm::normalize(in - (glm::dot(in, xi1) / sp2) * xi1);
    return {xi, nu, std::max(0.0, glm::dot(xi2, nu) / sp2), k};
}

double circle_irradiance_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 P,
                               glm::dvec3 n, double r, double R) {
    const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
    if (a * b <= 0.0 || L.y <= 0.0) return 0.0;
    const glm::dvec3 Lv = mirror_virtual_light(L, P, n);
    const glm::dvec3 v = Lv - F;
    const double d2 = glm::dot(v, v), c = glm::dot(N, v);
    if (!(c > 0.0)) return 0.0;
    const double s = b / (a + b);
    const glm::dvec3 q = (F - P) + s * v;  // Q0 - P, in the plane
    if (q.y + P.y < 0.0) return 0.0;       // the axis crosses the plane under the floor (as disc_coverage)
    const double E = R * I * c / (d2 * std::sqrt(d2));
    if (!(rho > 0.0)) return glm::dot(q, q) <= r * r ? E : 0.0;
    // Exact fast paths: the trace lies within its semi-major axis A of its center.
    const ConeTraceEllipse e = cone_trace_ellipse(F, Lv, rho, P, n);
    const glm::dvec3 m = P - e.center;
    const double dc = glm::length(m), A = glm::length(e.major);
    if (dc + A <= r) return E;
    if (dc - A >= r) return 0.0;
    const double dv = std::sqrt(d2);
    const glm::dvec3 w = v / dv;
    const double tau = rho / std::sqrt((dv - rho) * (dv + rho));  // the cap's radius in the chart, tan(beta)
    const glm::dvec3 u = dc > 0.0 ? m / dc : e.minor / glm::length(e.minor);
    const DiscRimGnomonic g = disc_rim_gnomonic(F, w, P, n, r, u);
    // A rim point behind the chart, or a light far larger than the disc (the disc wholly inside the
    // trace's inscribed circle, or the cap wider than 1.75 osculating radii: the disc's image lies
    // in the cap and no one circle fits its rim): the lens of the trace's support circle about its
    // center, in the mirror's plane. (1.75: the stability catalog's sized_touching_plane takes the
    // chart up to ~1.5, sized_huge_under is 0.16 off by the lens from ~2, 0.19 by the chart.)
    if (!(g.k > 0.0) || dc + r <= glm::length(e.minor) || g.kappa * tau > 1.75)
        return disc_overlap_fraction(dc, std::hypot(glm::dot(u, e.major), glm::dot(u, e.minor)), r) * E;
    // In the chart the cap is the circle of radius tau about the origin and the rim's image, near
    // the cap, the circle of curvature kappa through xi with inward normal nu: t the origin's
    // distance inside the rim's tangent, l along it; the osculating circle's center Z = xi + nu/kappa.
    const double t = -glm::dot(g.nu, g.xi), l = glm::length(g.xi + t * g.nu);
    const double rc = g.kappa > 1e-6 / tau ? 1.0 / g.kappa : 1e6 * tau;  // past 1e6 tau: straight
    const double base = std::max(rc - t, 0.5 * rc), xx = l * l / (base * base);
    const double t_eff = t - base * xx / (std::sqrt(1.0 + xx) + 1.0);  // rc - |Z|, without cancellation
    const glm::dvec3 z = glm::normalize(g.nu + g.xi / rc);             // from the origin towards Z
    // N.omega = (N.w + N.xi)/sqrt(1 + |xi|^2) and d omega = d xi/(1 + |xi|^2)^(3/2): the weight
    // (N.w)(1 + (N.xi)/(N.w))(1 - 2 |xi|^2) to second order (the product term dropped).
    const double slope = std::clamp(glm::dot(N, z) / glm::dot(N, w), -1.0 / tau, 1.0 / tau);
    const double curv = std::min(2.0, 0.5 / (tau * tau));
    return E * disc_rim_fraction(t_eff, tau, rc, slope, curv);
}

double halfplane_disc_fraction(double t, double h) {
    if (t >= h) return 1.0;
    if (t <= -h) return 0.0;
    const double x = std::abs(t / h);
    const double beyond = circular_segment(std::sqrt((1.0 - x) * (1.0 + x)), x) / kPi;
    return t > 0.0 ? 1.0 - beyond : beyond;
}

double polygon_irradiance_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 P,
                                glm::dvec3 n, const std::array<glm::dvec3, 16>& V, int count, double R) {
    const PolygonMirrorLit lit = polygon_mirror_lit(F, N, L, rho, P, n);
    if (!lit.lit) return 0.0;
    const ConeTraceEllipse& e = lit.e;  // the cone's trace, exactly, relative to P
    const glm::dvec3 X = e.center;
    const PolygonEdgeCover c = polygon_edge_cover(e, glm::dvec3(0.0), glm::dvec3(0.0), P, n, V, count);
    if (c.outside) return 0.0;
    double fraction = 1.0;
    if (c.straddling > 0) {
        // The weight over the trace, per unit area of the plane: (N.D) |n.D|/|D|^4, D = X - F, |n.D|
        // = |b| fixed; linear about the center, w_c (1 + g.(X - X_c)), g = N/(N.D) - 4 D/|D|^2. Its
        // mean over the trace is w_c (the ellipse's moment about its center is 0), so the fraction
        // is the weighted share inside (polygon_trace_share).
        const glm::dvec3 D = X - (F - P);
        const glm::dvec3 g = N / glm::dot(N, D) - (4.0 / glm::dot(D, D)) * D;
        // Under 1e-6 (a trace that grazes the outline): 0, as the exact integral's; the GLSL twin's
        // float rounding is ~1e-7 there, and the maps' edge refinement tests E > 0.
        fraction = polygon_trace_share(e, g, c, P, V, count);
        fraction = fraction < 1e-6 ? 0.0 : std::min(fraction, 1.0);
    }
    const double d2 = glm::dot(lit.v, lit.v);
    return fraction > 0.0 ? R * I * glm::dot(N, lit.v) / (d2 * std::sqrt(d2)) * fraction : 0.0;
}

double sphere_irradiance_paper_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 C,
                                     double r, double R) {
    const TangencyCircle t = sphere_tangency(L, C, r);
    return circle_irradiance_sized(F, N, L, I, rho, t.center, t.normal, t.radius, R);
}

}  // namespace srefl::ref
