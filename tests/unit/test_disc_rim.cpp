// The two pieces of the disc's sized closed form (sized_light.hpp) against independent routes:
//   ref::disc_rim_fraction (the weighted lens) against a slice quadrature: for each x across the
//   circle the weight's integral over the chord's y-interval (the circle's and the disc's
//   intersection) is exact, so only x is left to a midpoint rule (error ~N^-1.5: 4e4 slices,
//   < 1e-7 of the fraction);
//   ref::disc_rim_gnomonic against the rim's image itself: rim points projected one by one into the
//   chart, the curvature from three of them (the circumcircle of phi = -e, 0, e: error O(e^2)).
#include "reference/sized_light.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using glm::dvec3;
using srefl::ref::disc_rim_fraction;
using srefl::ref::disc_rim_gnomonic;

double slices(double t, double h, double rc, double slope, double curv, int n = 40000) {
    const double d = rc - t;
    double num = 0.0, den = 0.0;
    for (int i = 0; i < n; ++i) {
        const double x = -h + 2.0 * h * (i + 0.5) / n;
        const double yc = std::sqrt(std::max(0.0, h * h - x * x));
        const double base = 1.0 + slope * x - curv * x * x;
        den += 2.0 * yc * base - curv * (2.0 / 3.0) * yc * yc * yc;
        const double e2 = rc * rc - (x - d) * (x - d);
        if (e2 <= 0.0) continue;
        const double y = std::min(yc, std::sqrt(e2));
        num += 2.0 * y * base - curv * (2.0 / 3.0) * y * y * y;
    }
    return num / den;
}

TEST(DiscRimFraction, MatchesTheSliceQuadrature) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0), lg(-2.0, 3.0);
    double worst = 0.0, worst_sliver = 0.0;
    for (int k = 0; k < 400; ++k) {
        const double h = 1.0;
        // Disc radii from 0.01 h (wholly inside the circle) to 1000 h (a nearly straight rim).
        const double rc = std::pow(10.0, lg(rng)), t = 1.05 * u(rng);
        // Weights that stay positive over the circle (the closed form clamps, the quadrature not).
        const double slope = 0.5 * u(rng), curv = 0.3 * std::abs(u(rng));
        if (2.0 * rc - t < 0.0) continue;  // the disc would not reach the circle's center's side
        const double want = slices(t, h, rc, slope, curv), got = disc_rim_fraction(t, h, rc, slope, curv);
        (rc > 30.0 * h ? worst_sliver : worst) = std::max(rc > 30.0 * h ? worst_sliver : worst, std::abs(got - want));
    }
    std::printf("disc_rim_fraction vs slices: max |error| %.1e (rc <= 30 h), %.1e (past: the sliver's moment)\n",
                worst, worst_sliver);
    // The lens is exact: only the quadrature's 1e-7. Past rc = 30 h the sliver's polar moment is
    // A2 (x1^2 + y^2/5), off by O(h/rc) of a term <= curv h^2 A2/(pi h^2) ~ 2e-3: < 1e-5.
    EXPECT_LT(worst, 1e-6);
    EXPECT_LT(worst_sliver, 1e-5);
}

TEST(DiscRimFraction, FastPathsAndTheUnweightedLens) {
    EXPECT_EQ(disc_rim_fraction(1.0, 1.0, 5.0, 0.3, 0.1), 1.0);
    EXPECT_EQ(disc_rim_fraction(-1.0, 1.0, 5.0, 0.3, 0.1), 0.0);
    // No weight: the lens's area fraction, as disc_overlap_fraction at d = rc - t.
    for (double t : {-0.7, -0.2, 0.0, 0.4, 0.9})
        for (double rc : {0.3, 1.0, 4.0, 100.0})
            EXPECT_NEAR(disc_rim_fraction(t, 1.0, rc, 0.0, 0.0), srefl::ref::disc_overlap_fraction(rc - t, 1.0, rc), 1e-12)
                << t << " " << rc;
    // A straight rim through the center: half, whatever the radial term; the slope moves it by
    // the half-disc's first moment (2/3) h^3 over pi h^2.
    EXPECT_NEAR(disc_rim_fraction(0.0, 1.0, 1e9, 0.0, 0.3), 0.5, 1e-6);
    EXPECT_NEAR(disc_rim_fraction(0.0, 1.0, 1e9, 0.3, 0.0), 0.5 + 0.3 * (2.0 / 3.0) / M_PI, 1e-6);
}

TEST(DiscRimGnomonic, IsTheRimsImageInTheChart) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 300; ++k) {
        const dvec3 n = glm::normalize(dvec3(0.5 * u(rng), -1.0, 0.5 * u(rng)));
        const dvec3 P(0.3 * u(rng), 2.0, 0.3 * u(rng));
        const double r = 0.3 + 0.7 * std::abs(u(rng));
        const dvec3 F(2.0 * u(rng), 0.0, 2.0 * u(rng));
        const dvec3 w = glm::normalize(dvec3(0.5 * u(rng), 1.0, 0.5 * u(rng)));
        const dvec3 a1 = glm::normalize(glm::cross(n, dvec3(1, 0, 0))), a2 = glm::cross(n, a1);
        const double phi0 = M_PI * u(rng);
        const dvec3 uu = std::cos(phi0) * a1 + std::sin(phi0) * a2;
        const dvec3 tt = glm::cross(n, uu);
        auto image = [&](double phi) {
            const dvec3 Y = P - r * (std::cos(phi) * uu - std::sin(phi) * tt) - F;
            return Y / glm::dot(w, Y) - w;
        };
        const dvec3 Y0 = P - r * uu - F;
        if (glm::dot(w, Y0) < 0.3 * glm::length(Y0)) continue;  // keep the chart well-conditioned
        const srefl::ref::DiscRimGnomonic g = disc_rim_gnomonic(F, w, P, n, r, uu);
        EXPECT_NEAR(g.k, glm::dot(w, Y0), 1e-12);
        EXPECT_LT(glm::length(g.xi - image(0.0)), 1e-12);
        EXPECT_NEAR(glm::dot(g.nu, w), 0.0, 1e-12);
        EXPECT_NEAR(glm::length(g.nu), 1.0, 1e-12);
        const double e = 1e-3;
        const dvec3 A = image(-e), B = image(0.0), C = image(e);
        // Normal to the image (the chord A-C leans off the tangent by O(e^2) where the bend varies).
        EXPECT_NEAR(glm::dot(g.nu, glm::normalize(C - A)), 0.0, 1e-5) << k;
        // Inwards: the image of a point just inside the rim lies on nu's side.
        const dvec3 Yin = P - (r - 1e-3) * uu - F;
        EXPECT_GT(glm::dot(Yin / glm::dot(w, Yin) - w - B, g.nu), 0.0) << k;
        // The circumcircle of three image points: curvature 2 |(B - A) x (C - A)| / (|AB| |BC| |CA|).
        const double kappa = 2.0 * glm::length(glm::cross(B - A, C - A)) /
                             (glm::length(B - A) * glm::length(C - B) * glm::length(C - A));
        EXPECT_NEAR(g.kappa, kappa, 1e-5 * kappa + 1e-9) << k;
    }
}

}  // namespace
