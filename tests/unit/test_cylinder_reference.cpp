// The cylinder's exact reflection (docs/physics.md "Cylinder") checked by routes that do not share
// its derivation: the reflection point by tracing the ray L -> S forward (law of reflection on the
// surface normal), and the irradiance formula by a finite-difference Jacobian of the traced ray
// map, E = R I |d omega / dA| (rays from L through a small patch of directions, reflected off the
// cylinder, intersected with the receiver's plane; the area ratio by central differences).
#include "reference/cylinder.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using glm::dvec3;
using srefl::ref::cylinder_irradiance_receiver;
using srefl::ref::cylinder_reflection_point;

struct Cylinder {
    dvec3 C, a;
    double r, h;
};

// The ray L + t d against the infinite cylinder's outer surface (its own quadratic, written here
// independently of the photon tracer's): the reflected ray's receiver-plane hit X, or false.
bool trace(const Cylinder& cy, dvec3 L, dvec3 d, dvec3 F, dvec3 N, dvec3& X) {
    const dvec3 oc = L - cy.C;
    const dvec3 op = oc - glm::dot(oc, cy.a) * cy.a, dp = d - glm::dot(d, cy.a) * cy.a;
    const double A = glm::dot(dp, dp), B = 2.0 * glm::dot(op, dp), c = glm::dot(op, op) - cy.r * cy.r;
    const double disc = B * B - 4.0 * A * c;
    if (disc < 0.0 || A == 0.0) return false;
    const double q = -0.5 * (B + std::copysign(std::sqrt(disc), B));
    const double t = std::min(q / A, c / q);  // the near root, both of one sign outside
    if (!(t > 0.0)) return false;
    const dvec3 S = L + t * d;
    dvec3 m = S - cy.C;
    m -= glm::dot(m, cy.a) * cy.a;
    m = glm::normalize(m);
    const dvec3 out = d - 2.0 * glm::dot(d, m) * m;
    const double along = glm::dot(F - S, N) / glm::dot(out, N);
    X = S + along * out;
    return true;
}

dvec3 unit(std::mt19937_64& g) {
    std::normal_distribution<double> n;
    return glm::normalize(dvec3(n(g), n(g), n(g)));
}

// A random configuration built from its reflection point, so that grazing incidence is sampled
// on purpose: S on the surface, the incidence direction at a chosen in-plane cosine, L and F
// along the incoming and reflected rays, and a receiver normal facing S.
struct Config {
    Cylinder cy;
    dvec3 L, F, N, S;
};

Config random_config(std::mt19937_64& g, int kind) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    Config k;
    const dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, glm::normalize(dvec3(1, 2, -0.7))};
    k.cy.a = kind < 3 ? axes[kind] : unit(g);
    k.cy.C = dvec3(4 * u(g) - 2, 1 + 3 * u(g), 4 * u(g) - 2);
    k.cy.r = 0.05 + 2 * u(g);
    k.cy.h = 1e3;  // the height only gates; it is tested elsewhere
    const dvec3 e1 = glm::normalize(glm::cross(k.cy.a, std::abs(k.cy.a.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
    const dvec3 e2 = glm::cross(k.cy.a, e1);
    const double th = 2 * M_PI * u(g);
    const dvec3 m = std::cos(th) * e1 + std::sin(th) * e2;
    k.S = k.cy.C + k.cy.r * m + (2 * u(g) - 1) * k.cy.a;
    // In-plane incidence cosine from 0.02 to 1 (a third of the draws below 0.2), any axial slope.
    const double c = u(g) < 0.33 ? 0.02 + 0.18 * u(g) : 0.02 + 0.98 * u(g);
    const dvec3 tangent = glm::cross(k.cy.a, m);
    const dvec3 in_plane = c * m + std::sqrt(1 - c * c) * (u(g) < 0.5 ? 1.0 : -1.0) * tangent;  // from S to L
    const double slope = 2.0 * (2 * u(g) - 1);
    const dvec3 to_L = glm::normalize(in_plane + slope * k.cy.a);
    const dvec3 to_F = glm::normalize(2.0 * c * m - in_plane + slope * -1.0 * k.cy.a) ;  // mirrored
    k.L = k.S + (0.1 + 5 * u(g)) * to_L;
    k.F = k.S + (0.1 + 20 * u(g)) * to_F;
    do k.N = unit(g);
    while (glm::dot(k.N, k.S - k.F) < 0.05 * glm::length(k.S - k.F));
    return k;
}

TEST(CylinderReference, ReflectionPointTracesBackToF) {
    std::mt19937_64 g(7);
    double worst = 0.0;
    for (int i = 0; i < 2000; ++i) {
        const Config k = random_config(g, i % 4);
        const auto res = cylinder_reflection_point(k.F, k.L, k.cy.C, k.cy.a, k.cy.r, k.cy.h);
        ASSERT_TRUE(res.found) << i;
        worst = std::max(worst, glm::length(res.S - k.S) / k.cy.r);
    }
    std::printf("    reflection point: max |S - S_true| / r = %.3g over 2000 configurations\n", worst);
    EXPECT_LT(worst, 1e-9);  // the Illinois root to ~1e-15 in angle, amplified near grazing
}

TEST(CylinderReference, IrradianceMatchesFiniteDifferenceJacobian) {
    std::mt19937_64 g(11);
    double worst = 0.0, min_cos = 1.0;
    int n = 0;
    for (int i = 0; i < 3000; ++i) {
        const Config k = random_config(g, i % 4);
        const auto res = cylinder_reflection_point(k.F, k.L, k.cy.C, k.cy.a, k.cy.r, k.cy.h);
        ASSERT_TRUE(res.found);
        const double E = cylinder_irradiance_receiver(k.F, k.N, k.L, 1.0, k.cy.C, k.cy.a, k.cy.r, k.cy.h, 1.0);
        // Directions d(u, v) = normalize(d0 + u e1 + v e2): d omega = du dv at (0, 0).
        const dvec3 d0 = glm::normalize(res.S - k.L);
        const dvec3 e1 = glm::normalize(glm::cross(d0, std::abs(d0.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
        const dvec3 e2 = glm::cross(d0, e1);
        // Step: the map bends on the angular scale r cos / s (the beam's footprint against the
        // surface's curvature), so the step is a fraction of it: central differences err by
        // O((eps s/(r cos))^2) (measured: 100x smaller per decade of eps, 4e-6 at 1e-5), and
        // Richardson's combination of two steps O(eps^4); rounding adds ~1e-16/eps. Measured max
        // deviation: 1.6e-4 at 1e-3, 8.3e-8 at 1e-4, 5.9e-7 at 3e-5 (rounding): 1e-4 is the floor.
        const double eps = 1e-4 * std::min(1.0, k.cy.r * res.cos_perp / res.s_perp);
        // Central differences at eps and eps/2, Richardson-combined: O(eps^4).
        auto derivative = [&](dvec3 e, double step, bool& ok) {
            dvec3 plus, minus;
            ok = ok && trace(k.cy, k.L, glm::normalize(d0 + step * e), k.F, k.N, plus);
            ok = ok && trace(k.cy, k.L, glm::normalize(d0 - step * e), k.F, k.N, minus);
            return (plus - minus) / (2 * step);
        };
        bool ok = true;
        const dvec3 du = (4.0 * derivative(e1, 0.5 * eps, ok) - derivative(e1, eps, ok)) / 3.0;
        const dvec3 dv = (4.0 * derivative(e2, 0.5 * eps, ok) - derivative(e2, eps, ok)) / 3.0;
        ASSERT_TRUE(ok) << i;
        const double dA = std::abs(glm::dot(glm::cross(du, dv), k.N));
        const double E_jac = 1.0 / dA;  // R I d omega / dA with R = I = 1
        const double dev = std::abs(E - E_jac) / E_jac;
        worst = std::max(worst, dev);
        min_cos = std::min(min_cos, res.cos_perp);
        ++n;
    }
    std::printf("    Jacobian: max relative deviation %.3g over %d configurations (in-plane cos down to %.3f)\n", worst, n,
                min_cos);
    EXPECT_LT(min_cos, 0.025);
    EXPECT_LT(worst, 1e-6);
}

TEST(CylinderReference, HeightGatesAndFlatLimit) {
    const dvec3 C{0, 2, 0}, a{1, 0, 0}, L{0, 1, 0};
    // The reflection point of F = (3, 0, 0): S_a = 0 + 3 s/(s + t) must lie within h/2.
    const auto res = cylinder_reflection_point({3, 0, 0.2}, L, C, a, 0.5, 10.0);
    ASSERT_TRUE(res.found);
    const double Sa = res.S.x;
    EXPECT_GT(cylinder_irradiance_receiver({3, 0, 0.2}, {0, 1, 0}, L, 1, C, a, 0.5, 2.0 * Sa + 1e-9, 1), 0.0);
    EXPECT_EQ(cylinder_irradiance_receiver({3, 0, 0.2}, {0, 1, 0}, L, 1, C, a, 0.5, 2.0 * Sa - 1e-9, 1), 0.0);
    // r -> infinity: the flat mirror R I cos/(s + t)^2 (docs/physics.md); a huge cylinder whose
    // lowest line is at y = 2, light straight below: the virtual light at y = 3.
    const double R = 1e7;
    const dvec3 Cb{0, 2 + R, 0};
    const dvec3 F{0.3, 0, 0.2};
    const double E = cylinder_irradiance_receiver(F, {0, 1, 0}, L, 1, Cb, a, R, 10.0, 1);
    const dvec3 Lv{0, 3, 0};
    const double flat = (Lv.y - F.y) / std::pow(glm::length(Lv - F), 3);
    EXPECT_NEAR(E / flat, 1.0, 1e-5);
}

}  // namespace
