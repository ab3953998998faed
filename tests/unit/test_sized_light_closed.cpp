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
#include <array>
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
            // Bounds ~3x over the header's table (its worst row a column: 1.1e-8 at 0.03, 6.0e-7 at
            // 0.1, 1.6e-4 at 0.3), so dropping the chart's slope, its radial term or the osculating
            // circle fails (each costs >= 1e-3 at 0.3, 1e-5 at 0.1). Below 0.03 the closed form is
            // at the cone quadrature's own tolerance (1e-9 of the cone): 1e-8.
            const double bound = frac <= 0.01 ? 1e-8 : frac <= 0.03 ? 5e-8 : frac <= 0.1 ? 2e-6 : 5e-4;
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
                [&](dvec3 F) { return sphere_irradiance_exact_at(F, kUp, c.L, 1.0, C, r, 1.0); },
                [&](dvec3 F) { return sphere_irradiance_sized_surface(F, kUp, c.L, 1.0, rho, C, r, 1.0, 24, 48); });
            std::printf("   %4.1e/%4.1e", row.rel_l1, row.rim_max);
            // It grows as (rho/D)^2 (the point formula is the integral's first term): the header's bounds.
            EXPECT_LT(row.rel_l1, frac <= 0.01 ? 1e-4 : frac <= 0.1 ? 1e-2 : 8e-2) << c.name << " " << frac;
        }
        std::printf("\n");
    }
}

}  // namespace

namespace {

using Vertices = std::array<dvec3, 16>;

// A square (turned off the axes) on a horizontal plane, and a tilted triangle.
struct PolygonCase {
    const char* name;
    dvec3 L, P, n;
    Vertices V;
    int count;
};

PolygonCase square_case() {
    PolygonCase c{"square, horizontal", {0.2, 1.0, 0.1}, {0.0, 2.0, 0.0}, {0, -1, 0}, {}, 4};
    for (int i = 0; i < 4; ++i) {
        const double t = 0.3 + M_PI / 2 * i;
        c.V[i] = {std::cos(t), 2.0, std::sin(t)};
    }
    return c;
}

PolygonCase triangle_case() {
    const dvec3 n = glm::normalize(dvec3(0.3, -1.0, 0.1)), P{0.0, 2.0, 0.0};
    const dvec3 e1 = glm::normalize(glm::cross(n, dvec3(0, 0, 1))), e2 = glm::cross(n, e1);
    PolygonCase c{"triangle, tilted", {0.1, 0.9, -0.2}, P, n, {}, 3};
    for (int i = 0; i < 3; ++i) {
        const double t = 0.2 + 2.0 * M_PI / 3 * i;
        c.V[i] = P + 1.2 * (std::cos(t) * e1 + std::sin(t) * e2);
    }
    return c;
}

// rho -> 0: the polygon's cone route is the point formula where F -> L' crosses the polygon.
TEST(SizedLightClosed, PolygonConeRouteIsThePointLightForATinyRadius) {
    for (const PolygonCase& c : {square_case(), triangle_case()}) {
        const dvec3 Lv = mirror_virtual_light(c.L, c.P, c.n);
        int lit = 0;
        for (double x = -4.0; x <= 4.0; x += 0.21)
            for (double z = -4.0; z <= 4.0; z += 0.23) {
                const dvec3 F{x, 0.0, z};
                const double a = glm::dot(c.L - c.P, c.n), b = glm::dot(F - c.P, c.n);
                const dvec3 Q = F + (b / (a + b)) * (Lv - F);
                double lo = 1e300, hi = -1e300;  // the edge functions' signs: inside iff one sign
                for (int i = 0; i < c.count; ++i) {
                    const double e = glm::dot(glm::cross(c.V[(i + 1) % c.count] - c.V[i], Q - c.V[i]), c.n);
                    lo = std::min(lo, e), hi = std::max(hi, e);
                }
                const bool inside = lo >= 0.0 || hi <= 0.0;
                const double point = inside ? point_irradiance(F, Lv, 1.0) : 0.0;
                const double sized = polygon_irradiance_sized_cone(F, kUp, c.L, 1.0, 1e-7, c.P, c.n, c.V, c.count, 1.0);
                // Away from the rim (edge functions > 1e-4): the penumbra, ~1e-7 wide, is not there.
                if (std::min(std::abs(lo), std::abs(hi)) > 1e-4 || !inside) {
                    EXPECT_NEAR(sized, point, 1e-6 * std::max(point, 1e-3)) << c.name << " " << x << " " << z;
                }
                lit += inside;
            }
        EXPECT_GT(lit, 20) << c.name;
    }
}

TEST(SizedLightClosed, PolygonErrorTable) {
    std::printf("polygon closed form (trace against the outline) vs exact cone integral: rel-L1 / max |err| / peak\n");
    std::printf("%-26s %10s %10s %10s %10s %10s\n", "case \\ rho/|L-P|", "1e-3", "1e-2", "0.03", "0.1", "0.3");
    for (const PolygonCase& c : {square_case(), triangle_case()}) {
        const dvec3 Lv = mirror_virtual_light(c.L, c.P, c.n);
        const dvec3 spot = Lv + (Lv.y / (Lv.y - c.P.y)) * (c.P - Lv);
        const dvec3 corner = Lv + (Lv.y / (Lv.y - c.V[0].y)) * (c.V[0] - Lv);  // V[0]'s floor image
        for (bool across_corner : {false, true}) {
            std::printf("%-19s%-7s", c.name, across_corner ? " corner" : "");
            for (double frac : {1e-3, 1e-2, 0.03, 0.1, 0.3}) {
                const double rho = frac * glm::length(c.L - c.P);
                // Across the patch, or from its center out through V[0]'s image (where two edges
                // meet the trace), twice as far.
                const dvec3 from = across_corner ? spot : dvec3(spot.x - 6.0, 0.0, spot.z + 0.11);
                const dvec3 to = across_corner ? spot + 2.0 * (corner - spot) : dvec3(spot.x + 6.0, 0.0, spot.z - 0.4);
                const Row row = measure(
                    from, to,
                    [&](dvec3 F) { return polygon_irradiance_sized(F, kUp, c.L, 1.0, rho, c.P, c.n, c.V, c.count, 1.0); },
                    [&](dvec3 F) { return polygon_irradiance_sized_cone(F, kUp, c.L, 1.0, rho, c.P, c.n, c.V, c.count, 1.0); },
                    std::max(200, int(glm::length(to - from) / std::min(0.06, rho / 5.0))));
                std::printf(" %4.1e/%4.1e", row.rel_l1, row.rim_max);
                // The header's bounds: the measured worst (7.3e-7, 2.1e-5, 6.1e-4: what the weight's
                // curvature over the trace leaves) x ~1.5. The per-edge losses summed about Q0, before
                // the trace was clipped by the outline, read 1.1e-3 at 1e-2 on the corner line (max
                // 0.13 of the peak); the trace as the circle of its support about Q0, with a uniform
                // weight, 6.4e-4 at 0.1 and 5.7e-3 at 0.3: these rows fail both.
                const double bound = frac <= 0.03 ? 1.5e-6 : frac <= 0.1 ? 3.5e-5 : 1e-3;
                EXPECT_LT(row.rel_l1, bound) << c.name << " " << across_corner << " " << frac;
            }
            std::printf("\n");
        }
    }
}

}  // namespace
