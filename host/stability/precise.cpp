#include "stability/precise.hpp"

#include "reference/circle.hpp"
#include "reference/floor_map.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

namespace srefl::stability {
namespace {

using LD = long double;

struct V3 {
    LD x, y, z;
};
V3 ld(glm::dvec3 v) { return {v.x, v.y, v.z}; }
V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V3 operator*(LD s, V3 a) { return {s * a.x, s * a.y, s * a.z}; }
LD dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 cross(V3 a, V3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
LD len(V3 a) { return std::sqrt(dot(a, a)); }

// docs/physics.md "Circle": lit iff same side and |Q - P| <= r, E = R I cos(theta)/|F - L'|^2.
LD circle_E(V3 F, V3 L, LD I, V3 P, V3 n, LD r, LD R) {
    const LD a = dot(L - P, n), b = dot(F - P, n);
    if (a * b <= 0 || L.y <= 0) return 0;
    const V3 Lv = L - (2 * a) * n;
    const V3 q = (F - P) + (b / (a + b)) * (Lv - F);
    if (dot(q, q) > r * r || q.y + P.y < 0) return 0;
    const V3 v = Lv - F;
    const LD d2 = dot(v, v);
    return v.y > 0 ? R * I * v.y / (d2 * std::sqrt(d2)) : 0;
}

// docs/physics.md "Physically exact", solved by bisection on f(alpha) in the plane of L, C, F.
LD sphere_E(V3 F, V3 L, LD I, V3 C, LD r, LD R) {
    if (!(L.y > 0)) return 0;
    const V3 V = L - C, w = F - C;
    const LD a = len(V), b = len(w);
    if (!(a > r) || !(b > r)) return 0;
    const V3 ex = (1 / a) * V;
    const LD fx = dot(w, ex), fy = len(cross(w, ex));
    const LD phi = std::atan2(fy, fx);
    const LD lo0 = std::max<LD>(0, phi - std::acos(r / b)), hi0 = std::min(phi, std::acos(r / a));
    if (lo0 > hi0) return 0;
    auto f = [&](LD al) {
        const LD c = std::cos(al), s = std::sin(al);
        return -a * s / std::hypot(a - r * c, r * s) + (fy * c - fx * s) / std::hypot(fx - r * c, fy - r * s);
    };
    LD lo = lo0, hi = hi0;
    for (int it = 0; it < 200 && hi > lo; ++it) {
        const LD mid = lo + (hi - lo) / 2;
        if (mid <= lo || mid >= hi) break;
        (f(mid) > 0 ? lo : hi) = mid;
    }
    const LD al = lo + (hi - lo) / 2, c = std::cos(al), s = std::sin(al);
    if (!(a * c > r) || !(fx * c + fy * s > r)) return 0;
    // ey: w's part across ex (any perpendicular on the axis, where alpha = 0 makes it unused).
    V3 e = w - fx * ex;
    const LD el = len(e);
    if (el > 0) e = (1 / el) * e;
    const V3 S = r * c * ex + r * s * e;  // S - C
    const V3 dL = V - S, dF = w - S;
    const LD sl = len(dL), t = len(dF);
    const LD cos_i = dot(S, dL) / (r * sl), down = (S.y - w.y) / t;
    if (!(cos_i > 0) || !(down > 0)) return 0;
    const LD s_t = sl * r * cos_i / (r * cos_i + 2 * sl), s_s = sl * r / (r + 2 * sl * cos_i);
    return R * I * s_t * s_s / (sl * sl * (s_t + t) * (s_s + t)) * down;
}

glm::dvec3 grid_center(const FloorGrid& g) { return {(g.x0 + g.x1) / 2, 0.0, (g.z0 + g.z1) / 2}; }

}  // namespace

long double precise_irradiance(const Scene& scene, glm::dvec3 F) {
    LD E = 0;
    for (const Light& l : scene.lights)
        for (const Object& o : scene.objects)
            E += o.type == ObjectType::circle
                     ? circle_E(ld(F), ld(l.position), l.intensity, ld(o.center), ld(o.normal), o.radius, o.reflectance)
                     : sphere_E(ld(F), ld(l.position), l.intensity, ld(o.center), o.radius, o.reflectance);
    return E;
}

PointError double_vs_long_double(const Scene& scene, const FloorGrid& grid) {
    PointError e;
    LD diff = 0, sum = 0, max_diff = 0, max_ref = 0;
    for (int j = 0; j < grid.height; ++j)
        for (int i = 0; i < grid.width; ++i) {
            const glm::dvec2 xz = grid.at(i + 0.5, j + 0.5);
            const glm::dvec3 F{xz.x, 0.0, xz.y};
            const double Ed = ref::floor_irradiance(scene, Method::exact, F);
            const LD El = precise_irradiance(scene, F);
            if (!std::isfinite(Ed) || !std::isfinite(El)) e.finite = false;
            diff += std::abs(Ed - El), sum += El;
            max_diff = std::max(max_diff, std::abs(Ed - El)), max_ref = std::max(max_ref, El);
        }
    e.rel_l1 = sum > 0 ? double(diff / sum) : (diff > 0 ? INFINITY : 0.0);
    e.rel_max = max_ref > 0 ? double(max_diff / max_ref) : (max_diff > 0 ? INFINITY : 0.0);
    return e;
}

CoverageError circle_coverage_float32(const Scene& scene, const FloorGrid& grid, int k) {
    CoverageError err;
    const auto circle = std::find_if(scene.objects.begin(), scene.objects.end(), [](const Object& o) {
        return o.type == ObjectType::circle && std::abs(o.normal.y) == 1.0;
    });
    if (circle == scene.objects.end()) return err;
    const glm::dvec3 origin = grid_center(grid);
    const glm::dvec3 L = scene.lights.front().position, P = circle->center, n = circle->normal;
    const glm::vec3 Lf(L - origin), Pf(P - origin), nf(n);
    const float r = float(circle->radius);
    const float x0 = float(grid.x0 - origin.x), z0 = float(grid.z0 - origin.z);
    const float dx = float(grid.dx()), dz = float(grid.dz());
    long long lit = 0, forward_wrong = 0, inverse_wrong = 0;
    for (int j = 0; j < grid.height; ++j)
        for (int i = 0; i < grid.width; ++i)
            for (int b = 0; b < k; ++b)
                for (int a = 0; a < k; ++a) {
                    const double u = i + (a + 0.5) / k, v = j + (b + 0.5) / k;
                    const glm::dvec2 xz = grid.at(u, v);
                    const bool ref = ref::disc_coverage({xz.x, 0.0, xz.y}, L, P, n, circle->radius) > 0.0;
                    // As map.frag.glsl forms the sample point: relative offset plus uv times dx.
                    const glm::vec3 F(x0 + float(u) * dx, 0.0f, z0 + float(v) * dz);
                    // Forward (circle_patch_paper.glsl, circle_coverage_paper.glsl).
                    bool fwd = false;
                    const float h = Pf.y - Lf.y;
                    if (h > 0.0f && Lf.y > 0.0f) {
                        const float xs = Pf.x - Pf.y * (Lf.x - Pf.x) / h, zs = Pf.z - Pf.y * (Lf.z - Pf.z) / h;
                        const float r1 = r * (2.0f * Pf.y - Lf.y) / h;
                        const float qx = F.x - xs, qz = F.z - zs;
                        fwd = qx * qx + qz * qz <= r1 * r1 && r1 > 0.0f;
                    }
                    // Inverse (disc_coverage.glsl).
                    const float ad = glm::dot(Lf - Pf, nf), bd = glm::dot(F - Pf, nf);
                    const float s = bd / (ad + bd + (ad + bd == 0.0f ? 1.0f : 0.0f));
                    const glm::vec3 Lv = Lf - 2.0f * ad * nf;
                    const glm::vec3 q = (F - Pf) + s * (Lv - F);
                    const bool inv = ad * bd > 0.0f && Lf.y > 0.0f && glm::dot(q, q) <= r * r && q.y + Pf.y >= 0.0f;
                    lit += ref;
                    forward_wrong += fwd != ref;
                    inverse_wrong += inv != ref;
                }
    const double denom = double(std::max(lit, 1LL));
    err.forward = forward_wrong / denom;
    err.inverse = inverse_wrong / denom;
    return err;
}

TangentError tangent_forms(glm::dvec3 L, glm::dvec3 C, double r) {
    const double inf = std::numeric_limits<double>::infinity();
    const glm::dvec3 V = L - C;
    const double X = std::hypot(V.x, V.z), Y = V.y;
    // The truth, in long double: T+- = (r^2/D^2) V +- (r sqrt(D^2 - r^2)/D^2) (-Y, X).
    const LD D2 = LD(X) * X + LD(Y) * Y, k = LD(r) * r / D2, m = LD(r) * std::sqrt(D2 - LD(r) * r) / D2;
    const LD tp[2] = {k * X - m * Y, k * Y + m * X}, tm[2] = {k * X + m * Y, k * Y - m * X};
    auto dist = [&](glm::dvec2 p, const LD* t) { return double(std::hypot(p.x - t[0], p.y - t[1])); };
    auto pair_error = [&](glm::dvec2 a, glm::dvec2 b) {
        if (!std::isfinite(a.x + a.y + b.x + b.y)) return inf;
        return std::min(std::max(dist(a, tp), dist(b, tm)), std::max(dist(a, tm), dist(b, tp))) / r;
    };
    // The foot of the perpendicular from the center onto the line through (X, Y) of slope s.
    auto from_slope = [&](double s) {
        const double n = std::sqrt(1.0 + s * s);
        const glm::dvec2 u{1.0 / n, s / n}, p{X, Y};
        return p - glm::dot(p, u) * u;  // NaN or infinite for a non-finite slope
    };
    TangentError e;
    const glm::dvec2 kp = ref::sphere_tangent_slopes_paper(X / r, Y / r, 0.0);
    e.paper_slopes = pair_error(from_slope(kp.x), from_slope(kp.y));
    const glm::dvec2 kc = ref::sphere_tangent_slopes(X, Y, r);
    e.slopes = pair_error(from_slope(kc.x), from_slope(kc.y));
    glm::dvec3 a, b;
    ref::sphere_tangent_points({X, Y, 0.0}, {0.0, 0.0, 0.0}, r, {-Y, X, 0.0}, a, b);
    e.vectors = pair_error({a.x, a.y}, {b.x, b.y});
    return e;
}

}  // namespace srefl::stability
