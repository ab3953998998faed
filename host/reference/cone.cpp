#include "reference/cone.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {
namespace {

// One generator's tangent plane and the residual g (cone.hpp).
struct Generator {
    glm::dvec3 P, d, n;
    double a, b;   // (L - P).n, (F - P).n: both > 0 where L and F are on the outer side
    double sigma;  // S = P + sigma d/|d|, the shortest path's point on the generator's line
    double g;
};

struct Frame {
    glm::dvec3 e1, e2;
    double k, norm;  // the slope (r1 - r0)/h and 1/sqrt(1 + k^2) = cos(beta)
};

Frame cone_frame(glm::dvec3 axis, double r0, double r1, double h) {
    const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    Frame f;
    f.e1 = glm::normalize(glm::cross(axis, helper));
    f.e2 = glm::cross(axis, f.e1);
    f.k = (r1 - r0) / h;
    f.norm = 1.0 / std::sqrt(1.0 + f.k * f.k);
    return f;
}

Generator generator(double phi, const Frame& f, glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r0,
                    double r1, double h) {
    const glm::dvec3 u = std::cos(phi) * f.e1 + std::sin(phi) * f.e2;
    Generator g;
    g.P = C - 0.5 * h * axis + r0 * u;
    g.d = h * axis + (r1 - r0) * u;
    g.n = (u - f.k * axis) * f.norm;
    g.a = glm::dot(L - g.P, g.n);
    g.b = glm::dot(F - g.P, g.n);
    const glm::dvec3 e = g.d / glm::length(g.d), pl = L - g.P, pf = F - g.P;
    const double l = glm::dot(pl, e), f_ = glm::dot(pf, e);
    const double lp = glm::length(pl - l * e), fp = glm::length(pf - f_ * e);
    g.sigma = l + (f_ - l) * (lp / (lp + fp));
    const glm::dvec3 S = g.sigma * e;  // S - P
    g.g = glm::dot(glm::normalize(pl - S) + glm::normalize(pf - S), glm::cross(g.n, e));
    return g;
}

bool outer(const Generator& g) { return g.a > 0.0 && g.b > 0.0; }

}  // namespace

namespace {

// The azimuths from which X is on the outer side of the tangent plane: (X - P).n > 0 is
// |w_perp| cos(phi - phi_X) > rho(z_X), w = X - C, z_X = w.axis, rho(z) = r0 + k (z + h/2) the
// cone's radius at X's level (negative past the apex): an arc about X's azimuth phi_X of
// half-width acos(rho/|w_perp|), the whole circle (pi) or none (-1: X inside the cone's extension).
struct Arc {
    double center, half;
};

// The overlaps of two arcs (each shorter than the whole circle): b relative to a's center,
// wrapped to [-pi, pi], and its copies 2 pi to either side. 0 to 3 intervals [lo, hi].
int arc_overlaps(Arc a, Arc b, double lo[3], double hi[3]) {
    const double delta = std::remainder(b.center - a.center, 2.0 * M_PI);
    int n = 0;
    for (int m = -1; m <= 1; ++m) {
        const double l = std::max(-a.half, delta - b.half + 2.0 * M_PI * m);
        const double u = std::min(a.half, delta + b.half + 2.0 * M_PI * m);
        if (l < u) lo[n] = a.center + l, hi[n] = a.center + u, ++n;
    }
    return n;
}
Arc outer_arc(glm::dvec3 X, const Frame& f, glm::dvec3 C, glm::dvec3 axis, double r0, double h) {
    const glm::dvec3 w = X - C;
    const double z = glm::dot(w, axis);
    const double x = glm::dot(w, f.e1), y = glm::dot(w, f.e2);
    const double q = std::hypot(x, y), rho = r0 + f.k * (z + 0.5 * h);
    const double c = q > 0.0 ? rho / q : (rho < 0.0 ? -INFINITY : INFINITY);
    return {std::atan2(y, x), c >= 1.0 ? -1.0 : c <= -1.0 ? M_PI : std::acos(c)};
}

}  // namespace

int cone_outer_windows(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h,
                       double lo[3], double hi[3]) {
    const Frame f = cone_frame(axis, r0, r1, h);
    const Arc a = outer_arc(L, f, C, axis, r0, h), b = outer_arc(F, f, C, axis, r0, h);
    if (a.half < 0.0 || b.half < 0.0) return 0;
    return arc_overlaps(a, b, lo, hi);
}

ConeReflection cone_reflection_point(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r0, double r1,
                                     double h) {
    const Frame f = cone_frame(axis, r0, r1, h);
    ConeReflection res{false, {}, {}, {}, 0.0};
    double wlo[3], whi[3];
    const int windows = cone_outer_windows(F, L, C, axis, r0, r1, h, wlo, whi);
    for (int w = 0; w < windows; ++w) {
        const double step = (whi[w] - wlo[w]) / kConeScanSteps;
        Generator prev = generator(wlo[w], f, F, L, C, axis, r0, r1, h);
        for (int i = 1; i <= kConeScanSteps; ++i) {
            double lo = wlo[w] + (i - 1) * step, hi = i == kConeScanSteps ? whi[w] : wlo[w] + i * step;
            const Generator next = generator(hi, f, F, L, C, axis, r0, r1, h);
            const Generator first = prev;
            prev = next;
            if (first.g != 0.0 && (first.g > 0.0) == (next.g > 0.0)) continue;
            // Bisection on phi: the bracket halves to double's resolution of phi (about 60 steps).
            double glo = first.g;
            for (int it = 0; it < 80 && glo != 0.0; ++it) {
                const double mid = 0.5 * (lo + hi);
                if (!(mid > lo && mid < hi)) break;
                const double gm = generator(mid, f, F, L, C, axis, r0, r1, h).g;
                if (gm == 0.0) {
                    lo = hi = mid;
                    break;
                }
                if ((gm > 0.0) == (glo > 0.0)) lo = mid, glo = gm;
                else hi = mid;
            }
            const Generator g = generator(glo == 0.0 ? lo : 0.5 * (lo + hi), f, F, L, C, axis, r0, r1, h);
            if (!outer(g)) continue;
            const double along = g.sigma / glm::length(g.d);  // 0 at the r0 rim, 1 at r1's
            const glm::dvec3 S = g.P + along * g.d;
            if (!(along >= 0.0 && along <= 1.0)) continue;
            const double r = r0 + (r1 - r0) * along;
            if (!(r > 0.0)) continue;  // the apex: no tangent plane
            res.found = true;
            res.S = S;
            res.n = g.n;
            res.u1 = glm::normalize(g.d);
            res.kappa = f.norm / r;
            return res;
        }
    }
    return res;
}

double cone_irradiance_receiver(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                                double r0, double r1, double h, double R) {
    const ConeReflection c = cone_reflection_point(F, L, C, axis, r0, r1, h);
    if (!c.found) return 0.0;
    const glm::dvec3 dL = c.S - L, dF = c.S - F;
    const double s = glm::length(dL), t = glm::length(dF);
    const glm::dvec3 v = dL / s;
    const double cos_i = -glm::dot(v, c.n);
    const double facing = glm::dot(N, dF) / t;
    if (!(cos_i > 0.0) || !(facing > 0.0)) return 0.0;
    const double p = s + t, va = glm::dot(v, c.u1);
    const double across = std::max(0.0, 1.0 - va * va);
    return R * I * cos_i / (p * (p * cos_i + 2.0 * s * t * c.kappa * across)) * facing;
}

double cone_irradiance_exact_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                                double r0, double r1, double h, double R) {
    if (!(L.y > 0.0)) return 0.0;  // light at or under the floor
    return cone_irradiance_receiver(F, N, L, I, C, axis, r0, r1, h, R);
}

double cone_irradiance_exact(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis, double r0, double r1,
                             double h, double R) {
    return cone_irradiance_exact_at(F, {0.0, 1.0, 0.0}, L, I, C, axis, r0, r1, h, R);
}

// The line origin + t d against the side surface |q_perp| = rho0 + t rho1 (q = x - C, the
// radius at the line's axial coordinate): its roots t within the height and on this nappe (the
// radius there >= 0; the squared form's other root is the mirror nappe's), unordered.
int cone_line_roots(glm::dvec3 origin, glm::dvec3 d, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h,
                    double t[2]) {
    const glm::dvec3 oc = origin - C;
    const double z0 = glm::dot(oc, axis), dz = glm::dot(d, axis);
    const glm::dvec3 op = oc - z0 * axis, dp = d - dz * axis;
    const double k = (r1 - r0) / h;
    const double rho0 = r0 + k * (z0 + 0.5 * h), rho1 = k * dz;
    const double A = glm::dot(dp, dp) - rho1 * rho1, B = glm::dot(op, dp) - rho0 * rho1,
                 c = glm::dot(op, op) - rho0 * rho0;
    double roots[2];
    int count = 0;
    if (!(std::abs(A) > 1e-12 * (glm::dot(dp, dp) + rho1 * rho1))) {  // linear (the line parallel to a generator)
        if (B != 0.0) roots[count++] = -c / (2.0 * B);
    } else {
        const double disc = B * B - A * c;
        if (disc < 0.0) return 0;
        const double qq = -B - std::copysign(std::sqrt(disc), B);
        roots[count++] = qq / A;
        if (qq != 0.0) roots[count++] = c / qq;
    }
    int n = 0;
    for (int i = 0; i < count; ++i)
        if (std::abs(z0 + roots[i] * dz) <= 0.5 * h && rho0 + roots[i] * rho1 >= 0.0) t[n++] = roots[i];
    return n;
}

bool segment_meets_cone(glm::dvec3 a, glm::dvec3 b, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h) {
    double t[2];
    const int n = cone_line_roots(a, b - a, C, axis, r0, r1, h, t);
    for (int i = 0; i < n; ++i)
        if (t[i] >= 0.0 && t[i] <= 1.0) return true;
    return false;
}

int cone_ray_roots(glm::dvec3 origin, glm::dvec3 d, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h,
                   double t[2]) {
    double all[2];
    const int count = cone_line_roots(origin, d, C, axis, r0, r1, h, all);
    int n = 0;
    for (int i = 0; i < count; ++i)
        if (all[i] > 0.0) t[n++] = all[i];
    if (n == 2 && t[1] < t[0]) std::swap(t[0], t[1]);
    return n;
}

glm::dvec3 cone_normal_at(glm::dvec3 X, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h) {
    const glm::dvec3 w = X - C;
    const glm::dvec3 u = glm::normalize(w - glm::dot(w, axis) * axis);
    const double k = (r1 - r0) / h;
    return (u - k * axis) / std::sqrt(1.0 + k * k);
}

ConeResidualFrame cone_residual_frame(glm::dvec3 axis, double r0, double r1, double h) {
    const Frame f = cone_frame(axis, r0, r1, h);
    return {f.e1, f.e2, f.k, f.norm};
}

ConeResidual cone_residual(double phi, const ConeResidualFrame& frame, glm::dvec3 F, glm::dvec3 L, glm::dvec3 C,
                           glm::dvec3 axis, double r0, double r1, double h) {
    const Generator g = generator(phi, Frame{frame.e1, frame.e2, frame.k, frame.norm}, F, L, C, axis, r0, r1, h);
    return {g.P, g.d, g.n, g.a, g.b, g.sigma / glm::length(g.d), g.g};
}

int cone_inner_windows(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h,
                       double lo[3], double hi[3]) {
    const Frame f = cone_frame(axis, r0, r1, h);
    // The complement of the outer arc: about the opposite azimuth, of half-width pi - half (none
    // where the outer arc is the whole circle, the whole circle where it is none).
    auto inner = [](Arc x) { return Arc{x.center + M_PI, x.half < 0.0 ? M_PI : M_PI - x.half}; };
    Arc a = inner(outer_arc(L, f, C, axis, r0, h)), b = inner(outer_arc(F, f, C, axis, r0, h));
    if (!(a.half > 0.0) || !(b.half > 0.0)) return 0;
    if (a.half >= M_PI && b.half >= M_PI) {
        lo[0] = a.center - M_PI, hi[0] = a.center + M_PI;
        return 1;
    }
    if (a.half >= M_PI) std::swap(a, b);
    if (b.half >= M_PI) {
        lo[0] = a.center - a.half, hi[0] = a.center + a.half;
        return 1;
    }
    return arc_overlaps(a, b, lo, hi);
}

}  // namespace srefl::ref
