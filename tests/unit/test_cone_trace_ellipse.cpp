// ref::cone_trace_ellipse against a brute-force trace: the cone's boundary rays F + t omega,
// omega at the half-angle beta from the axis F -> S, crossed with the plane one by one. Every
// crossing must lie on the returned ellipse, every point of the ellipse on the cone, and the
// support h(u) = sqrt((u.major)^2 + (u.minor)^2) must be the crossings' extent along u.
// Tolerances: the closed form and the crossings are both a few double operations on lengths
// ~1, so their agreement is ~1e-14; 1e-9 leaves room for nearly grazing cones (v_n^2 - rho^2
// small divides the axes) while an O(beta^2) mistake (the trace's shift, ~1e-3 here) fails.
#include "reference/cone_trace_ellipse.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <random>

namespace {

using glm::dvec3;
using srefl::ref::cone_trace_ellipse;
using srefl::ref::ConeTraceEllipse;

dvec3 any_perpendicular(dvec3 w) {
    return glm::normalize(glm::cross(w, std::abs(w.x) < 0.9 ? dvec3(1, 0, 0) : dvec3(0, 1, 0)));
}

struct Config {
    dvec3 F, S, P, n;
    double rho;
};

// Random apex below a random plane, sphere above it and clear of it.
Config random_config(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), far(0.05, 3.0), frac(0.001, 0.95);
    for (;;) {
        Config c;
        c.n = glm::normalize(dvec3(0.6 * u(rng), -1.0, 0.6 * u(rng)));
        c.P = dvec3(u(rng), 2.0 + 0.3 * u(rng), u(rng));
        const dvec3 t1 = any_perpendicular(c.n), t2 = glm::cross(c.n, t1);
        c.F = c.P + 2.0 * u(rng) * t1 + 2.0 * u(rng) * t2 + far(rng) * c.n;   // n side
        const double above = far(rng);
        c.S = c.P + 1.5 * u(rng) * t1 + 1.5 * u(rng) * t2 - above * c.n;      // the other side
        c.rho = frac(rng) * above;  // clear of the plane
        // Keep cones that close well before the horizon (the crossing stays finite for the test).
        const dvec3 v = c.S - c.F;
        const double vn = std::abs(glm::dot(v, c.n));
        if ((vn - c.rho) / glm::length(v) > 0.05) return c;
    }
}

TEST(ConeTraceEllipse, BoundaryRaysCrossOnTheEllipse) {
    std::mt19937 rng(7);
    for (int k = 0; k < 500; ++k) {
        const Config c = random_config(rng);
        const ConeTraceEllipse e = cone_trace_ellipse(c.F, c.S, c.rho, c.P, c.n);
        const double A = glm::length(e.major), B = glm::length(e.minor);
        ASSERT_GT(A, 0.0);
        ASSERT_GT(B, 0.0);
        EXPECT_GE(A, B * (1.0 - 1e-12));
        EXPECT_NEAR(glm::dot(e.center - c.P, c.n), 0.0, 1e-12);
        EXPECT_NEAR(glm::dot(e.major, c.n), 0.0, 1e-12 * A);
        EXPECT_NEAR(glm::dot(e.minor, c.n), 0.0, 1e-12 * B);
        EXPECT_NEAR(glm::dot(e.major, e.minor), 0.0, 1e-12 * A * B);
        const dvec3 w = glm::normalize(c.S - c.F);
        const double sin_b = c.rho / glm::length(c.S - c.F), cos_b = std::sqrt(1.0 - sin_b * sin_b);
        const dvec3 p1 = any_perpendicular(w), p2 = glm::cross(w, p1);
        // Three directions u for the support: the axes and a diagonal.
        const dvec3 us[3] = {e.major / A, e.minor / B, glm::normalize(e.major / A + 0.7 * e.minor / B)};
        double extent[3] = {-1e300, -1e300, -1e300};
        const int n_rays = 10000;
        for (int i = 0; i < n_rays; ++i) {
            const double phi = 2.0 * M_PI * i / n_rays;
            const dvec3 omega = cos_b * w + sin_b * (std::cos(phi) * p1 + std::sin(phi) * p2);
            const double t = glm::dot(c.P - c.F, c.n) / glm::dot(omega, c.n);
            ASSERT_GT(t, 0.0);
            const dvec3 X = c.F + t * omega - e.center;
            const double x = glm::dot(X, e.major) / (A * A), y = glm::dot(X, e.minor) / (B * B);
            if (i % 10 == 0) {
                EXPECT_NEAR(x * x + y * y, 1.0, 1e-9) << "config " << k << " ray " << i;
            }
            for (int j = 0; j < 3; ++j) extent[j] = std::max(extent[j], glm::dot(X, us[j]));
        }
        for (int j = 0; j < 3; ++j) {
            const double h = std::hypot(glm::dot(us[j], e.major), glm::dot(us[j], e.minor));
            // 10000 rays (unevenly spread on the ellipse by the perspective, up to ~10x here): the sampled
            // extent falls short of the support by ~h (10 pi/10000)^2/2 ~ 5e-6 h.
            EXPECT_LE(extent[j], h * (1.0 + 1e-12)) << "config " << k;
            EXPECT_GE(extent[j], h * (1.0 - 2e-5)) << "config " << k;
        }
        // And back: the ellipse's points lie on the cone (angle beta from the axis).
        for (int i = 0; i < 64; ++i) {
            const double th = 2.0 * M_PI * i / 64;
            const dvec3 X = e.center + std::cos(th) * e.major + std::sin(th) * e.minor;
            EXPECT_NEAR(glm::dot(glm::normalize(X - c.F), w), cos_b, 1e-11) << "config " << k;
        }
    }
}

TEST(ConeTraceEllipse, ZeroRadiusIsTheAxisCrossing) {
    const dvec3 F(0.3, 0.0, -0.2), S(0.5, 3.0, 0.4), P(0, 2, 0), n = glm::normalize(dvec3(0.3, -1.0, 0.2));
    const ConeTraceEllipse e = cone_trace_ellipse(F, S, 0.0, P, n);
    const double s = glm::dot(P - F, n) / glm::dot(S - F, n);
    const dvec3 Q0 = F + s * (S - F);
    EXPECT_NEAR(glm::length(e.center - Q0), 0.0, 1e-15);
    EXPECT_EQ(glm::length(e.major), 0.0);
    EXPECT_EQ(glm::length(e.minor), 0.0);
}

TEST(ConeTraceEllipse, VerticalAxisIsACircleAboutTheCrossing) {
    // Axis along n: A = B = |b| tan(beta), centred on Q0 (no tilt, no shift).
    const dvec3 F(0.2, 0.0, 0.1), P(0, 2, 0), n(0, -1, 0), S(0.2, 3.0, 0.1);
    const double rho = 0.3;
    const ConeTraceEllipse e = cone_trace_ellipse(F, S, rho, P, n);
    const double tan_b = rho / std::sqrt(9.0 - rho * rho);
    EXPECT_NEAR(glm::length(e.major), 2.0 * tan_b, 1e-15);
    EXPECT_NEAR(glm::length(e.minor), 2.0 * tan_b, 1e-15);
    EXPECT_NEAR(glm::length(e.center - dvec3(0.2, 2.0, 0.1)), 0.0, 1e-15);
}

}  // namespace
