#include "reference/cylinder_faces.hpp"

#include "reference/cylinder.hpp"

#include <glm/geometric.hpp>
#include <cmath>
#include <limits>

namespace srefl::ref {
namespace {

constexpr int kSamples = 256;   // g' on the circle: its roots closer than 2 pi/256 may merge (a cusp)
constexpr int kBisections = 64;  // to the last bit of an angle in [0, 2 pi)

struct Plane2 {  // the perpendicular plane's basis and the problem in it, over r
    glm::dvec3 e1, e2;
    double lx, ly, fx, fy;  // l and f over r
    double wx, wy, sx, sy;  // w = l f, s = l + f
};

// g(phi) = Im(w e^{-2i phi}) - Im(s e^{-i phi}), with Im(c e^{-ik phi}) = c_y cos k phi - c_x sin k phi.
double g(const Plane2& p, double phi) {
    return p.wy * std::cos(2 * phi) - p.wx * std::sin(2 * phi) - (p.sy * std::cos(phi) - p.sx * std::sin(phi));
}
// g' = -2 Re(w e^{-2i phi}) + Re(s e^{-i phi}), with Re(c e^{-ik phi}) = c_x cos k phi + c_y sin k phi.
double dg(const Plane2& p, double phi) {
    return -2.0 * (p.wx * std::cos(2 * phi) + p.wy * std::sin(2 * phi)) + (p.sx * std::cos(phi) + p.sy * std::sin(phi));
}

template <class Fn>
double bisect(Fn fn, double a, double b) {  // fn(a) and fn(b) of opposite signs
    const bool neg_a = fn(a) < 0.0;
    for (int i = 0; i < kBisections; ++i) {
        const double m = 0.5 * (a + b);
        if ((fn(m) < 0.0) == neg_a) a = m; else b = m;
    }
    return 0.5 * (a + b);
}

// The segment a + t (b - a), t in (0, 1), crosses the side surface (within the height) at its other
// intersection with the infinite cylinder than the known one (t = t_known, 0 or 1): the product or
// the sum of the quadratic's roots gives it without solving.
bool crosses_elsewhere(glm::dvec3 a, glm::dvec3 b, double t_known, glm::dvec3 C, glm::dvec3 axis, double r, double h) {
    const glm::dvec3 A0 = a - C, D = b - a;
    const glm::dvec3 Ap = A0 - glm::dot(A0, axis) * axis, Dp = D - glm::dot(D, axis) * axis;
    const double qa = glm::dot(Dp, Dp);
    if (!(qa > 0.0)) return false;
    // Roots of qa t^2 + 2 (Ap.Dp) t + (|Ap|^2 - r^2): product (|Ap|^2 - r^2)/qa, sum -2 Ap.Dp/qa.
    const double t = t_known == 1.0 ? (glm::dot(Ap, Ap) - r * r) / qa : -2.0 * glm::dot(Ap, Dp) / qa;
    // The known end's own root, met again by rounding: the GPU's float32 S needs 1e-4 (the
    // occlusion legs' trim), and the twins keep one rule.
    constexpr double kTrim = 1e-4;
    if (!(t > kTrim && t < 1.0 - kTrim)) return false;
    return std::abs(glm::dot(A0 + t * D, axis)) <= 0.5 * h;
}

}  // namespace

int cylinder_paths(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r, double h,
                   CylinderPath paths[4]) {
    const glm::dvec3 V = L - C, W = F - C;
    const double La = glm::dot(V, axis), Fa = glm::dot(W, axis);
    const glm::dvec3 Vp = V - La * axis, Wp = W - Fa * axis;
    Plane2 p;
    const glm::dvec3 helper = std::abs(axis.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    p.e1 = glm::normalize(glm::cross(axis, helper));
    p.e2 = glm::cross(axis, p.e1);
    p.lx = glm::dot(Vp, p.e1) / r, p.ly = glm::dot(Vp, p.e2) / r;
    p.fx = glm::dot(Wp, p.e1) / r, p.fy = glm::dot(Wp, p.e2) / r;
    p.wx = p.lx * p.fx - p.ly * p.fy, p.wy = p.lx * p.fy + p.ly * p.fx;
    p.sx = p.lx + p.fx, p.sy = p.ly + p.fy;

    // The critical points of g, then one root in each monotone arc between two of them.
    double crit[kSamples];
    int n_crit = 0;
    const double step = 2.0 * M_PI / kSamples;
    double prev = dg(p, 0.0);
    for (int k = 1; k <= kSamples && n_crit < kSamples; ++k) {
        const double phi = k * step, cur = dg(p, phi);
        if ((prev < 0.0) != (cur < 0.0)) crit[n_crit++] = bisect([&](double x) { return dg(p, x); }, phi - step, phi);
        prev = cur;
    }
    int n = 0;
    auto keep = [&](double phi) {
        const double c = std::cos(phi), s = std::sin(phi);
        const double ux = p.lx - c, uy = p.ly - s, vx = p.fx - c, vy = p.fy - s;  // over r
        const double un = ux * c + uy * s, vn = vx * c + vy * s;
        const bool outer = un > 0.0 && vn > 0.0, inner = un < 0.0 && vn < 0.0;
        if (!(outer || inner) || n >= 4) return;
        CylinderPath q;
        q.inner = inner;
        q.s_perp = r * std::hypot(ux, uy);
        q.t_perp = r * std::hypot(vx, vy);
        q.cos_perp = std::abs(un) * r / q.s_perp;
        const double Sa = La + (Fa - La) * q.s_perp / (q.s_perp + q.t_perp);
        if (!(std::abs(Sa) <= 0.5 * h)) return;
        q.S = C + r * (c * p.e1 + s * p.e2) + Sa * axis;
        paths[n++] = q;
    };
    if (n_crit < 2) return 0;  // g is constant (l = f = 0: F and L on the axis): no isolated root
    for (int i = 0; i < n_crit; ++i) {
        const double a = crit[i], b = i + 1 < n_crit ? crit[i + 1] : crit[0] + 2.0 * M_PI;
        if ((g(p, a) < 0.0) != (g(p, b) < 0.0)) keep(bisect([&](double x) { return g(p, x); }, a, b));
    }
    return n;
}

namespace {

// The inner face's paths that light (F, N): facing the receiver, and with self_occlusion not
// crossing the side surface elsewhere; calls fn(path, facing) for each.
template <class Fn>
void for_lit_inner_paths(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r, double h,
                         bool self_occlusion, Fn fn) {
    if (!(L.y > 0.0)) return;
    CylinderPath paths[4];
    const int n = cylinder_paths(F, L, C, axis, r, h, paths);
    for (int i = 0; i < n; ++i) {
        const CylinderPath& q = paths[i];
        if (!q.inner) continue;
        const glm::dvec3 dF = q.S - F;
        const double facing = glm::dot(N, dF) / glm::length(dF);
        if (!(facing > 0.0)) continue;
        if (self_occlusion && (!(q.S.y > 0.0) || crosses_elsewhere(L, q.S, 1.0, C, axis, r, h) ||
                               crosses_elsewhere(q.S, F, 0.0, C, axis, r, h)))
            continue;
        fn(q, facing);
    }
}

}  // namespace

namespace {

double inner_path_irradiance(const CylinderPath& q, double facing, glm::dvec3 F, glm::dvec3 L, double I,
                             glm::dvec3 axis, double r, double R) {
    const double st = q.s_perp + q.t_perp;
    const double kappa = glm::dot(F - L, axis) / st;
    const double rc = r * q.cos_perp;
    const double focus = std::abs(rc * st - 2.0 * q.s_perp * q.t_perp);  // 0 on the caustic
    return focus > 0.0 ? R * I * rc / ((1.0 + kappa * kappa) * st * focus) * facing
                       : std::numeric_limits<double>::infinity();
}

}  // namespace

double cylinder_inner_irradiance_unblocked(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C,
                                           glm::dvec3 axis, double r, double h, double R, bool self_occlusion,
                                           const PathBlocked& blocked, int* paths, const CylinderPathFactor& factor) {
    double E = 0.0;
    int n = 0;
    for_lit_inner_paths(F, N, L, C, axis, r, h, self_occlusion, [&](const CylinderPath& q, double facing) {
        if (blocked && blocked(q.S)) return;
        double e = inner_path_irradiance(q, facing, F, L, I, axis, r, R);
        if (factor) {
            // The radial normal at S against the incident direction (its sign does not matter).
            const glm::dvec3 w = q.S - C, m = glm::normalize(w - glm::dot(w, axis) * axis);
            e *= factor(q, std::abs(glm::dot(glm::normalize(q.S - L), m)));
        }
        E += e;
        ++n;
    });
    if (paths) *paths = n;
    return E;
}

double cylinder_inner_irradiance(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C,
                                 glm::dvec3 axis, double r, double h, double R, bool self_occlusion, int* paths) {
    return cylinder_inner_irradiance_unblocked(F, N, L, I, C, axis, r, h, R, self_occlusion, {}, paths);
}

bool sees_outer_face(glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r) {
    const glm::dvec3 V = L - C;
    return glm::length(V - glm::dot(V, axis) * axis) > r;
}

}  // namespace srefl::ref
