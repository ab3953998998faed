// The exact sphere's cutoff radius (issue 6): beyond it E stays below epsilon times the peak,
// checked at random floor points out to 100x the radius, and it is not absurdly generous.
#include "reference/sphere.hpp"
#include "reference/sphere_cutoff.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <random>

namespace {

using glm::dvec3;

TEST(SphereCutoff, BeyondItEStaysBelowTheThreshold) {
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 12; ++trial) {
        const dvec3 C{u(rng), 2 + 0.5 * u(rng), u(rng)};
        const double r = 0.4 + 0.2 * u(rng);
        const dvec3 L{C.x + 1.5 * u(rng), 0.3 + 0.5 * (u(rng) + 1), C.z + 1.5 * u(rng)};
        const double eps = 1e-3;
        const double rho_c = srefl::ref::sphere_cutoff_radius(L, 1.0, C, r, 1.0, eps);
        ASSERT_TRUE(std::isfinite(rho_c));
        // The peak over a fine polar grid inside the cutoff (as large as the function's own).
        double peak = 0;
        for (double rho = 0; rho < rho_c; rho += rho_c / 200)
            for (double a = 0; a < 6.283; a += 0.05)
                peak = std::max(peak, srefl::ref::sphere_irradiance_exact({C.x + rho * std::cos(a), 0, C.z + rho * std::sin(a)}, L, 1, C, r, 1));
        for (int k = 0; k < 2000; ++k) {
            const double rho = rho_c * std::exp(std::log(100.0) * 0.5 * (u(rng) + 1)), a = M_PI * u(rng);
            const double E = srefl::ref::sphere_irradiance_exact({C.x + rho * std::cos(a), 0, C.z + rho * std::sin(a)}, L, 1, C, r, 1);
            ASSERT_LT(E, eps * peak) << "trial " << trial << " rho " << rho << " (cutoff " << rho_c << ")";
        }
        // E ~ 1/rho^3 past a few heights: a 1e-3 cutoff sits near ten heights, not at infinity.
        EXPECT_LT(rho_c, 30 * C.y);
    }
}

TEST(SphereCutoff, OffAndNothing) {
    EXPECT_TRUE(std::isinf(srefl::ref::sphere_cutoff_radius({0, 0.8, 0}, 1, {0, 2, 0}, 0.5, 1, 0.0)));
    EXPECT_EQ(srefl::ref::sphere_cutoff_radius({0, 0.8, 0}, 1, {0, 2, 0}, 0.5, 0.0, 1e-3), 0.0);  // R = 0
}

}  // namespace
