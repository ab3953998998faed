// Cylinders under a light with a size: the real-time form (cylinder_irradiance_sized,
// the twin of glsl/lib/cylinder_irradiance_sized.glsl) and the exact integral over the light's
// surface (cylinder_irradiance_sized_surface, ref::floor_map's exact method), over rho/D = 0.01 to
// 0.3 (D: light to axis center): vertical and horizontal cylinders, the light below and beside.
// The rims make the exact integrand discontinuous, so its rule converges only as 1/n there
// (measured below). rho = 0 gives the point formula exactly. Whole GPU maps:
// tests/gl/test_floor_sized_cylinders.cpp. ~25 s (the exact rule, 1.2 us a point formula).
#include "reference/cylinder.hpp"
#include "reference/sized_light_exact.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using glm::dvec3;

struct Config {
    const char* name;
    dvec3 L, C, axis;
    double r, h;
};

const Config kConfigs[] = {
    {"vertical, beside", {1.5, 2.0, 0.0}, {0.0, 2.0, 0.0}, {0.0, 1.0, 0.0}, 0.5, 2.0},
    {"vertical, below", {1.0, 1.6, 0.3}, {0.0, 2.0, 0.0}, {0.0, 1.0, 0.0}, 0.5, 1.5},
    {"horizontal, below", {0.0, 1.0, 0.0}, {0.0, 2.0, 0.0}, {0.0, 0.0, 1.0}, 0.5, 2.0},
    {"horizontal, beside", {1.5, 2.2, 0.3}, {0.0, 2.0, 0.0}, {0.0, 0.0, 1.0}, 0.5, 2.0},
};

// The 21 x 21 lattice of floor points (step 0.6, covering the patches and their penumbrae).
std::vector<dvec3> lattice() {
    std::vector<dvec3> points;
    for (int j = -10; j <= 10; ++j)
        for (int i = -10; i <= 10; ++i) points.push_back({0.6 * i, 0.0, 0.6 * j});
    return points;
}

// The exact rule at n_polar x 2 n_polar nodes at every lattice point.
std::vector<double> exact_on_lattice(const Config& c, double rho, int n_polar) {
    std::vector<double> exact;
    for (const dvec3& F : lattice())
        exact.push_back(srefl::ref::cylinder_irradiance_sized_surface(F, {0, 1, 0}, c.L, 1.0, rho, c.C, c.axis, c.r,
                                                                      c.h, 1.0, n_polar, 2 * n_polar));
    return exact;
}

// rel-L1 over the lattice of f against `exact` (exact_on_lattice's).
template <class Form>
double lattice_error(const std::vector<double>& exact, Form f) {
    const std::vector<dvec3> points = lattice();
    double num = 0.0, den = 0.0;
    for (size_t k = 0; k < points.size(); ++k) num += std::abs(f(points[k]) - exact[k]), den += exact[k];
    EXPECT_GT(den, 0.0);
    return num / den;
}

// The real-time form (the twin) and the point formula at the light's center against the exact
// integral (24 x 48 nodes a half), over rho/D = 0.01 to 0.3. Bounds: issue 11's 2e-3 up to
// rho/D = 0.03, where the form reaches it; above, the measured figure x ~1.5 (the form's error
// grows as (rho/D)^2: docs/physics.md), and from 0.1 on the form must beat the point formula.
TEST(CylinderSized, RealTimeFormAgainstTheExactIntegral) {
    const double ratios[] = {0.01, 0.03, 0.1, 0.3}, bounds[] = {2e-3, 2e-3, 2.5e-2, 0.2};
    std::printf("lattice rel-L1 vs the exact integral: real-time form (point formula at the center)\n");
    for (const Config& c : kConfigs) {
        std::printf("%-20s", c.name);
        for (int k = 0; k < 4; ++k) {
            const double rho = ratios[k] * glm::length(c.L - c.C);
            const std::vector<double> exact = exact_on_lattice(c, rho, 24);
            const double form = lattice_error(exact, [&](dvec3 F) {
                return srefl::ref::cylinder_irradiance_sized(F, {0, 1, 0}, c.L, 1.0, rho, c.C, c.axis, c.r, c.h, 1.0);
            });
            const double point = lattice_error(exact, [&](dvec3 F) {
                return srefl::ref::cylinder_irradiance_exact_at(F, {0, 1, 0}, c.L, 1.0, c.C, c.axis, c.r, c.h, 1.0);
            });
            std::printf("  %.2f: %.1e (%.1e)", ratios[k], form, point);
            EXPECT_LE(form, bounds[k]) << c.name << " rho/D " << ratios[k];
            // Not below 0.1: vertical, beside, the point formula is the closer there (2.3e-5 and
            // 1.8e-4 against 4.1e-5 and 3.6e-4: the form's flat disc misses the sphere's depth).
            if (ratios[k] >= 0.1) {
                EXPECT_LT(form, point) << c.name << " rho/D " << ratios[k];
            }
        }
        std::printf("\n");
    }
}

// floor_map's rule (16 x 32) against 48 x 96 at rho/D = 0.3: measured 1.4e-3 (vertical beside),
// 4.6e-3 (vertical below: its patch is mostly the bottom rim's penumbra), 6.1e-4, 1.4e-3; held to 1e-2.
TEST(CylinderSized, ExactRuleConverges) {
    for (const Config& c : kConfigs) {
        const double rho = 0.3 * glm::length(c.L - c.C);
        const double e = lattice_error(exact_on_lattice(c, rho, 48), [&](dvec3 F) {
            return srefl::ref::cylinder_irradiance_sized_surface(F, {0, 1, 0}, c.L, 1.0, rho, c.C, c.axis, c.r, c.h, 1.0,
                                                                 16, 32);
        });
        std::printf("%-20s exact rule 16x32 vs 48x96 at rho/D 0.3: rel-L1 %.1e\n", c.name, e);
        EXPECT_LE(e, 1e-2) << c.name;
    }
}

TEST(CylinderSized, RadiusZeroIsThePointFormula) {
    for (const Config& c : kConfigs)
        for (double x = -4.0; x <= 4.0; x += 0.25) {
            const dvec3 F{x, 0.0, 0.37 * x};
            EXPECT_EQ(srefl::ref::cylinder_irradiance_sized_surface(F, {0, 1, 0}, c.L, 1.0, 0.0, c.C, c.axis, c.r, c.h,
                                                                    1.0, 16, 32),
                      srefl::ref::cylinder_irradiance_exact_at(F, {0, 1, 0}, c.L, 1.0, c.C, c.axis, c.r, c.h, 1.0));
        }
}

}  // namespace
