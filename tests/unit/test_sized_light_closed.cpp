// The closed forms for lights with a size against the exact integral (sized_light_exact.hpp),
// over rho/|L - P| from 1e-3 to 0.3: discs horizontal and tilted, spheres below and beside. The
// error is the rel-L1 over a line of floor points across the patch (sum |E - E_ref| / sum E_ref)
// and the max error near the rim relative to the patch's peak; the table is printed, and each
// row is held to the bound the headers state.
#include "reference/circle.hpp"
#include "reference/sized_light.hpp"
#include "reference/sized_light_exact.hpp"
#include "reference/sphere.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using glm::dvec3;
using namespace srefl::ref;
const dvec3 kUp{0, 1, 0};

TEST(SizedLightClosed, OverlapFractionIsTheLensArea) {
    EXPECT_EQ(disc_overlap_fraction(0.0, 0.1, 1.0), 1.0);
    EXPECT_EQ(disc_overlap_fraction(2.0, 0.1, 1.0), 0.0);
    EXPECT_DOUBLE_EQ(disc_overlap_fraction(0.0, 2.0, 1.0), 0.25);
    // Equal circles at distance r: 2 r^2 acos(1/2) - (r^2/2) sqrt(3) over pi r^2.
    EXPECT_NEAR(disc_overlap_fraction(1.0, 1.0, 1.0), (2.0 * std::acos(0.5) - 0.5 * std::sqrt(3.0)) / M_PI, 1e-15);
    // A small circle on a large one's rim: half inside (the rim's curvature takes O(r1/r2)).
    EXPECT_NEAR(disc_overlap_fraction(1.0, 1e-3, 1.0), 0.5, 1e-3);
}

struct Row {
    double rel_l1, rim_max;
};

// n + 1 points from `from` to `to`; the caller makes the step resolve the penumbra.
template <class Closed, class Exact>
Row measure(dvec3 from, dvec3 to, Closed closed, Exact exact, int n = 200) {
    double num = 0.0, den = 0.0, peak = 0.0, worst = 0.0;
    for (int k = 0; k <= n; ++k) {
        const dvec3 F = from + (to - from) * (double(k) / n);
        const double e = exact(F), c = closed(F);
        num += std::abs(c - e), den += e, peak = std::max(peak, e), worst = std::max(worst, std::abs(c - e));
    }
    return {num / den, worst / peak};
}

struct DiscCase {
    const char* name;
    dvec3 L, P, n;
    double r;
};

TEST(SizedLightClosed, DiscErrorTable) {
    const DiscCase cases[] = {
        {"horizontal, light below", {0.0, 1.0, 0.0}, {0.0, 2.0, 0.0}, {0, -1, 0}, 1.0},
        {"horizontal, light offset", {0.5, 1.0, 0.0}, {-1.0, 2.0, 0.0}, {0, -1, 0}, 1.5},
        {"tilted 17 deg", {0.3, 0.8, 0.0}, {0.0, 2.0, 0.0}, glm::normalize(dvec3(0.3, -1.0, 0.0)), 1.0},
        {"tilted 30 deg", {0.3, 0.8, 0.2}, {0.0, 2.0, 0.0}, glm::normalize(dvec3(0.577, -1.0, 0.0)), 1.0},
    };
    std::printf("disc closed form vs exact cone integral: rel-L1 across the patch / max |err| / peak\n");
    std::printf("%-26s %10s %10s %10s %10s %10s\n", "case \\ rho/|L-P|", "1e-3", "1e-2", "0.03", "0.1", "0.3");
    for (const DiscCase& c : cases) {
        const dvec3 Lv = mirror_virtual_light(c.L, c.P, c.n);
        const dvec3 spot = Lv + (Lv.y / (Lv.y - c.P.y)) * (c.P - Lv);
        std::printf("%-26s", c.name);
        for (double frac : {1e-3, 1e-2, 0.03, 0.1, 0.3}) {
            const double rho = frac * glm::length(c.L - c.P);
            // A line through the patch's center, well past both rims.
            const dvec3 from{spot.x - 6.0, 0.0, spot.z + 0.11}, to{spot.x + 6.0, 0.0, spot.z + 0.11};
            const Row row = measure(
                from, to, [&](dvec3 F) { return circle_irradiance_sized(F, kUp, c.L, 1.0, rho, c.P, c.n, c.r, 1.0); },
                [&](dvec3 F) { return circle_irradiance_sized_cone(F, kUp, c.L, 1.0, rho, c.P, c.n, c.r, 1.0); },
                // The penumbra is ~4 rho wide here: >= 20 points across it (the umbra and outside
                // take the cone route's exact fast paths, so the dense line is cheap).
                std::max(200, int(12.0 / std::min(0.06, rho / 5.0))));
            std::printf(" %4.1e/%4.1e", row.rel_l1, row.rim_max);
            // The bounds the header states: rel-L1 1e-3 up to rho/|L-P| = 0.1 on horizontal discs; a
            // tilted disc's trace is an ellipse whose center moves O(beta^2), so 5e-3 there; all 3e-2.
            const bool tilted = std::abs(c.n.y) < 0.999;
            const double bound = frac <= 0.1 ? (tilted ? 5e-3 : 1e-3) : 3e-2;
            EXPECT_LT(row.rel_l1, bound) << c.name << " " << frac;
        }
        std::printf("\n");
    }
}

TEST(SizedLightClosed, SpherePointAtCenterErrorTable) {
    const dvec3 C{0.0, 2.0, 0.0};
    const double r = 0.5;
    struct SphereCase {
        const char* name;
        dvec3 L;
    } cases[] = {{"below", {0.0, 1.0, 0.0}}, {"beside", {1.2, 1.6, 0.0}}};
    std::printf("sphere: point formula at the light's center vs the surface integral (24 x 48 nodes a half)\n");
    std::printf("%-10s %18s %18s %18s %18s\n", "case", "1e-3", "1e-2", "0.1", "0.3");
    for (const SphereCase& c : cases) {
        std::printf("%-10s", c.name);
        for (double frac : {1e-3, 1e-2, 0.1, 0.3}) {
            const double rho = frac * glm::length(c.L - C);
            const Row row = measure(
                dvec3(-6.0, 0.0, 0.07), dvec3(6.0, 0.0, 0.07),
                [&](dvec3 F) { return sphere_irradiance_point(F, kUp, c.L, 1.0, C, r, 1.0); },
                [&](dvec3 F) { return sphere_irradiance_sized_surface(F, kUp, c.L, 1.0, rho, C, r, 1.0, 24, 48); });
            std::printf("   %4.1e/%4.1e", row.rel_l1, row.rim_max);
            // It grows as (rho/D)^2 (the point formula is the integral's first term): the header's bounds.
            EXPECT_LT(row.rel_l1, frac <= 0.01 ? 1e-4 : frac <= 0.1 ? 1e-2 : 8e-2) << c.name << " " << frac;
        }
        std::printf("\n");
    }
}

}  // namespace
