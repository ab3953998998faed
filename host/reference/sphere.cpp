#include "reference/sphere.hpp"
#include "constants.hpp"

#include "reference/circle.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

namespace srefl::ref {

namespace {

// A unit vector perpendicular to unit v (used only where a plane is undefined).
glm::dvec3 any_perpendicular(glm::dvec3 v) {
    const glm::dvec3 axis = std::abs(v.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    return glm::normalize(glm::cross(v, axis));
}

// The unit direction of w orthogonalised against unit e; any perpendicular if w is along e.
glm::dvec3 perpendicular_part(glm::dvec3 w, glm::dvec3 e) {
    const glm::dvec3 p = w - glm::dot(w, e) * e;
    const double p2 = glm::dot(p, p);
    return p2 > 1e-28 * glm::dot(w, w) ? p / std::sqrt(p2) : any_perpendicular(e);
}

// The exact solver in the plane of L, C, F (docs/physics.md "Physically exact"): C at the origin,
// L at (a, 0), F at (fx, fy) = b (cos phi, sin phi), S = r (cos alpha, sin alpha).
struct PlaneFrame {
    double a, b, fx, fy;
    glm::dvec3 ex, ey;  // the plane's axes in 3-D: ex = V/D, ey towards F
};

PlaneFrame plane_frame(glm::dvec3 V, glm::dvec3 w) {
    PlaneFrame p;
    p.a = glm::length(V);
    p.b = glm::length(w);
    p.ex = V / p.a;
    p.fx = glm::dot(w, p.ex);
    p.fy = glm::length(glm::cross(w, p.ex));  // |w x ex| >= 0: no cancellation of w - fx ex
    p.ey = perpendicular_part(w, p.ex);
    return p;
}

// f(alpha) = -a sin(alpha)/|L - S| + b sin(phi - alpha)/|F - S|: the tangential components of
// the unit vectors from S to L and to F; zero where the normal bisects them.
double reflection_residual(const PlaneFrame& p, double r, double alpha) {
    const double c = std::cos(alpha), s = std::sin(alpha);
    const double sl = std::hypot(p.a - r * c, r * s);
    const double sf = std::hypot(p.fx - r * c, p.fy - r * s);
    return -p.a * s / sl + (p.fy * c - p.fx * s) / sf;  // b sin(phi - alpha) = fy c - fx s
}

// Illinois regula falsi on [lo, hi] with f(lo) >= 0 >= f(hi); converges superlinearly and never
// leaves the bracket. Stops at a bracket ~1e-15 relative wide or at an exact zero.
double illinois_root(const PlaneFrame& p, double r, double lo, double hi) {
    double flo = reflection_residual(p, r, lo), fhi = reflection_residual(p, r, hi);
    if (flo <= 0.0) return lo;
    if (fhi >= 0.0) return hi;
    int side = 0;
    for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
        double x = (lo * fhi - hi * flo) / (fhi - flo);
        if (!(x > lo && x < hi)) x = 0.5 * (lo + hi);  // rounding put the secant on an end
        const double fx = reflection_residual(p, r, x);
        if (fx == 0.0) return x;
        if (fx > 0.0) {
            lo = x, flo = fx;
            if (side == +1) fhi *= 0.5;  // the same end moved twice: halve the stuck one
            side = +1;
        } else {
            hi = x, fhi = fx;
            if (side == -1) flo *= 0.5;
            side = -1;
        }
    }
    return 0.5 * (lo + hi);
}

}  // namespace

TangencyCircle sphere_tangency(glm::dvec3 L, glm::dvec3 C, double r) {
    const glm::dvec3 V = L - C;
    const double D2 = glm::dot(V, V), D = std::sqrt(D2);
    return {C + (r * r / D2) * V, r * std::sqrt(D2 - r * r) / D, V / D};
}

void sphere_tangent_points(glm::dvec3 L, glm::dvec3 C, double r, glm::dvec3 in_plane,
                           glm::dvec3& t_plus, glm::dvec3& t_minus) {
    const TangencyCircle tc = sphere_tangency(L, C, r);
    // (r sqrt(D^2 - r^2)/D^2) Vperp with |Vperp| = D is rt times the unit perpendicular.
    const glm::dvec3 offset = tc.radius * perpendicular_part(in_plane, tc.normal);
    t_plus = tc.center + offset;
    t_minus = tc.center - offset;
}

glm::dvec2 sphere_tangent_slopes_paper(double xl, double yl, double d) {
    const double q = 1.0 - xl * xl;
    const double arg = -4.0 * q * (1.0 - (yl - d) * (yl - d));  // eq. (8), r = 1
    if (arg < 0.0) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return {nan, nan};
    }
    const double k = std::sqrt(arg) / (2.0 * q);
    return {k, -k};
}

glm::dvec2 sphere_tangent_slopes(double X, double Y, double r) {
    const double root = r * std::sqrt(X * X + Y * Y - r * r);
    const double den = X * X - r * r;
    if (den == 0.0) {
        // One tangent is vertical (numerator 2 X Y or 0 for it, depending on the branch); the
        // other branch is 0/0 here. Say so rather than let the division pick.
        const double inf = std::numeric_limits<double>::infinity();
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const double np = X * Y + root, nm = X * Y - root;
        return {np != 0.0 ? std::copysign(inf, np) : nan, nm != 0.0 ? std::copysign(inf, nm) : nan};
    }
    return {(X * Y + root) / den, (X * Y - root) / den};
}

glm::dvec3 sphere_virtual_light_paper(glm::dvec3 L, glm::dvec3 C, double r) {
    const glm::dvec3 V = L - C;
    return C - (1.0 - 2.0 * r * r / glm::dot(V, V)) * V;
}

double sphere_irradiance_paper_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, double r,
                                  double R) {
    const TangencyCircle tc = sphere_tangency(L, C, r);
    const double lit = disc_coverage(F, L, tc.center, tc.normal, tc.radius);
    return lit > 0.0 ? R * point_irradiance_at(F, N, mirror_virtual_light(L, tc.center, tc.normal), I) : 0.0;
}

double sphere_irradiance_paper(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 C, double r,
                               double R) {
    return sphere_irradiance_paper_at(F, {0.0, 1.0, 0.0}, L, I, C, r, R);
}

SpherePatchPaper sphere_patch_paper(glm::dvec3 L, glm::dvec3 C, double r, int n_points) {
    const TangencyCircle tc = sphere_tangency(L, C, r);
    const glm::dvec3 Lv = sphere_virtual_light_paper(L, C, r);
    // The ray from Lv through P reaches the floor beyond P iff P is above the floor and below Lv.
    auto hits = [&](glm::dvec3 P) { return P.y > 0.0 && P.y < Lv.y; };
    auto project = [&](glm::dvec3 P) {
        const glm::dvec3 q = Lv + (Lv.y / (Lv.y - P.y)) * (P - Lv);
        return glm::dvec3(q.x, 0.0, q.z);
    };
    SpherePatchPaper patch;
    // The tangency circle's heights span center.y +- radius sqrt(1 - n.y^2).
    const double half_height = tc.radius * std::sqrt(std::max(0.0, 1.0 - tc.normal.y * tc.normal.y));
    patch.bounded = tc.center.y - half_height > 0.0 && tc.center.y + half_height < Lv.y;
    patch.center = hits(tc.center) ? project(tc.center) : glm::dvec3(tc.center.x, 0.0, tc.center.z);
    const glm::dvec3 u = any_perpendicular(tc.normal), v = glm::cross(tc.normal, u);
    for (int k = 0; k < n_points; ++k) {
        const double th = 2.0 * kPi * k / n_points;
        const glm::dvec3 P = tc.center + tc.radius * (std::cos(th) * u + std::sin(th) * v);
        if (hits(P)) patch.boundary.push_back(project(P));
    }
    return patch;
}

glm::dvec2 alhazen_reflection_normal(double a, glm::dvec2 f, double r) {
    PlaneFrame p;
    p.a = a, p.b = glm::length(f), p.fx = f.x, p.fy = f.y;
    if (!(p.a > r) || !(p.b > r)) return {0.0, 0.0};
    const double phi = std::atan2(p.fy, p.fx);  // in [0, pi]
    // The arc seen from L is |alpha| < acos(r/a), from F |phi - alpha| < acos(r/b). At its ends
    // f >= 0 (F grazing) and f <= 0 (L grazing), so this is a bracket; empty means shadow
    // (this covers phi = pi: F straight behind the sphere).
    const double lo = std::max(0.0, phi - std::acos(r / p.b));
    const double hi = std::min(phi, std::acos(r / p.a));
    if (lo > hi) return {0.0, 0.0};
    // phi = 0 (F on the ray from C through L) gives lo = hi = 0: S = C + r V/D.
    const double alpha = lo == hi ? lo : illinois_root(p, r, lo, hi);
    const double c = std::cos(alpha), s = std::sin(alpha);
    const bool visible = p.a * c > r && p.fx * c + p.fy * s > r;  // b cos(phi - alpha) > r
    return visible ? glm::dvec2(c, s) : glm::dvec2(0.0, 0.0);
}

SphereReflection alhazen_reflection_point_relative(glm::dvec3 V, glm::dvec3 w, double r) {
    const PlaneFrame p = plane_frame(V, w);
    const glm::dvec2 m = alhazen_reflection_normal(p.a, {p.fx, p.fy}, r);
    if (m.x == 0.0 && m.y == 0.0) return {false, {}};
    return {true, r * (m.x * p.ex + m.y * p.ey)};
}

SphereReflection sphere_reflection_point(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, double r) {
    SphereReflection res = alhazen_reflection_point_relative(L - C, F - C, r);
    res.S += C;
    return res;
}

double sphere_irradiance_exact(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 C, double r,
                               double R) {
    return sphere_irradiance_exact_at(F, {0.0, 1.0, 0.0}, L, I, C, r, R);
}

double sphere_irradiance_exact_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, double r,
                                  double R) {
    if (!(L.y > 0.0)) return 0.0;  // light at or under the floor
    const glm::dvec3 V = L - C, w = F - C;
    const SphereReflection res = alhazen_reflection_point_relative(V, w, r);
    if (!res.found) return 0.0;
    const glm::dvec3 dL = V - res.S, dF = w - res.S;  // S -> L, S -> F
    const double s = glm::length(dL), t = glm::length(dF);
    const double cos_i = glm::dot(res.S, dL) / (r * s);  // m = (S - C)/r
    const double cos_down = glm::dot(N, res.S - w) / t;  // N.(S - F)/t; the floor: (S.y - F.y)/t
    if (!(cos_i > 0.0) || !(cos_down > 0.0)) return 0.0;
    // Coddington, written as products so that cos_i -> 0 (grazing) gives s_t -> 0, not 1/0.
    const double s_t = s * r * cos_i / (r * cos_i + 2.0 * s);
    const double s_s = s * r / (r + 2.0 * s * cos_i);
    const double e_perp = R * I * s_t * s_s / (s * s * (s_t + t) * (s_s + t));
    return e_perp * cos_down;
}

}  // namespace srefl::ref
