#include "reference/rough_mirror.hpp"

#include "reference/circle.hpp"
#include "reference/cone.hpp"
#include "reference/occlusion.hpp"
#include "reference/quadrature.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <vector>

namespace srefl::ref {

double ggx_distribution(double alpha, double cos_h, double sin2_h) {
    const double a2 = alpha * alpha;
    const double q = cos_h * cos_h * a2 + sin2_h;
    return a2 / (M_PI * q * q);
}

double ggx_lambda(double alpha, double cos_theta) {
    const double c2 = cos_theta * cos_theta;
    const double x = alpha * alpha * std::max(0.0, 1.0 - c2) / c2;
    return x / (2.0 * (1.0 + std::sqrt(1.0 + x)));
}

double ggx_g2(double alpha, double cos_i, double cos_o) {
    return 1.0 / (1.0 + ggx_lambda(alpha, cos_i) + ggx_lambda(alpha, cos_o));
}

double ggx_g1(double alpha, double cos_theta) { return 1.0 / (1.0 + ggx_lambda(alpha, cos_theta)); }

double rough_fresnel(const Object& o, double /*cos_ih*/) { return o.reflectance; }

double rough_integrand(const Object& o, glm::dvec3 S, glm::dvec3 n, glm::dvec3 L, double I, glm::dvec3 x,
                       glm::dvec3 N, glm::dvec3 emitter) {
    glm::dvec3 wi = L - S, wo = x - S;
    const double dL2 = glm::dot(wi, wi), dx2 = glm::dot(wo, wo);
    if (!(dL2 > 0.0) || !(dx2 > 0.0)) return 0.0;
    wi /= std::sqrt(dL2), wo /= std::sqrt(dx2);
    if (emitter != glm::dvec3(0.0)) I *= std::max(0.0, -glm::dot(emitter, wi));  // a Lambertian emitter
    double ci = glm::dot(n, wi);
    const bool two_faces = o.type == ObjectType::circle || o.type == ObjectType::polygon;
    if (two_faces && ci < 0.0) n = -n, ci = -ci;
    const double co = glm::dot(n, wo), cr = -glm::dot(N, wo);
    if (!(ci > 0.0) || !(co > 0.0) || !(cr > 0.0)) return 0.0;
    const glm::dvec3 h = glm::normalize(wi + wo);
    const glm::dvec3 nxh = glm::cross(n, h);
    const double D = ggx_distribution(o.roughness, glm::dot(n, h), glm::dot(nxh, nxh));
    const double G2 = ggx_g2(o.roughness, ci, co);
    return rough_fresnel(o, glm::dot(wi, h)) * D * G2 * 0.25 * I / dL2 * cr / dx2;
}

namespace {

const GaussLegendre& rule(int n) {
    static std::mutex m;
    static std::map<int, GaussLegendre> cache;
    std::lock_guard<std::mutex> lock(m);
    auto it = cache.find(n);
    if (it == cache.end()) it = cache.emplace(n, gauss_legendre(n)).first;
    return it->second;
}

// The integral of f(u) over [lo, hi] with u = w tan t: nodes crowd within a few w of u = 0,
// where a lobe 1/(1 + (u/w)^2)^2 becomes the smooth cos^2 t (w > 0).
template <class Fn>
double integrate_concentrated(const Fn& f, double lo, double hi, double w, const GaussLegendre& g) {
    if (!(hi > lo)) return 0.0;
    const double t0 = std::atan(lo / w), t1 = std::atan(hi / w);
    const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
    double sum = 0.0;
    for (size_t k = 0; k < g.nodes.size(); ++k) {
        const double t = mid + half * g.nodes[k];
        const double c = std::cos(t);
        sum += g.weights[k] * f(w * std::tan(t)) * w / (c * c);
    }
    return sum * half;
}

bool path_blocked(const RoughBlockers& b, glm::dvec3 L, glm::dvec3 S, glm::dvec3 x) {
    if (!b.scene) return false;
    const glm::dvec3 Sa = glm::mix(S, L, kOcclusionEndTrim), Sb = glm::mix(S, x, kOcclusionEndTrim);
    for (size_t k = 0; k < b.scene->objects.size(); ++k) {
        if (k == b.self) continue;
        const Object& blocker = b.scene->objects[k];
        if (segment_meets_object(L, Sa, blocker) || segment_meets_object(Sb, x, blocker)) return true;
    }
    return false;
}

void basis(glm::dvec3 n, glm::dvec3& e1, glm::dvec3& e2) {
    const glm::dvec3 helper = std::abs(n.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    e1 = glm::normalize(glm::cross(n, helper));
    e2 = glm::cross(n, e1);
}

// A disc or a polygon: rows v = const of the outline in the plane's coordinates (u, v) about S0.
double flat_irradiance(const Object& o, glm::dvec3 L, double I, glm::dvec3 me, glm::dvec3 x, glm::dvec3 N, int nodes,
                       const RoughBlockers& blockers) {
    const glm::dvec3 P = o.center, n = o.normal;
    const double a = glm::dot(L - P, n), b = glm::dot(x - P, n);
    // wo must lie on wi's side of the plane: the receiver on the light's side.
    if (!(a * b > 0.0)) return 0.0;
    const glm::dvec3 Lv = mirror_virtual_light(L, P, n);
    const glm::dvec3 S0 = x + (Lv - x) * (b / (a + b));
    const double w = 2.0 * o.roughness / (1.0 / glm::length(L - S0) + 1.0 / glm::length(x - S0));
    // The rows run along the plane of incidence's tangent e1 and across it (e2): the lobe's
    // principal axes there, so that each row's peak lies at u = 0.
    glm::dvec3 e1, e2;
    basis(n, e1, e2);
    const glm::dvec3 tangent = (L - S0) - glm::dot(L - S0, n) * n;
    if (glm::dot(tangent, tangent) > 1e-20 * glm::dot(L - S0, L - S0)) {
        e1 = glm::normalize(tangent);
        e2 = glm::cross(n, e1);
    }
    const GaussLegendre& g = rule(nodes);
    auto value = [&](double u, double v) {
        const glm::dvec3 S = S0 + u * e1 + v * e2;
        const double e = rough_integrand(o, S, n, L, I, x, N, me);
        return e > 0.0 && path_blocked(blockers, L, S, x) ? 0.0 : e;
    };
    if (o.type == ObjectType::circle) {
        const double cu = glm::dot(P - S0, e1), cv = glm::dot(P - S0, e2), r = o.radius;
        // v = cv + r sin(theta): the row's half-length r cos(theta) has no square root there;
        // theta is concentrated about S0's row, theta0, with the lobe's width in theta.
        const double theta0 = std::asin(std::clamp(-cv / r, -1.0, 1.0));
        const double wt = std::min(M_PI, w / (r * std::max(std::cos(theta0), std::sqrt(w / r))));
        auto row = [&](double dt) {
            const double theta = theta0 + dt;
            const double v = cv + r * std::sin(theta), half = r * std::cos(theta);
            const double inner = integrate_concentrated([&](double u) { return value(u, v); }, cu - half, cu + half, w, g);
            return inner * r * std::cos(theta);
        };
        return integrate_concentrated(row, -0.5 * M_PI - theta0, 0.5 * M_PI - theta0, wt, g);
    }
    // A convex polygon: between consecutive vertex rows the row's ends move linearly.
    const size_t m = o.vertices.size();
    std::vector<double> vu(m), vv(m);
    for (size_t i = 0; i < m; ++i) vu[i] = glm::dot(o.vertices[i] - S0, e1), vv[i] = glm::dot(o.vertices[i] - S0, e2);
    std::vector<double> breaks = vv;
    std::sort(breaks.begin(), breaks.end());
    auto row = [&](double v) {
        double lo = INFINITY, hi = -INFINITY;
        for (size_t i = 0; i < m; ++i) {
            const size_t j = (i + 1) % m;
            const double v0 = vv[i], v1 = vv[j];
            if ((v < std::min(v0, v1)) || (v > std::max(v0, v1)) || v0 == v1) continue;
            const double u = vu[i] + (vu[j] - vu[i]) * (v - v0) / (v1 - v0);
            lo = std::min(lo, u), hi = std::max(hi, u);
        }
        if (!(hi > lo)) return 0.0;
        return integrate_concentrated([&](double u) { return value(u, v); }, lo, hi, w, g);
    };
    double sum = 0.0;
    for (size_t k = 0; k + 1 < breaks.size(); ++k) {
        const double v0 = breaks[k], v1 = breaks[k + 1];
        if (!(v1 > v0)) continue;
        sum += integrate_concentrated(row, v0, v1, w, g);
    }
    return sum;
}

// The sphere: geodesic polar coordinates (beta, phi) about the reflection point's normal m0.
double sphere_irradiance(const Object& o, glm::dvec3 L, double I, glm::dvec3 me, glm::dvec3 x, glm::dvec3 N, int nodes,
                         const RoughBlockers& blockers) {
    const glm::dvec3 C = o.center;
    const double r = o.radius;
    const SphereReflection s = sphere_reflection_point(x, L, C, r);
    // Without a reflection point (the receiver in the sphere's shadow, or behind it) the lobe's
    // tail is centred on the bisector of the directions from C.
    const glm::dvec3 m0 = s.found ? glm::normalize(s.S - C) : glm::normalize(glm::normalize(L - C) + glm::normalize(x - C));
    if (!(glm::dot(m0, m0) > 0.5)) return 0.0;
    const glm::dvec3 S0 = C + r * m0;
    const double inv = 0.5 * (1.0 / glm::length(L - S0) + 1.0 / glm::length(x - S0));
    glm::dvec3 e1, e2;
    basis(m0, e1, e2);
    // The sphere's point at tangent-plane offset d from S0 (the azimuthal equidistant map:
    // geodesic distance |d|), and its normal.
    auto point = [&](glm::dvec3 d, glm::dvec3& m) {
        const double len = glm::length(d), beta = len / r;
        m = len > 0.0 ? std::cos(beta) * m0 + std::sin(beta) * (d / len) : m0;
        return C + r * m;
    };
    // The lobe's ellipse: tan^2(theta_h) = d^T Q d about S0, Q by differences; near grazing it is
    // long and thin, and polar coordinates about S0 in the ellipse's own axes (d = rho (w1 cos psi
    // E1 + w2 sin psi E2), w = alpha / sqrt(eigenvalue)) make it round. Without a reflection point:
    // the round width alpha / (1/r + (1/|L - S0| + 1/|S0 - x|)/2). A wide lobe (alpha >= 0.1)
    // covers much of the sphere, where its ellipse says little: the round rule converges faster
    // there (measured in tests/unit/test_rough_mirror.cpp, QuadratureConverges).
    glm::dvec3 E1 = e1, E2 = e2;
    double w1 = o.roughness / (1.0 / r + inv), w2 = w1;
    if (s.found && o.roughness < 0.1) {
        auto tan2 = [&](glm::dvec3 d) {
            glm::dvec3 m;
            const glm::dvec3 S = point(d, m);
            const glm::dvec3 h = glm::normalize(glm::normalize(L - S) + glm::normalize(x - S));
            const glm::dvec3 mxh = glm::cross(m, h);
            const double mh = glm::dot(m, h);
            return glm::dot(mxh, mxh) / (mh * mh);
        };
        const double eps = 1e-4 / (1.0 / r + inv);
        const double a = tan2(eps * e1) / (eps * eps), c = tan2(eps * e2) / (eps * eps);
        const double b = 0.5 * (tan2(eps * (e1 + e2)) / (eps * eps) - a - c);
        const double mean = 0.5 * (a + c), dev = std::hypot(0.5 * (a - c), b);
        const double lmin = mean - dev, lmax = mean + dev;
        if (lmin > 0.0) {
            // The eigenvector of the smaller eigenvalue: the ellipse's long axis.
            const double ang = 0.5 * std::atan2(2.0 * b, a - c) + 0.5 * M_PI;
            E1 = std::cos(ang) * e1 + std::sin(ang) * e2;
            E2 = glm::cross(m0, E1);
            w1 = o.roughness / std::sqrt(lmin), w2 = o.roughness / std::sqrt(lmax);
        }
    }
    const GaussLegendre& g = rule(nodes);
    const int n_phi = 2 * nodes;
    double sum = 0.0;
    const glm::dvec3 V = L - C, W = x - C;
    const double kV = r / glm::length(V), kW = r / glm::length(W);
    const glm::dvec3 uV = glm::normalize(V), uW = glm::normalize(W);
    for (int k = 0; k < n_phi; ++k) {  // periodic in psi: the trapezoid rule
        const double psi = 2.0 * M_PI * (k + 0.5) / n_phi;
        const glm::dvec3 dir = w1 * std::cos(psi) * E1 + w2 * std::sin(psi) * E2;
        const double ell = glm::length(dir);
        const glm::dvec3 t = dir / ell;
        // Along this great circle, m.u > k (the point seen from L, from x) is an arc
        // |beta - beta_u| < acos(k / R): integrating over the two arcs' overlap leaves no kink inside.
        double lo = 0.0, hi = M_PI;
        for (const auto& [u, kk] : {std::pair<glm::dvec3, double>{uV, kV}, std::pair<glm::dvec3, double>{uW, kW}}) {
            const double A = glm::dot(m0, u), B = glm::dot(t, u), R = std::hypot(A, B);
            if (!(R > kk)) {
                hi = lo;
                break;
            }
            const double centre = std::atan2(B, A), half = std::acos(kk / R);
            lo = std::max(lo, centre - half), hi = std::min(hi, centre + half);
        }
        if (!(hi > lo)) continue;
        sum += integrate_concentrated(
            [&](double rho) {
                glm::dvec3 m;
                const glm::dvec3 S = point(rho * dir, m);
                const double e = rough_integrand(o, S, m, L, I, x, N, me);
                if (!(e > 0.0) || path_blocked(blockers, L, S, x)) return 0.0;
                const double beta = rho * ell / r;
                return e * w1 * w2 * rho * (beta > 0.0 ? std::sin(beta) / beta : 1.0);
            },
            lo * r / ell, hi * r / ell, 1.0, g);
    }
    return sum * 2.0 * M_PI / n_phi;
}

// A curved mirror's lobe on its surface about the reflection point, in (arc s across, t along the
// axis or generator): its widths and the tilt dt = tilt s of each column's peak, from tan^2(theta_h)'s
// quadratic form a s^2 + 2 b s t + c t^2 by differences (tan2(s, t)), where `differences` (the
// perfect point is on the surface) and the form is definite; else alpha/(curvature + inv/2)
// across and 2 alpha/inv along (inv = 1/|L - S| + 1/|S - x|). Where the plane of incidence is
// oblique to the axis the lobe's ellipse is tilted, and each column's peak lies off t = 0.
struct LobeWidths {
    double across, along, tilt;
};
template <class Tan2>
LobeWidths lobe_widths(double alpha, double curvature, double inv, bool differences, const Tan2& tan2) {
    LobeWidths w{alpha / (curvature + 0.5 * inv), 2.0 * alpha / inv, 0.0};
    if (differences) {
        const double eps = 1e-4 / std::max(curvature, inv);
        const double a = tan2(eps, 0.0) / (eps * eps), c = tan2(0.0, eps) / (eps * eps);
        const double b = 0.5 * (tan2(eps, eps) / (eps * eps) - a - c);
        if (a > 0.0 && c > 0.0 && a * c - b * b > 0.0) {
            w.tilt = -b / c;
            w.along = alpha / std::sqrt(c);
            w.across = alpha / std::sqrt(a - b * b / c);
        }
    }
    return w;
}

// The cylinder: arc length s about the reflection point's azimuth by the axial position z.
double cylinder_irradiance(const Object& o, glm::dvec3 L, double I, glm::dvec3 me, glm::dvec3 x, glm::dvec3 N, int nodes,
                           const RoughBlockers& blockers) {
    const glm::dvec3 C = o.center, ax = o.axis;
    const double r = o.radius, hh = 0.5 * o.height;
    const glm::dvec3 V = L - C, W = x - C;
    const double La = glm::dot(V, ax), xa = glm::dot(W, ax);
    const glm::dvec3 Vp = V - La * ax, Wp = W - xa * ax;
    if (!(glm::dot(Vp, Vp) > r * r)) return 0.0;  // the light sees no outer face
    const SphereReflection s = alhazen_reflection_point_relative(Vp, Wp, r);
    glm::dvec3 m0;
    double z0;
    if (s.found) {
        m0 = glm::normalize(s.S);
        const double sp = glm::length(s.S - Vp), tp = glm::length(Wp - s.S);
        z0 = La + (xa - La) * sp / (sp + tp);  // the axial unfolding of the perfect path
    } else {
        m0 = glm::normalize(glm::normalize(Vp) + (glm::dot(Wp, Wp) > 0.0 ? glm::normalize(Wp) : glm::dvec3(0.0)));
        z0 = 0.5 * (La + xa);
    }
    if (!(glm::dot(m0, m0) > 0.5)) return 0.0;
    const glm::dvec3 e2 = glm::cross(ax, m0);
    auto point = [&](double arc, double z, glm::dvec3& m) {
        const double phi = arc / r;
        m = std::cos(phi) * m0 + std::sin(phi) * e2;
        return C + r * m + z * ax;
    };
    // tan^2(theta_h) at (arc s, axial offset dz) from the perfect reflection point: lobe_widths' form.
    auto tan2 = [&](double arc, double dz) {
        glm::dvec3 m;
        const glm::dvec3 S = point(arc, z0 + dz, m);
        const glm::dvec3 h = glm::normalize(glm::normalize(L - S) + glm::normalize(x - S));
        const glm::dvec3 mxh = glm::cross(m, h);
        const double mh = glm::dot(m, h);
        return glm::dot(mxh, mxh) / (mh * mh);
    };
    const glm::dvec3 S0 = C + r * m0 + z0 * ax;
    const double inv = 1.0 / glm::length(L - S0) + 1.0 / glm::length(x - S0);
    const LobeWidths lobe = lobe_widths(o.roughness, 1.0 / r, inv, s.found, tan2);
    const double ws = lobe.across, wz = lobe.along, tilt = lobe.tilt;
    // The arcs of the circle seen from L and from x (m.V_perp > r, m.W_perp > r): their overlap.
    double lo = -M_PI, hi = M_PI;
    for (const glm::dvec3& u : {Vp, Wp}) {
        const double A = glm::dot(m0, u), B = glm::dot(e2, u), R = std::hypot(A, B);
        if (!(R > r)) return 0.0;
        const double centre = std::atan2(B, A), half = std::acos(r / R);
        lo = std::max(lo, centre - half), hi = std::min(hi, centre + half);
    }
    if (!(hi > lo)) return 0.0;
    const GaussLegendre& g = rule(nodes);
    auto column = [&](double arc) {
        const double zc = z0 + tilt * arc;  // the column's peak
        return integrate_concentrated(
            [&](double dz) {
                glm::dvec3 m;
                const glm::dvec3 S = point(arc, zc + dz, m);
                const double e = rough_integrand(o, S, m, L, I, x, N, me);
                return e > 0.0 && path_blocked(blockers, L, S, x) ? 0.0 : e;
            },
            -hh - zc, hh - zc, wz, g);
    };
    return integrate_concentrated(column, lo * r, hi * r, ws, g);
}

// The cone: the arc at the reflection point's radius about its azimuth, by the distance along
// the generator, on which the normal is constant (the cylinder's coordinates on a frustum: the
// area element is r(l) dphi dl, r(l) the radius l along the generator from the r0 rim). Each
// azimuth window where both L and x see the outer face (cone_outer_windows) is taken apart, so no
// kink lies inside a rule's range.
double cone_irradiance(const Object& o, glm::dvec3 L, double I, glm::dvec3 me, glm::dvec3 x, glm::dvec3 N, int nodes,
                       const RoughBlockers& blockers) {
    const glm::dvec3 C = o.center, ax = o.axis;
    const double r0 = o.radius, r1 = o.radius1, h = o.height;
    double wlo[3], whi[3];
    const int windows = cone_outer_windows(x, L, C, ax, r0, r1, h, wlo, whi);
    if (windows == 0) return 0.0;
    const ConeResidualFrame frame = cone_residual_frame(ax, r0, r1, h);  // the windows' azimuths
    const glm::dvec3 e1 = frame.e1, e2 = frame.e2;
    const double k = frame.k, cb = frame.norm, len = h / cb;
    // S at azimuth phi, l along the generator: C + (l cb - h/2) axis + r(l) u, normal (u - k axis) cb.
    auto point = [&](double phi, double l, glm::dvec3& m, double& rad) {
        const glm::dvec3 u = std::cos(phi) * e1 + std::sin(phi) * e2;
        m = (u - k * ax) * cb;
        rad = r0 + (r1 - r0) * (l / len);
        return C + (l * cb - 0.5 * h) * ax + rad * u;
    };
    // tan^2(theta_h) at azimuth phi, l along the generator: the lobe's exponent.
    auto tan2_at = [&](double phi, double l) {
        glm::dvec3 m;
        double rad;
        const glm::dvec3 S = point(phi, l, m, rad);
        const glm::dvec3 hv = glm::normalize(glm::normalize(L - S) + glm::normalize(x - S));
        const glm::dvec3 mxh = glm::cross(m, hv);
        const double mh = glm::dot(m, hv);
        return glm::dot(mxh, mxh) / (mh * mh);
    };
    const ConeReflection s = cone_reflection_point(x, L, C, ax, r0, r1, h);
    double phi0 = 0.0, l0 = 0.5 * len;
    if (s.found) {
        const glm::dvec3 w = s.S - C;
        phi0 = std::atan2(glm::dot(w, e2), glm::dot(w, e1));
        l0 = (glm::dot(w, ax) + 0.5 * h) / cb;
    } else {
        // The perfect reflection point lies off the frustum (past a rim or out of the windows): the
        // lobe's peak on it is where tan^2(theta_h) is least. Along a generator that is the
        // shortest path's point (the unfolding) clamped to the rims; over the azimuths, the least
        // of 64 samples a window refined by golden section.
        auto along = [&](double phi) {
            const glm::dvec3 u = std::cos(phi) * e1 + std::sin(phi) * e2;
            const glm::dvec3 P = C - 0.5 * h * ax + r0 * u, e = (h * ax + (r1 - r0) * u) / len;
            const glm::dvec3 pl = L - P, pf = x - P;
            const double l = glm::dot(pl, e), f = glm::dot(pf, e);
            const double lp = glm::length(pl - l * e), fp = glm::length(pf - f * e);
            return std::clamp(l + (f - l) * (lp / (lp + fp)), 0.0, len);
        };
        auto cost = [&](double phi) { return tan2_at(phi, along(phi)); };
        double best = INFINITY;
        for (int w = 0; w < windows; ++w) {
            const int n = 64;
            const double step = (whi[w] - wlo[w]) / n;
            int at = 0;
            double c_at = INFINITY;
            for (int i = 0; i <= n; ++i) {
                const double c = cost(wlo[w] + i * step);
                if (c < c_at) c_at = c, at = i;
            }
            double a = wlo[w] + std::max(at - 1, 0) * step, b = wlo[w] + std::min(at + 1, n) * step;
            const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
            for (int it = 0; it < 60; ++it) {
                const double p = b - gr * (b - a), q = a + gr * (b - a);
                if (cost(p) < cost(q)) b = q;
                else a = p;
            }
            const double phi = 0.5 * (a + b), c = cost(phi);
            if (c < best) best = c, phi0 = phi, l0 = along(phi);
        }
    }
    glm::dvec3 m0;
    double rad0;
    const glm::dvec3 S0 = point(phi0, l0, m0, rad0);
    if (!(rad0 > 0.0)) return 0.0;
    // tan^2(theta_h) at (arc s = rad0 dphi, dl) from (phi0, l0): lobe_widths' form.
    auto tan2 = [&](double arc, double dl) { return tan2_at(phi0 + arc / rad0, l0 + dl); };
    const double inv = 1.0 / glm::length(L - S0) + 1.0 / glm::length(x - S0);
    const LobeWidths lobe = lobe_widths(o.roughness, cb / rad0, inv, s.found, tan2);
    const double ws = lobe.across, wl = lobe.along, tilt = lobe.tilt;
    const GaussLegendre& g = rule(nodes);
    double sum = 0.0;
    for (int w = 0; w < windows; ++w) {
        const double mid = 0.5 * (wlo[w] + whi[w]);
        const double p0 = mid + std::remainder(phi0 - mid, 2.0 * M_PI);  // phi0 nearest this window
        auto column = [&](double arc) {
            const double lc = l0 + tilt * arc;  // the column's peak
            return integrate_concentrated(
                [&](double dl) {
                    glm::dvec3 m;
                    double rad;
                    const glm::dvec3 S = point(p0 + arc / rad0, lc + dl, m, rad);
                    const double e = rough_integrand(o, S, m, L, I, x, N, me) * (rad / rad0);
                    return e > 0.0 && path_blocked(blockers, L, S, x) ? 0.0 : e;
                },
                -lc, len - lc, wl, g);
        };
        sum += integrate_concentrated(column, (wlo[w] - p0) * rad0, (whi[w] - p0) * rad0, ws, g);
    }
    return sum;
}

}  // namespace

namespace {

double point_source(const Object& o, glm::dvec3 L, double I, glm::dvec3 me, glm::dvec3 x, glm::dvec3 N, int nodes,
                    const RoughBlockers& blockers) {
    if (o.type == ObjectType::sphere) return sphere_irradiance(o, L, I, me, x, N, nodes, blockers);
    if (o.type == ObjectType::cylinder) return cylinder_irradiance(o, L, I, me, x, N, nodes, blockers);
    if (o.type == ObjectType::cone) return cone_irradiance(o, L, I, me, x, N, nodes, blockers);
    return flat_irradiance(o, L, I, me, x, N, nodes, blockers);
}

}  // namespace

double rough_irradiance(const Object& o, glm::dvec3 L, double I, glm::dvec3 x, glm::dvec3 N, int nodes,
                        RoughBlockers blockers, double rho, int light_nodes) {
    if (!(o.roughness > 0.0) || !(I > 0.0) || !(o.reflectance > 0.0)) return 0.0;
    if (!(rho > 0.0)) return point_source(o, L, I, glm::dvec3(0.0), x, N, nodes, blockers);
    // A light with a size: its sphere's surface, each patch dA a Lambertian emitter of radiance
    // Le = I/(pi rho^2) (intensity Le dA cos toward S), by Gauss-Legendre in cos(polar) and the
    // trapezoid in azimuth about the direction to the mirror: the hemisphere facing away from
    // the mirror still lights parts of a large one, so the whole sphere is taken.
    const glm::dvec3 toward = glm::normalize(o.center - L);
    glm::dvec3 e1, e2;
    basis(toward, e1, e2);
    // The two hemispheres apart (cos(polar) in [0, 1] and [-1, 0]): for a receiver's path near
    // the axis the emitters' horizon, where their cosine has its kink, lies near the equator.
    const GaussLegendre& g = rule(light_nodes);
    const int n_az = 2 * light_nodes;
    const double Le = I / (M_PI * rho * rho);
    double sum = 0.0;
    for (double half : {0.5, -0.5})
        for (size_t a = 0; a < g.nodes.size(); ++a) {
            const double ct = half * (1.0 + g.nodes[a]), st = std::sqrt(std::max(0.0, 1.0 - ct * ct));
            for (int b = 0; b < n_az; ++b) {
                const double phi = 2.0 * M_PI * (b + 0.5) / n_az;
                const glm::dvec3 m = ct * toward + st * (std::cos(phi) * e1 + std::sin(phi) * e2);
                const double dA = rho * rho * 0.5 * g.weights[a] * 2.0 * M_PI / n_az;
                sum += point_source(o, L + rho * m, Le * dA, -m, x, N, nodes, blockers);
            }
        }
    return sum;
}

}  // namespace srefl::ref
