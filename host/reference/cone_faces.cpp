#include "reference/cone_faces.hpp"

#include "reference/cone.hpp"

#include <glm/geometric.hpp>
#include <cmath>
#include <limits>

namespace srefl::ref {
namespace {

constexpr int kRootSteps = 100;   // a cap: the Illinois steps reach double's resolution in ~10
constexpr int kGoldenSteps = 40;  // the extremum's bracket shrinks by 0.618^40 ~ 4e-9

struct Problem {
    glm::dvec3 F, L, C, axis;
    double r0, r1, h;
    ConeResidualFrame frame = cone_residual_frame(axis, r0, r1, h);
    ConeResidual at(double phi) const { return cone_residual(phi, frame, F, L, C, axis, r0, r1, h); }
    double g(double phi) const { return at(phi).g; }
};

// The root of g in [a, b], g(a) = ga and g(b) = gb of opposite signs (or 0): the Illinois
// method (regula falsi, the end kept twice in a row halved in weight), which keeps the bracket and
// converges superlinearly on the smooth g; it stops where the step reaches double's resolution of phi.
double root_in(const Problem& p, double a, double b, double ga, double gb) {
    if (ga == 0.0) return a;
    if (gb == 0.0) return b;
    int kept = 0;  // +1: a was kept last time, -1: b was
    double c = a;
    for (int i = 0; i < kRootSteps; ++i) {
        double next = (a * gb - b * ga) / (gb - ga);
        if (!(next > std::min(a, b) && next < std::max(a, b))) next = 0.5 * (a + b);
        if (next == c || next == a || next == b) break;
        c = next;
        const double gc = p.g(c);
        if (gc == 0.0) return c;
        if ((gc > 0.0) == (gb > 0.0)) {
            b = c, gb = gc;
            if (kept == 1) ga *= 0.5;
            kept = 1;
        } else {
            a = c, ga = gc;
            if (kept == -1) gb *= 0.5;
            kept = -1;
        }
        if (std::abs(b - a) <= 1e-15 * (std::abs(a) + std::abs(b))) break;
    }
    return c;
}

// Where sign * g has a minimum in [a, b] (unimodal there): a point where g has the other sign
// (or is 0), found by golden-section search; false where the minimum stays on sign's side.
bool crossing_in(const Problem& p, double a, double b, double sign, double& x) {
    const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - phi * (b - a), d = a + phi * (b - a);
    double fc = sign * p.g(c), fd = sign * p.g(d);
    for (int i = 0; i < kGoldenSteps; ++i) {
        if (fc <= 0.0) return x = c, true;
        if (fd <= 0.0) return x = d, true;
        if (fc < fd) b = d, d = c, fd = fc, c = b - phi * (b - a), fc = sign * p.g(c);
        else a = c, c = d, fc = fd, d = a + phi * (b - a), fd = sign * p.g(d);
    }
    return false;
}

// The roots of g in the window [lo, hi] (periodic: the whole circle) appended to roots.
void window_roots(const Problem& p, double lo, double hi, bool periodic, double* roots, int& n, int cap) {
    constexpr int N = kConeFaceSteps;
    double phi[N + 1], g[N + 1];
    const double step = (hi - lo) / N;
    for (int i = 0; i <= N; ++i) {
        phi[i] = i == N ? hi : lo + i * step;
        g[i] = periodic && i == N ? g[0] : p.g(phi[i]);
    }
    auto push = [&](double x) {
        if (n < cap) roots[n++] = x;
    };
    for (int i = 0; i < N; ++i) {
        if (g[i] == 0.0) push(phi[i]);
        else if (g[i + 1] != 0.0 && (g[i] > 0.0) != (g[i + 1] > 0.0)) push(root_in(p, phi[i], phi[i + 1], g[i], g[i + 1]));
    }
    if (!periodic && g[N] == 0.0) push(phi[N]);
    // A discrete extremum of g toward 0 with no sign change beside it: a pair of roots may lie
    // within its two steps (a fold), or none.
    for (int i = periodic ? 0 : 1; i < N; ++i) {
        const int im = i == 0 ? N - 1 : i - 1;
        const double a = g[im], b = g[i], c = g[i + 1];
        if (b == 0.0 || (a > 0.0) != (b > 0.0) || (c > 0.0) != (b > 0.0)) continue;
        if (!(std::abs(b) <= std::abs(a) && std::abs(b) <= std::abs(c))) continue;
        const double sign = b > 0.0 ? 1.0 : -1.0;
        const double left = i == 0 ? phi[0] - step : phi[i - 1], right = phi[i + 1];
        double x = 0.0;
        if (!crossing_in(p, left, right, sign, x)) continue;
        const double gx = p.g(x);
        push(root_in(p, left, x, a, gx));
        push(root_in(p, x, right, gx, c));
    }
}

int face_paths(const Problem& p, bool outer_face, bool inner_face, ConePath paths[kConeMaxPaths]) {
    int n = 0;
    for (int face = 0; face < 2; ++face) {
        const bool inner = face == 1;
        if (inner ? !inner_face : !outer_face) continue;
        double lo[3], hi[3];
        const int windows = inner ? cone_inner_windows(p.F, p.L, p.C, p.axis, p.r0, p.r1, p.h, lo, hi)
                                  : cone_outer_windows(p.F, p.L, p.C, p.axis, p.r0, p.r1, p.h, lo, hi);
        for (int w = 0; w < windows; ++w) {
            double roots[2 * kConeMaxPaths];
            int count = 0;
            const bool periodic = hi[w] - lo[w] >= 2.0 * M_PI;
            window_roots(p, lo[w], hi[w], periodic, roots, count, 2 * kConeMaxPaths);
            for (int k = 0; k < count && n < kConeMaxPaths; ++k) {
                const ConeResidual c = p.at(roots[k]);
                const bool on_face = inner ? c.a < 0.0 && c.b < 0.0 : c.a > 0.0 && c.b > 0.0;
                if (!on_face || !(c.along >= 0.0 && c.along <= 1.0)) continue;
                const double r = p.r0 + (p.r1 - p.r0) * c.along;
                if (!(r > 0.0)) continue;  // the apex: no tangent plane
                ConePath q;
                q.S = c.P + c.along * c.d;
                q.n = c.n;
                q.u1 = glm::normalize(c.d);
                q.kappa = p.h / glm::length(c.d) / r;  // cos(beta)/r, cos(beta) = h/|d|
                q.inner = inner;
                paths[n++] = q;
            }
        }
    }
    return n;
}

// The leg a -> b meets the side surface away from its ends (1e-4 of its length, the occlusion
// legs' trim: the reflection point's own root met again by rounding).
bool leg_meets_cone(glm::dvec3 a, glm::dvec3 b, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h) {
    constexpr double kTrim = 1e-4;
    return segment_meets_cone(glm::mix(a, b, kTrim), glm::mix(a, b, 1.0 - kTrim), C, axis, r0, r1, h);
}

}  // namespace

int cone_paths(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r0, double r1, double h,
               ConePath paths[kConeMaxPaths]) {
    return face_paths(Problem{F, L, C, axis, r0, r1, h}, true, true, paths);
}

double cone_path_irradiance(const ConePath& q, glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double R) {
    const glm::dvec3 dL = q.S - L, dF = q.S - F;
    const double s = glm::length(dL), t = glm::length(dF);
    const glm::dvec3 v = dL / s;
    const double cos_i = std::abs(glm::dot(v, q.n));
    const double facing = glm::dot(N, dF) / t;
    if (!(cos_i > 0.0) || !(facing > 0.0)) return 0.0;
    const double p = s + t, va = glm::dot(v, q.u1);
    const double across = std::max(0.0, 1.0 - va * va);
    const double spread = 2.0 * s * t * q.kappa * across;
    const double focus = q.inner ? std::abs(p * cos_i - spread) : p * cos_i + spread;  // 0 on the caustic
    return focus > 0.0 ? R * I * cos_i / (p * focus) * facing : std::numeric_limits<double>::infinity();
}

double cone_inner_irradiance_unblocked(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C,
                                       glm::dvec3 axis, double r0, double r1, double h, double R,
                                       bool self_occlusion, const PathBlocked& blocked, int* paths,
                                       const ConePathFactor& factor) {
    double E = 0.0;
    int lit = 0;
    if (L.y > 0.0) {
        ConePath q[kConeMaxPaths];
        const int n = face_paths(Problem{F, L, C, axis, r0, r1, h}, false, true, q);
        for (int i = 0; i < n; ++i) {
            const glm::dvec3 dF = q[i].S - F;
            if (!(glm::dot(N, dF) > 0.0)) continue;
            if (self_occlusion && (!(q[i].S.y > 0.0) || leg_meets_cone(L, q[i].S, C, axis, r0, r1, h) ||
                                   leg_meets_cone(q[i].S, F, C, axis, r0, r1, h)))
                continue;
            if (blocked && blocked(q[i].S)) continue;
            double e = cone_path_irradiance(q[i], F, N, L, I, R);
            if (!(e > 0.0)) continue;
            if (factor) e *= factor(q[i], std::abs(glm::dot(glm::normalize(q[i].S - L), q[i].n)));
            E += e;
            ++lit;
        }
    }
    if (paths) *paths = lit;
    return E;
}

double cone_inner_irradiance(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                             double r0, double r1, double h, double R, bool self_occlusion, int* paths) {
    return cone_inner_irradiance_unblocked(F, N, L, I, C, axis, r0, r1, h, R, self_occlusion, {}, paths);
}

}  // namespace srefl::ref
