#include "stability/precise.hpp"

#include "constants.hpp"
#include "reference/circle.hpp"
#include "reference/cone.hpp"
#include "reference/cylinder.hpp"
#include "reference/floor_map.hpp"
#include "reference/fresnel.hpp"
#include "reference/occlusion.hpp"
#include "reference/polygon.hpp"
#include "reference/reach.hpp"
#include "reference/sized_light.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace srefl::stability {
namespace {

using LD = long double;
constexpr LD kPi = kPiLong;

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

V3 unit(V3 a) { return (1 / len(a)) * a; }

// The polygon's vertices and the plane it lies in, as the loader left them (centroid P, unit n).
struct PolygonLD {
    std::vector<V3> V;
};
PolygonLD polygon_ld(const Object& o) {
    PolygonLD p;
    for (const glm::dvec3& v : o.vertices) p.V.push_back(ld(v));
    return p;
}

// Whether q (a point of the polygon's plane, relative to P) is inside the convex outline: every
// edge function of one sign, either winding (on an edge counts as inside, as polygon_coverage).
bool inside_polygon(V3 q, V3 P, V3 n, const PolygonLD& poly) {
    LD lo = 0, hi = 0;
    const size_t m = poly.V.size();
    for (size_t i = 0; i < m; ++i) {
        const V3 vi = poly.V[i] - P, vj = poly.V[(i + 1) % m] - P;
        const LD e = dot(cross(vj - vi, q - vi), n);
        lo = std::min(lo, e), hi = std::max(hi, e);
    }
    return lo >= 0 || hi <= 0;
}

// One term's irradiance and, where it is lit, its reflection point S (for the occlusion test).
struct TermLD {
    LD E = 0;
    V3 S{0, 0, 0};
};

// A flat mirror's inverse test (docs/physics.md "Two ways", 2.): same side, the crossing Q of
// F -> L' with the plane inside the outline; E = R I cos(theta)/|F - L'|^2. Q = P + q.
struct FlatLD {
    bool same_side = false;
    V3 Lv{0, 0, 0}, q{0, 0, 0};
    LD a = 0, b = 0;
};
FlatLD flat(V3 F, V3 L, V3 P, V3 n) {
    FlatLD f;
    f.a = dot(L - P, n), f.b = dot(F - P, n);
    if (f.a * f.b <= 0 || L.y <= 0) return f;
    f.same_side = true;
    f.Lv = L - (2 * f.a) * n;
    f.q = (F - P) + (f.b / (f.a + f.b)) * (f.Lv - F);
    return f;
}
LD point_E(V3 F, V3 Lv, LD RI) {
    const V3 v = Lv - F;
    const LD d2 = dot(v, v);
    return v.y > 0 ? RI * v.y / (d2 * std::sqrt(d2)) : 0;
}

// docs/physics.md "Circle": lit iff same side and |Q - P| <= r, E = R I cos(theta)/|F - L'|^2.
TermLD circle_E(V3 F, V3 L, LD I, V3 P, V3 n, LD r, LD R) {
    const FlatLD f = flat(F, L, P, n);
    if (!f.same_side || dot(f.q, f.q) > r * r || f.q.y + P.y < 0) return {};
    return {point_E(F, f.Lv, R * I), P + f.q};
}

// docs/physics.md "Polygon": the disc's test with the point-in-convex-polygon test for |Q - P| <= r.
TermLD polygon_E(V3 F, V3 L, LD I, V3 P, V3 n, const PolygonLD& poly, LD R) {
    const FlatLD f = flat(F, L, P, n);
    if (!f.same_side || f.q.y + P.y < 0 || !inside_polygon(f.q, P, n, poly)) return {};
    return {point_E(F, f.Lv, R * I), P + f.q};
}

// The in-plane problem of the sphere and the cylinder (docs/physics.md "Physically exact"): the
// reflection point on the circle of radius r about the origin, in the plane of V and w, solved by
// bisection on f(alpha) to the last bit of long double (not ref's Illinois/Halley). found is false
// where no point of the circle is seen from both V and w.
struct InPlaneLD {
    bool found = false;
    V3 S{0, 0, 0};  // relative to the circle's center
};
InPlaneLD in_plane_reflection(V3 V, V3 w, LD r) {
    InPlaneLD res;
    const LD a = len(V), b = len(w);
    if (!(a > r) || !(b > r)) return res;
    const V3 ex = (1 / a) * V;
    const LD fx = dot(w, ex), fy = len(cross(w, ex));
    const LD phi = std::atan2(fy, fx);
    const LD lo0 = std::max<LD>(0, phi - std::acos(r / b)), hi0 = std::min(phi, std::acos(r / a));
    if (lo0 > hi0) return res;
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
    if (!(a * c > r) || !(fx * c + fy * s > r)) return res;
    // ey: w's part across ex (any perpendicular on the axis, where alpha = 0 makes it unused).
    V3 e = w - fx * ex;
    const LD el = len(e);
    if (el > 0) e = (1 / el) * e;
    res.found = true;
    res.S = r * c * ex + r * s * e;
    return res;
}

// docs/physics.md "Physically exact": the in-plane reflection point, then Coddington.
TermLD sphere_E(V3 F, V3 L, LD I, V3 C, LD r, LD R) {
    if (!(L.y > 0)) return {};
    const V3 V = L - C, w = F - C;
    const InPlaneLD p = in_plane_reflection(V, w, r);
    if (!p.found) return {};
    const V3 S = p.S;  // S - C
    const V3 dL = V - S, dF = w - S;
    const LD sl = len(dL), t = len(dF);
    const LD cos_i = dot(S, dL) / (r * sl), down = (S.y - w.y) / t;
    if (!(cos_i > 0) || !(down > 0)) return {};
    const LD s_t = sl * r * cos_i / (r * cos_i + 2 * sl), s_s = sl * r / (r + 2 * sl * cos_i);
    return {R * I * s_t * s_s / (sl * sl * (s_t + t) * (s_s + t)) * down, C + S};
}

// docs/physics.md "Cylinder": the circle's in-plane problem across the axis, the axial unfolding
// S_a = L_a + (F_a - L_a) s_perp/(s_perp + t_perp), then the cylinder's irradiance formula (the
// same formula as ref::cylinder_irradiance_receiver; the reflection point found by bisection).
TermLD cylinder_E(V3 F, V3 L, LD I, V3 C, V3 axis, LD r, LD h, LD R) {
    if (!(L.y > 0)) return {};
    const V3 V = L - C, w = F - C;
    const LD La = dot(V, axis), Fa = dot(w, axis);
    const V3 Vp = V - La * axis, wp = w - Fa * axis;
    const InPlaneLD p = in_plane_reflection(Vp, wp, r);
    if (!p.found) return {};
    const V3 Sp = p.S - dot(p.S, axis) * axis;
    const LD sp = len(Vp - Sp), tp = len(wp - Sp);
    const LD cos_perp = dot(Sp, Vp - Sp) / (r * sp);
    const LD Sa = La + (Fa - La) * sp / (sp + tp);
    if (!(std::abs(Sa) <= h / 2) || !(cos_perp > 0)) return {};
    const V3 S = Sp + Sa * axis;
    const V3 dF = S - w;
    const LD t = len(dF), facing = dF.y / t;
    if (!(facing > 0)) return {};
    const LD st = sp + tp, kappa = (Fa - La) / st, rc = r * cos_perp;
    return {R * I * rc / ((1 + kappa * kappa) * st * (rc * st + 2 * sp * tp)) * facing, C + S};
}

// Lights with a size (docs/physics.md "Lights with a size"): the library's closed forms
// (ref::circle_irradiance_sized, ref::polygon_irradiance_sized) in long double, the same formula,
// so that the comparison isolates rounding; the closed form's own error against the exact
// integral is measured apart (PointError::closed_vs_exact).
LD disc_overlap_fraction(LD d, LD r1, LD r2) {
    if (d + r1 <= r2) return 1;
    if (d >= r1 + r2) return 0;
    if (d + r2 <= r1) return r2 * r2 / (r1 * r1);
    const LD c1 = std::clamp<LD>((d * d + r1 * r1 - r2 * r2) / (2 * d * r1), -1, 1);
    const LD c2 = std::clamp<LD>((d * d + r2 * r2 - r1 * r1) / (2 * d * r2), -1, 1);
    const LD area = r1 * r1 * (std::acos(c1) - c1 * std::sqrt(1 - c1 * c1)) + r2 * r2 * (std::acos(c2) - c2 * std::sqrt(1 - c2 * c2));
    return std::clamp<LD>(area / (kPi * r1 * r1), 0, 1);
}
LD halfplane_disc_fraction(LD t, LD h) {
    if (t >= h) return 1;
    if (t <= -h) return 0;
    const LD x = t / h;
    return LD(0.5) + (x * std::sqrt(1 - x * x) + std::asin(x)) / kPi;
}
// The disc's closed form (ref::circle_irradiance_sized: the trace's exact fast paths, then the
// cone's gnomonic chart at the rim point nearest the trace's center, the rim's osculating circle
// and the weight (1 + slope x)(1 - 2 |xi|^2) over the lens), the segments by atan2.
LD circular_segment_ld(LD s, LD c) { return std::atan2(s, c) - s * c; }
LD disc_rim_fraction(LD t, LD h, LD rc, LD slope, LD curv) {
    if (t >= h) return 1;
    if (t <= -h) return 0;
    const LD d = rc - t;
    LD area, moment, polar;
    if (2 * rc - t <= h) {
        area = kPi * rc * rc, moment = d * area, polar = area * (rc * rc / 2 + d * d);
    } else {
        const LD x1 = std::clamp<LD>((h * h - t * (2 * rc - t)) / (2 * d), -h, h), x2 = d - x1;
        const LD y = std::sqrt(std::max<LD>(0, (h - x1) * (h + x1))), y3 = y * y * y;
        const LD A1 = h * h * circular_segment_ld(std::min<LD>(y / h, 1), x1 / h);
        const LD A2 = rc * rc * circular_segment_ld(std::min<LD>(y / rc, 1), std::clamp<LD>(x2 / rc, -1, 1));
        area = A1 + A2, moment = d * A2;
        const LD polar2 = rc <= 30 * h ? (rc * rc / 2 + d * d) * A2 + y3 * x2 / 3 - 4 * d * y3 / 3 : A2 * (x1 * x1 + y * y / 5);
        polar = h * h * A1 / 2 + y3 * x1 / 3 + polar2;
    }
    return std::clamp<LD>((area + slope * moment - curv * polar) / (kPi * h * h * (1 - curv * h * h / 2)), 0, 1);
}
TermLD circle_sized_E(V3 F, V3 L, LD I, LD rho, V3 P, V3 n, LD r, LD R) {
    const FlatLD f = flat(F, L, P, n);
    if (!f.same_side || f.q.y + P.y < 0 || !(f.Lv.y - F.y > 0)) return {};
    const LD E = point_E(F, f.Lv, R * I);
    const LD q2 = dot(f.q, f.q);
    if (!(rho > 0)) return q2 <= r * r ? TermLD{E, P + f.q} : TermLD{};
    // The trace (ref::cone_trace_ellipse): center Q0 + s rho^2 v_t/(v_n^2 - rho^2), axes B, A.
    const V3 v = f.Lv - F;
    const LD vn = dot(v, n), s = f.b / (f.a + f.b), d2 = dot(v, v);
    const V3 vt = v - vn * n;
    const LD m2 = (std::abs(vn) - rho) * (std::abs(vn) + rho);
    const LD B = std::abs(f.b) * rho / std::sqrt(m2), A = B * std::sqrt((dot(vt, vt) + m2) / m2);
    const V3 C = f.q + (s * rho * rho / m2) * vt;  // relative to P
    const LD dc = len(C);
    if (dc + A <= r) return {E, P + f.q};
    if (dc - A >= r) return {};
    const LD dv = std::sqrt(d2);
    const V3 w = (1 / dv) * v;
    const LD tau = rho / std::sqrt((dv - rho) * (dv + rho));
    const V3 e1 = dot(vt, vt) > LD(1e-24) * vn * vn ? unit(vt)
                                                   : unit(cross(n, std::abs(n.x) < LD(0.9) ? V3{1, 0, 0} : V3{0, 1, 0}));
    const V3 u = dc > 0 ? (-1 / dc) * C : cross(n, e1);  // towards P; at P any (the minor axis, as the library)
    // The rim point P - r u in the chart xi = Y/k - w (ref::disc_rim_gnomonic).
    const V3 t0 = cross(n, u);
    const V3 Y = P - r * u - F, Y1 = r * t0, Y2 = r * u;
    const LD k = dot(w, Y), k1 = dot(w, Y1), k2 = dot(w, Y2);
    const V3 xi = (1 / k) * (Y - k * w);
    const V3 xi1 = (1 / k) * (Y1 - k1 * (xi + w));
    const V3 xi2 = (1 / k) * (Y2 - 2 * k1 * xi1 - k2 * (xi + w));
    const LD sp2 = dot(xi1, xi1);
    const V3 in = (1 / k) * (u - dot(w, u) * (xi + w));
    const V3 nu = unit(in - (dot(in, xi1) / sp2) * xi1);
    const LD kappa = std::max<LD>(0, dot(xi2, nu) / sp2);
    if (!(k > 0) || dc + r <= B || kappa * tau > LD(1.75)) {
        const LD h = std::sqrt(B * B + (A * A - B * B) * (dot(vt, vt) > 0 ? dot(u, vt) * dot(u, vt) / dot(vt, vt) : 0));
        const LD fr = disc_overlap_fraction(dc, h, r);
        return fr > 0 ? TermLD{E * fr, P + f.q} : TermLD{};
    }
    const LD t = -dot(nu, xi), l = len(xi + t * nu);
    const LD rc = kappa > 1e-6L / tau ? 1 / kappa : 1e6L * tau;
    const LD base = std::max<LD>(rc - t, rc / 2), xx = l * l / (base * base);
    const LD t_eff = t - base * xx / (std::sqrt(1 + xx) + 1);
    const V3 z = unit(nu + (1 / rc) * xi);
    const LD slope = std::clamp<LD>(z.y / w.y, -1 / tau, 1 / tau);  // N = (0, 1, 0)
    const LD curv = std::min<LD>(2, LD(0.5) / (tau * tau));
    const LD fraction = disc_rim_fraction(t_eff, tau, rc, slope, curv);
    if (!(fraction > 0)) return {};
    return {E * fraction, P + f.q};
}
// The unit disc against the convex polygon W (plane coordinates, either winding): its share inside
// and the inside part's first moment over pi, by the textbook signed sum over the edges of the
// disc's overlap with the triangle (origin, W_i, W_i+1): an edge's part inside the disc as a
// triangle, its parts outside as sectors by atan2, cos and sin of their end angles.
struct OverlapLD {
    LD f = 0, mx = 0, my = 0;
};
OverlapLD disc_polygon_overlap(const std::vector<std::pair<LD, LD>>& W) {
    const size_t m = W.size();
    using P2 = std::pair<LD, LD>;
    auto cross2 = [](P2 a, P2 b) { return a.first * b.second - a.second * b.first; };
    OverlapLD o;
    LD area = 0, twice = 0;
    for (size_t i = 0; i < m; ++i) twice += cross2(W[i], W[(i + 1) % m]);
    auto sector = [&](P2 a, P2 b) {
        const LD p1 = std::atan2(a.second, a.first);
        LD dp = std::atan2(cross2(a, b), a.first * b.first + a.second * b.second);
        area += dp / 2;
        o.mx += (std::sin(p1 + dp) - std::sin(p1)) / 3, o.my += (std::cos(p1) - std::cos(p1 + dp)) / 3;
    };
    for (size_t i = 0; i < m; ++i) {
        const P2 a = W[i], b = W[(i + 1) % m];
        const LD ex = b.first - a.first, ey = b.second - a.second, ee = ex * ex + ey * ey;
        if (!(ee > 0)) continue;
        // |a + t e|^2 = 1: t^2 ee + 2 t (a.e) + |a|^2 - 1 = 0, the chord's part within t in [0, 1].
        const LD ae = a.first * ex + a.second * ey, aa = a.first * a.first + a.second * a.second;
        const LD disc = ae * ae - ee * (aa - 1);
        LD t0 = 1, t1 = 0;
        if (disc > 0) t0 = std::max<LD>(0, (-ae - std::sqrt(disc)) / ee), t1 = std::min<LD>(1, (-ae + std::sqrt(disc)) / ee);
        if (!(t0 < t1)) {
            sector(a, b);
            continue;
        }
        const P2 p0{a.first + t0 * ex, a.second + t0 * ey}, p1{a.first + t1 * ex, a.second + t1 * ey};
        if (t0 > 0) sector(a, p0);
        const LD tri = cross2(p0, p1) / 2;
        area += tri, o.mx += tri * (p0.first + p1.first) / 3, o.my += tri * (p0.second + p1.second) / 3;
        if (t1 < 1) sector(p1, b);
    }
    const LD sign = twice > 0 ? 1 : -1;
    o.f = std::clamp<LD>(sign * area / kPi, 0, 1), o.mx *= sign / kPi, o.my *= sign / kPi;
    return o;
}
// The cone's trace on the plane, exactly (the library's cone_trace_ellipse): center and semi-axes.
struct EllipseLD {
    V3 center, major, minor;
};
EllipseLD cone_trace_ellipse(V3 F, V3 S, LD rho, V3 P, V3 n) {
    const LD b = dot(F - P, n);
    const V3 v = S - F;
    const LD vn = dot(v, n);
    const V3 vt = v - vn * n;
    const LD vt2 = dot(vt, vt), m2 = vn * vn - rho * rho, s = -b / vn;
    const LD B = std::abs(b) * rho / std::sqrt(m2), A = B * std::sqrt((vt2 + m2) / m2);
    const V3 e1 = vt2 > 1e-24L * vn * vn ? (1 / std::sqrt(vt2)) * vt
                                         : unit(cross(n, std::abs(n.x) < 0.9L ? V3{1, 0, 0} : V3{0, 1, 0}));
    return {F + s * v + (s * rho * rho / m2) * vt, A * e1, B * cross(n, e1)};
}
TermLD polygon_sized_E(V3 F, V3 L, LD I, LD rho, V3 P, V3 n, const PolygonLD& poly, LD R) {
    const FlatLD f = flat(F, L, P, n);
    if (!f.same_side || f.q.y + P.y < 0 || !(f.Lv.y - F.y > 0)) return {};
    const LD vn = std::abs(dot(f.Lv - F, n));
    const EllipseLD e = cone_trace_ellipse(F - P, f.Lv - P, vn - rho > 1e-6L * vn ? rho : 0, V3{0, 0, 0}, n);
    const size_t m = poly.V.size();
    V3 area{0, 0, 0};
    for (size_t i = 0; i < m; ++i) area = area + cross(poly.V[i] - P, poly.V[(i + 1) % m] - P);
    const LD orientation = dot(area, n) > 0 ? 1 : -1;
    LD lost = 0, lone_t = 0, lone_h = 0;
    V3 lone_u{0, 0, 0};
    int straddling = 0;
    for (size_t i = 0; i < m; ++i) {
        const V3 vi = poly.V[i] - P, edge = poly.V[(i + 1) % m] - poly.V[i];
        const V3 u = unit(orientation * cross(n, edge));
        const LD t = dot(u, e.center - vi), um = dot(u, e.major), uv = dot(u, e.minor);
        const LD h = std::sqrt(um * um + uv * uv);
        if (t <= -h) return {};
        if (std::abs(t) < h) ++straddling, lone_t = t, lone_h = h, lone_u = u;
        lost += 1 - halfplane_disc_fraction(t, h);
    }
    LD fraction = 1;
    if (straddling > 0) {
        // The weight (N.D)|n.D|/|D|^4 linear about the center, N = (0, 1, 0): gradient g.
        const V3 D = e.center - (F - P);
        const V3 g = (1 / D.y) * V3{0, 1, 0} - (4 / dot(D, D)) * D;
        const LD gx = dot(g, e.major), gy = dot(g, e.minor);
        if (straddling == 1) {
            const LD x = lone_t / lone_h, w = std::sqrt(std::max<LD>(0, 1 - x * x));
            const LD ux = dot(lone_u, e.major) / lone_h, uy = dot(lone_u, e.minor) / lone_h;
            fraction = 1 - lost + (gx * ux + gy * uy) * 2 * w * w * w / (3 * kPi);
        } else {
            const LD M2 = dot(e.major, e.major), m2 = dot(e.minor, e.minor);
            std::vector<std::pair<LD, LD>> W;
            for (const V3& v : poly.V) {
                const V3 x = (v - P) - e.center;
                W.push_back({dot(x, e.major) / M2, dot(x, e.minor) / m2});
            }
            const OverlapLD o = disc_polygon_overlap(W);
            fraction = o.f + gx * o.mx + gy * o.my;
        }
        fraction = fraction < 1e-6L ? 0 : std::min<LD>(fraction, 1);
    }
    if (!(fraction > 0)) return {};
    return {point_E(F, f.Lv, R * I) * fraction, P + f.q};
}

// Segment tests of docs/physics.md "Occlusion" in long double: touching does not block.
bool segment_meets_sphere(V3 a, V3 b, V3 C, LD r) {
    const V3 d = b - a, ac = C - a;
    const LD dd = dot(d, d);
    const LD t = dd > 0 ? std::clamp<LD>(dot(ac, d) / dd, 0, 1) : 0;
    const V3 q = ac - t * d;
    return dot(q, q) < r * r;
}
bool plane_crossing(V3 a, V3 b, V3 P, V3 n, V3& q) {
    const LD sa = dot(a - P, n), sb = dot(b - P, n);
    if (!((sa > 0 && sb < 0) || (sa < 0 && sb > 0))) return false;
    q = a + (sa / (sa - sb)) * (b - a);
    return true;
}
bool segment_meets_cylinder(V3 a, V3 b, V3 C, V3 axis, LD r, LD h) {
    const V3 d = b - a, ac = a - C;
    const V3 op = ac - dot(ac, axis) * axis, dp = d - dot(d, axis) * axis;
    const LD A = dot(dp, dp), B = dot(op, dp);
    if (!(A > 0)) return false;
    // |op + t dp| = r: t = (-B +- sqrt(B^2 - A c))/A, the discriminant as A (r^2 - |closest|^2).
    const V3 closest = op - (B / A) * dp;
    const LD disc = A * (r * r - dot(closest, closest));
    if (disc < 0) return false;
    for (LD t : {(-B - std::sqrt(disc)) / A, (-B + std::sqrt(disc)) / A})
        if (t >= 0 && t <= 1 && std::abs(dot(ac + t * d, axis)) <= h / 2) return true;
    return false;
}
bool segment_meets(V3 a, V3 b, const Object& o) {
    const V3 c = ld(o.center);
    switch (o.type) {
        case ObjectType::sphere: return segment_meets_sphere(a, b, c, o.radius);
        case ObjectType::cylinder: return segment_meets_cylinder(a, b, c, ld(o.axis), o.radius, o.height);
        case ObjectType::cone: throw std::runtime_error("cones have no long-double twin yet");
        case ObjectType::circle: {
            V3 q;
            if (!plane_crossing(a, b, c, ld(o.normal), q)) return false;
            return dot(q - c, q - c) < LD(o.radius) * o.radius;
        }
        case ObjectType::polygon: {
            V3 q;
            if (!plane_crossing(a, b, c, ld(o.normal), q)) return false;
            return inside_polygon(q - c, c, ld(o.normal), polygon_ld(o));
        }
    }
    return false;
}

TermLD term_E(const Light& l, const Object& o, V3 F) {
    const V3 L = ld(l.position), c = ld(o.center);
    const LD I = l.intensity, R = o.reflectance, rho = l.radius;
    switch (o.type) {
        case ObjectType::circle:
            return rho > 0 ? circle_sized_E(F, L, I, rho, c, ld(o.normal), o.radius, R) : circle_E(F, L, I, c, ld(o.normal), o.radius, R);
        case ObjectType::polygon:
            return rho > 0 ? polygon_sized_E(F, L, I, rho, c, ld(o.normal), polygon_ld(o), R)
                           : polygon_E(F, L, I, c, ld(o.normal), polygon_ld(o), R);
        // The library's closed form for a convex mirror and a sized light: the point formula at
        // the light's center (sized_light.hpp).
        case ObjectType::sphere: return sphere_E(F, L, I, c, o.radius, R);
        case ObjectType::cylinder: return cylinder_E(F, L, I, c, ld(o.axis), o.radius, o.height, R);
        case ObjectType::cone: throw std::runtime_error("cones have no long-double twin yet");
    }
    return {};
}

// The double reference's terms of the same formulas (for lights with a size the closed forms, not
// ref::floor_irradiance's exact integral), with its reach decision and its occlusion test.
double ref_term(const Light& l, const Object& o, glm::dvec3 F) {
    const glm::dvec3 L = l.position, N{0.0, 1.0, 0.0};
    const double I = l.intensity, rho = l.radius;
    switch (o.type) {
        case ObjectType::circle:
            return rho > 0 ? ref::circle_irradiance_sized(F, N, L, I, rho, o.center, o.normal, o.radius, o.reflectance)
                           : ref::circle_irradiance_exact_at(F, N, L, I, o.center, o.normal, o.radius, o.reflectance);
        case ObjectType::polygon: {
            const ref::PolygonVertices V = ref::polygon_vertices(o.vertices);
            const int m = int(o.vertices.size());
            return rho > 0 ? ref::polygon_irradiance_sized(F, N, L, I, rho, o.center, o.normal, V, m, o.reflectance)
                           : ref::polygon_irradiance_exact_at(F, N, L, I, o.center, o.normal, V, m, o.reflectance);
        }
        case ObjectType::sphere: return ref::sphere_irradiance_exact_at(F, N, L, I, o.center, o.radius, o.reflectance);
        case ObjectType::cylinder:
            return ref::cylinder_irradiance_exact_at(F, N, L, I, o.center, o.axis, o.radius, o.height, o.reflectance);
        case ObjectType::cone:
            return ref::cone_irradiance_exact_at(F, N, L, I, o.center, o.axis, o.radius, o.radius1, o.height, o.reflectance);
    }
    return 0.0;
}

glm::dvec3 grid_center(const FloorGrid& g) { return {(g.x0 + g.x1) / 2, 0.0, (g.z0 + g.z1) / 2}; }

// Fresnel's factor in long double (docs/physics.md "Fresnel"), at the term's own reflection point
// S: pbrt's FrComplex in complex arithmetic (not the library's real form), Schlick's as written.
LD fresnel_ld(const Object& o, V3 L, V3 S) {
    if (o.fresnel.kind == FresnelKind::none) return 1;
    V3 m = ld(o.normal);
    if (o.type == ObjectType::sphere) m = unit(S - ld(o.center));
    if (o.type == ObjectType::cylinder) {
        const V3 a = ld(o.axis), w = S - ld(o.center);
        const V3 radial = w - dot(w, a) * a;
        m = unit(radial);
    }
    const V3 toL = L - S;
    const LD c = std::min(LD(1), std::abs(dot(m, toL)) / len(toL));
    if (o.fresnel.kind == FresnelKind::schlick) {
        const LD r0 = o.fresnel.r0;
        return r0 + (1 - r0) * std::pow(1 - c, LD(5));
    }
    using C = std::complex<LD>;
    const C eta(o.fresnel.n, o.fresnel.k);
    const C cos_t = std::sqrt(LD(1) - (1 - c * c) / (eta * eta));
    const C parl = (eta * c - cos_t) / (eta * c + cos_t), perp = (c - eta * cos_t) / (c + eta * cos_t);
    return (std::norm(parl) + std::norm(perp)) / 2;
}

}  // namespace

long double precise_irradiance(const Scene& scene, glm::dvec3 F) {
    const bool occlusion = scene.occlusion && scene.objects.size() > 1;
    const V3 Fl = ld(F);
    LD E = 0;
    for (const Light& l : scene.lights)
        for (size_t k = 0; k < scene.objects.size(); ++k) {
            const Object& o = scene.objects[k];
            // The host's one reach decision (reference/reach.hpp) is a decision, not arithmetic:
            // every path follows it, this one too.
            if (!ref::reflects(l, o)) continue;
            // A concave face: the double reference (its roots bisected to the last bit of phi,
            // 1e-16 against float32's 1e-7), as long double has no twin of it.
            if (o.type == ObjectType::cylinder && has_inner_face(o)) {
                E += ref::cylinder_faces_term(scene, k, l, Method::exact, F, {0.0, 1.0, 0.0});
                continue;
            }
            if (o.type == ObjectType::cone && has_inner_face(o)) {
                E += ref::cone_faces_term(scene, k, l, Method::exact, F, {0.0, 1.0, 0.0});
                continue;
            }
            const TermLD t = term_E(l, o, Fl);
            if (!(t.E > 0)) continue;
            bool blocked = false;
            // A sized light is tested from its center, as host/reference/occlusion does.
            for (size_t j = 0; occlusion && j < scene.objects.size() && !blocked; ++j)
                blocked = j != k && (segment_meets(ld(l.position), t.S, scene.objects[j]) ||
                                     segment_meets(t.S, Fl, scene.objects[j]));
            if (!blocked) E += t.E * fresnel_ld(o, ld(l.position), t.S);
        }
    return E;
}

double closed_form_irradiance(const Scene& scene, glm::dvec3 F) {
    const bool occlusion = scene.occlusion && scene.objects.size() > 1;
    double E = 0.0;
    for (const Light& l : scene.lights)
        for (size_t k = 0; k < scene.objects.size(); ++k) {
            if (!ref::reflects(l, scene.objects[k])) continue;
            if (scene.objects[k].type == ObjectType::cylinder && has_inner_face(scene.objects[k])) {
                E += ref::cylinder_faces_term(scene, k, l, Method::exact, F, {0.0, 1.0, 0.0});
                continue;
            }
            if (scene.objects[k].type == ObjectType::cone && has_inner_face(scene.objects[k])) {
                E += ref::cone_faces_term(scene, k, l, Method::exact, F, {0.0, 1.0, 0.0});
                continue;
            }
            const double e = ref_term(l, scene.objects[k], F) * ref::object_fresnel(scene.objects[k], l.position, F);
            if (e > 0.0 && !(occlusion && ref::term_blocked(scene, k, l.position, F))) E += e;
        }
    return E;
}

bool has_sized_light(const Scene& scene) {
    return std::any_of(scene.lights.begin(), scene.lights.end(), [](const Light& l) { return l.radius > 0.0; });
}

PointError double_vs_long_double(const Scene& scene, const FloorGrid& grid) {
    PointError e;
    const bool sized = has_sized_light(scene);
    LD diff = 0, sum = 0, max_diff = 0, max_ref = 0;
    double model_diff = 0.0, exact_sum = 0.0;
    for (int j = 0; j < grid.height; ++j)
        for (int i = 0; i < grid.width; ++i) {
            const glm::dvec2 xz = grid.at(i + 0.5, j + 0.5);
            const glm::dvec3 F{xz.x, 0.0, xz.y};
            // Point lights: closed_form_irradiance is ref::floor_irradiance's exact method term
            // for term; with a size, the closed forms, and the exact integral apart.
            const double Ed = sized ? closed_form_irradiance(scene, F) : ref::floor_irradiance(scene, Method::exact, F);
            const LD El = precise_irradiance(scene, F);
            if (!std::isfinite(Ed) || !std::isfinite(El)) e.finite = false;
            diff += std::abs(Ed - El), sum += El;
            max_diff = std::max(max_diff, std::abs(Ed - El)), max_ref = std::max(max_ref, El);
            if (sized) {
                const double Ex = ref::floor_irradiance(scene, Method::exact, F);
                if (!std::isfinite(Ex)) e.finite = false;
                model_diff += std::abs(Ed - Ex), exact_sum += Ex;
            }
        }
    e.rel_l1 = sum > 0 ? double(diff / sum) : (diff > 0 ? INFINITY : 0.0);
    e.rel_max = max_ref > 0 ? double(max_diff / max_ref) : (max_diff > 0 ? INFINITY : 0.0);
    if (sized) e.closed_vs_exact = exact_sum > 0.0 ? model_diff / exact_sum : (model_diff > 0.0 ? INFINITY : 0.0);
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
