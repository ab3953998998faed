#include "reference/sized_light_exact.hpp"
#include "constants.hpp"

#include "reference/fresnel.hpp"
#include "reference/occlusion.hpp"
#include "reference/polygon.hpp"

#include "reference/circle.hpp"
#include "reference/cylinder.hpp"
#include "reference/quadrature.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <array>
#include <cmath>

namespace srefl::ref {
namespace {

// Two unit vectors completing unit a to an orthonormal frame.
void frame(glm::dvec3 a, glm::dvec3& e1, glm::dvec3& e2) {
    const glm::dvec3 helper = std::abs(a.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    e1 = glm::normalize(glm::cross(a, helper));
    e2 = glm::cross(a, e1);
}

// x - sin x without cancellation for small x (series below 0.1: 6 terms, relative 1e-17).
double x_minus_sin(double x) {
    if (std::abs(x) >= 0.1) return x - std::sin(x);
    const double x2 = x * x;
    double term = x * x2 / 6.0, sum = 0.0;
    for (int k = 1; k <= 6; ++k) {
        sum += term;
        term *= -x2 / ((2.0 * k + 2.0) * (2.0 * k + 3.0));
    }
    return sum;
}

// Integral of (A cos d + B sin d) sin d over [0, x]: A sin^2(x)/2 + B (2x - sin 2x)/4.
double fan_antiderivative(double A, double B, double x) {
    const double s = std::sin(x);
    return 0.5 * A * s * s + 0.25 * B * x_minus_sin(2.0 * x);
}

// Integral of max(A cos d + B sin d, 0) sin d over [lo, hi], hi - lo < pi/2 (at most one sign change).
double fan_integral(double A, double B, double lo, double hi) {
    const double flo = A * std::cos(lo) + B * std::sin(lo), fhi = A * std::cos(hi) + B * std::sin(hi);
    if (flo <= 0.0 && fhi <= 0.0) return 0.0;
    if (flo < 0.0 || fhi < 0.0) {
        double z = std::atan(-A / B);  // A cos z + B sin z = 0, moved into [lo, hi]
        while (z < lo) z += kPi;
        while (z > hi) z -= kPi;
        z = std::clamp(z, lo, hi);
        if (flo < 0.0) lo = z;
        else hi = z;
    }
    return fan_antiderivative(A, B, hi) - fan_antiderivative(A, B, lo);
}

// E per unit intensity from a light at x by the disc, and the reflection point (where F -> x'
// crosses the plane).
double disc_G(glm::dvec3 F, glm::dvec3 N, glm::dvec3 x, glm::dvec3 P, glm::dvec3 n, double r, double R,
              glm::dvec3& S) {
    const glm::dvec3 xv = mirror_virtual_light(x, P, n);
    const double a = glm::dot(x - P, n), b = glm::dot(F - P, n);
    S = F + (a * b > 0.0 ? b / (a + b) : 0.0) * (xv - F);
    return circle_irradiance_exact_at(F, N, x, 1.0, P, n, r, R);
}

// Route (b)'s tensor rule over the light sphere about the axis from L to S0 (the reflection point
// of the light's center) for a point formula G(x, S&). The points of the sphere seen from S0 are
// u = cos(theta) > u0 = rho/|S0 - L|: max(cos_e, 0) has its kink there (moving only to second
// order as S_x moves with x), so each side of u0 gets its own n_polar Gauss-Legendre nodes.
template <class PointFormula>
double surface_integral(glm::dvec3 L, double I, double rho, glm::dvec3 S0, int n_polar, int n_azimuth,
                        PointFormula G) {
    const glm::dvec3 toward = S0 - L;
    const double d0 = glm::length(toward);
    const glm::dvec3 axis = toward / d0;
    const double u0 = std::min(rho / d0, 1.0);
    glm::dvec3 e1, e2;
    frame(axis, e1, e2);
    const GaussLegendre g = gauss_legendre(n_polar);
    double sum = 0.0;
    for (int side = 0; side < 2; ++side) {
        const double lo = side == 0 ? u0 : -1.0, hi = side == 0 ? 1.0 : u0;
        for (int i = 0; i < n_polar; ++i) {
            const double u = 0.5 * (lo + hi) + 0.5 * (hi - lo) * g.nodes[i];
            const double sin_t = std::sqrt(std::max(0.0, 1.0 - u * u));
            double ring = 0.0;
            for (int k = 0; k < n_azimuth; ++k) {
                const double phi = 2.0 * kPi * (k + 0.5) / n_azimuth;
                const glm::dvec3 m = u * axis + sin_t * (std::cos(phi) * e1 + std::sin(phi) * e2);
                const glm::dvec3 x = L + rho * m;
                glm::dvec3 S;
                const double e = G(x, S);
                if (!(e > 0.0)) continue;
                const glm::dvec3 out = S - x;
                const double cos_e = glm::dot(m, out) / glm::length(out);
                if (cos_e > 0.0) ring += cos_e * e;
            }
            sum += 0.5 * (hi - lo) * g.weights[i] * ring * (2.0 * kPi / n_azimuth);
        }
    }
    // Le dA = I/(pi rho^2) rho^2 du dphi.
    return I / kPi * sum;
}

}  // namespace

namespace {

// The aperture of a disc for the cone route: the chord of the line x0 + t uh (relative to P, in the
// plane) and the trace bounds' tests (q: Q0 - P in the plane; reach: the bound on the trace).
struct DiscAperture {
    double r;
    bool chord(glm::dvec3 x0, glm::dvec3 uh, glm::dvec3& y0, glm::dvec3& y1) const {
        const glm::dvec3 c = x0 - glm::dot(x0, uh) * uh;  // the line's point nearest P
        const double c2 = glm::dot(c, c);
        if (c2 >= r * r) return false;
        const double half = std::sqrt(r * r - c2);
        y0 = c - half * uh, y1 = c + half * uh;
        return true;
    }
    bool wholly_outside(glm::dvec3 q, double reach) const { return glm::length(q) - reach >= r; }
    bool wholly_inside(glm::dvec3 q, double reach) const { return glm::length(q) + reach <= r; }
};

// A convex polygon (vertices relative to P, in order, either winding): the chord by clipping the
// line against every edge's inner half-plane (Cyrus-Beck).
struct PolygonAperture {
    glm::dvec3 n;
    std::array<glm::dvec3, 16> v;  // V_i - P
    int count;
    double orientation;  // +1 or -1: makes edge_distance positive inside
    glm::dvec3 inward(int i) const {
        const glm::dvec3 e = v[(i + 1) % count] - v[i];
        return orientation * glm::normalize(glm::cross(n, e));
    }
    bool chord(glm::dvec3 x0, glm::dvec3 uh, glm::dvec3& y0, glm::dvec3& y1) const {
        double lo = -1e300, hi = 1e300;
        for (int i = 0; i < count; ++i) {
            const glm::dvec3 m = inward(i);
            const double d = glm::dot(m, x0 - v[i]), slope = glm::dot(m, uh);  // d + t slope >= 0
            if (slope == 0.0) {
                if (d < 0.0) return false;
            } else if (slope > 0.0) {
                lo = std::max(lo, -d / slope);
            } else {
                hi = std::min(hi, -d / slope);
            }
        }
        if (!(hi > lo)) return false;
        y0 = x0 + lo * uh, y1 = x0 + hi * uh;
        return true;
    }
    double min_distance(glm::dvec3 q) const {
        double m = 1e300;
        for (int i = 0; i < count; ++i) m = std::min(m, glm::dot(inward(i), q - v[i]));
        return m;
    }
    bool wholly_outside(glm::dvec3 q, double reach) const { return min_distance(q) <= -reach; }
    bool wholly_inside(glm::dvec3 q, double reach) const { return min_distance(q) >= reach; }
};

template <class Aperture>
double sized_cone(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 P, glm::dvec3 n,
                  const Aperture& aperture, double R, double tol) {
    const double a = glm::dot(L - P, n), b = glm::dot(F - P, n);
    if (a * b <= 0.0 || L.y <= 0.0) return 0.0;
    const glm::dvec3 v = mirror_virtual_light(L, P, n) - F;
    const double D = glm::length(v);
    const glm::dvec3 axis = v / D;
    const double sin_b = rho / D, cos_b = std::sqrt(1.0 - sin_b * sin_b), beta = std::asin(sin_b);
    const double A = glm::dot(N, axis);

    // The fast paths: bound the trace by circles about Q0, the axis' crossing.
    const double s0 = D * b / (a + b);
    glm::dvec3 q0 = (F - P) + s0 * axis;  // Q0 - P
    q0 -= glm::dot(q0, n) * n;
    const double cos_g = std::abs(glm::dot(axis, n)), sin_g = std::sqrt(std::max(0.0, 1.0 - cos_g * cos_g));
    const double cos_gb = cos_g * cos_b - sin_g * sin_b;
    if (cos_gb > 0.0) {
        const double reach = s0 * sin_b / cos_gb;
        if (aperture.wholly_outside(q0, reach)) return 0.0;
        if (aperture.wholly_inside(q0, reach) && A >= sin_b) return R * I * A / (D * D);
    }

    glm::dvec3 e1, e2;
    frame(axis, e1, e2);
    const glm::dvec3 FP = F - P;
    auto azimuth = [&](double phi) {
        const glm::dvec3 e = std::cos(phi) * e1 + std::sin(phi) * e2;
        const glm::dvec3 m = glm::cross(axis, e);  // the fan's plane normal (unit)
        const glm::dvec3 u = glm::cross(n, m);     // its line on the mirror's plane
        const double u2 = glm::dot(u, u);
        if (u2 < 1e-30) return 0.0;  // the fan parallel to the mirror never crosses it
        const glm::dvec3 x0 = glm::dot(m, FP) * glm::cross(u, n) / u2;  // a point of the line, relative to P
        glm::dvec3 y0, y1;
        if (!aperture.chord(x0, u / std::sqrt(u2), y0, y1)) return 0.0;
        const glm::dvec3 w0 = y0 - FP, w1 = y1 - FP;  // F -> chord ends
        const double d0 = std::atan2(glm::dot(w0, e), glm::dot(w0, axis));
        const double d1 = std::atan2(glm::dot(w1, e), glm::dot(w1, axis));
        const double lo = std::max(std::min(d0, d1), 0.0), hi = std::min(std::max(d0, d1), beta);
        return hi > lo ? fan_integral(A, glm::dot(N, e), lo, hi) : 0.0;
    };
    const double full = kPi * sin_b * sin_b;
    const double integral = adaptive_simpson(azimuth, 0.0, 2.0 * kPi, tol * full);
    return R * I / (kPi * rho * rho) * integral;
}

}  // namespace

double circle_irradiance_sized_cone(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 P,
                                    glm::dvec3 n, double r, double R, double tol) {
    if (!(rho > 0.0)) return circle_irradiance_exact_at(F, N, L, I, P, n, r, R);
    if (std::abs(glm::dot(L - P, n)) < rho) return circle_irradiance_sized_surface(F, N, L, I, rho, P, n, r, R, 100, 200);
    return sized_cone(F, N, L, I, rho, P, n, DiscAperture{r}, R, tol);
}

double polygon_irradiance_sized_cone(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho, glm::dvec3 P,
                                     glm::dvec3 n, const std::array<glm::dvec3, 16>& V, int count, double R,
                                     double tol) {
    PolygonAperture ap{n, {}, count, 1.0};
    for (int i = 0; i < count; ++i) ap.v[i] = V[i] - P;
    glm::dvec3 area(0.0);
    for (int i = 0; i < count; ++i) area += glm::cross(ap.v[i], ap.v[(i + 1) % count]);
    ap.orientation = glm::dot(area, n) > 0.0 ? 1.0 : -1.0;
    return sized_cone(F, N, L, I, rho, P, n, ap, R, tol);
}

double circle_irradiance_sized_surface(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                                       glm::dvec3 P, glm::dvec3 n, double r, double R, int n_polar,
                                       int n_azimuth) {
    if (!(rho > 0.0)) return circle_irradiance_exact_at(F, N, L, I, P, n, r, R);
    glm::dvec3 S0;  // where F -> L' crosses the plane (inside the disc or not)
    disc_G(F, N, L, P, n, r, R, S0);
    if (!(glm::length(S0 - L) > rho)) S0 = P;
    return surface_integral(L, I, rho, S0, n_polar, n_azimuth,
                            [&](glm::dvec3 x, glm::dvec3& S) { return disc_G(F, N, x, P, n, r, R, S); });
}

double sphere_irradiance_sized_surface(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                                       glm::dvec3 C, double r, double R, int n_polar, int n_azimuth) {
    if (!(rho > 0.0)) return sphere_irradiance_exact_at(F, N, L, I, C, r, R);
    const SphereReflection s0 = sphere_reflection_point(F, L, C, r);
    return surface_integral(L, I, rho, s0.found ? s0.S : C, n_polar, n_azimuth, [&](glm::dvec3 x, glm::dvec3& S) {
        const SphereReflection res = sphere_reflection_point(F, x, C, r);
        S = res.S;
        return res.found ? sphere_irradiance_exact_at(F, N, x, 1.0, C, r, R) : 0.0;
    });
}

double cylinder_irradiance_sized_surface(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                                         glm::dvec3 C, glm::dvec3 axis, double r, double h, double R, int n_polar,
                                         int n_azimuth) {
    if (!(rho > 0.0)) return cylinder_irradiance_exact_at(F, N, L, I, C, axis, r, h, R);
    // The infinite cylinder's reflection point (s_perp > 0 where the cross-section has one): the
    // rule's axis only, so one off the finite surface (in the rims' penumbra) serves as well.
    const CylinderReflection s0 = cylinder_reflection_point(F, L, C, axis, r, HUGE_VAL);
    return surface_integral(L, I, rho, s0.s_perp > 0.0 ? s0.S : C, n_polar, n_azimuth,
                            [&](glm::dvec3 x, glm::dvec3& S) {
                                const CylinderReflection res = cylinder_reflection_point(F, x, C, axis, r, h);
                                S = res.S;
                                return res.found ? cylinder_irradiance_exact_at(F, N, x, 1.0, C, axis, r, h, R) : 0.0;
                            });
}

double object_irradiance_sized_fresnel(const Object& o, glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                                       int n_polar, int n_azimuth) {
    // The point formula of a light at x with its Fresnel factor there, and S_x for the rule's cos_e.
    const auto G = [&](glm::dvec3 x, glm::dvec3& S) {
        const ReflectionPoint s = object_reflection_point(F, x, o);
        S = s.S;
        if (!s.found) return 0.0;
        double e = 0.0;
        if (o.type == ObjectType::circle) e = circle_irradiance_exact_at(F, N, x, 1.0, o.center, o.normal, o.radius, o.reflectance);
        else if (o.type == ObjectType::polygon)
            e = polygon_irradiance_exact_at(F, N, x, 1.0, o.center, o.normal, polygon_vertices(o.vertices),
                                            int(o.vertices.size()), o.reflectance);
        else if (o.type == ObjectType::sphere) e = sphere_irradiance_exact_at(F, N, x, 1.0, o.center, o.radius, o.reflectance);
        else e = cylinder_irradiance_exact_at(F, N, x, 1.0, o.center, o.axis, o.radius, o.height, o.reflectance);
        return e > 0.0 ? e * object_fresnel(o, x, F) : 0.0;
    };
    glm::dvec3 S0;
    if (o.type == ObjectType::cylinder) {
        const CylinderReflection s0 = cylinder_reflection_point(F, L, o.center, o.axis, o.radius, HUGE_VAL);
        S0 = s0.s_perp > 0.0 ? s0.S : o.center;
    } else {
        const ReflectionPoint s0 = o.type == ObjectType::sphere ? object_reflection_point(F, L, o)
                                                                : mirror_reflection_point(F, L, o.center, o.normal);
        S0 = s0.found ? s0.S : o.center;
    }
    if (!(glm::length(S0 - L) > rho)) S0 = o.center;
    return surface_integral(L, I, rho, S0, n_polar, n_azimuth, G);
}

}  // namespace srefl::ref
