// ref::sphere_irradiance_exact_sized (the mirror-normal integral, twin of
// glsl/lib/sphere_irradiance_exact_sized.glsl) against an independent route: the point formula
// integrated over the light's surface (ref::sphere_irradiance_sized_surface, route (b) of
// sized_light_exact.hpp), which shares neither the integration variable nor the edge search.
// Below, beside and grazing the sphere, rho/D from 1e-3 to 0.3, on lines of floor points across
// the patch and its shadow's edge; and rho -> 0 is the point formula.
#include "reference/sized_light_exact.hpp"
#include "reference/sphere.hpp"
#include "reference/sphere_sized_exact.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

namespace {

using glm::dvec3;
using namespace srefl::ref;
const dvec3 kUp{0, 1, 0}, kC{0, 2, 0};
constexpr double kR = 0.5;

struct Line {
    const char* name;
    dvec3 L;       // |L - C| = 1 in every case, so rho/D = rho
    dvec3 F0, F1;  // the floor points' line
};

// Below: straight under the sphere. Beside: above its equator, the patch reaching past the
// shadow's edge (x < -1 in the line). Grazing: the light level with the center, the floor lit by
// rays that leave the sphere near its silhouette.
const Line kLines[] = {
    {"below", {0.0, 1.0, 0.0}, {-4.0, 0.0, 0.1}, {4.0, 0.0, 0.5}},
    {"beside", {0.8, 2.6, 0.0}, {-6.0, 0.0, 0.2}, {2.0, 0.0, -0.3}},
    {"grazing", {1.0, 2.0, 0.0}, {-7.0, 0.0, 0.1}, {0.0, 0.0, 0.4}},
};

// rel-L1 of the twin against route (b) (48 x 96 nodes a half: its own error is ~6e-6 at rho/D =
// 0.3, measured against 96 x 192) over 40 points of the line.
double line_error(const Line& c, double rho, int azimuths, double* sum_ref = nullptr) {
    double diff = 0.0, sum = 0.0;
    for (int i = 0; i < 40; ++i) {
        const dvec3 F = c.F0 + (c.F1 - c.F0) * (i / 39.0);
        const double ref = sphere_irradiance_sized_surface(F, kUp, c.L, 1.0, rho, kC, kR, 1.0, 48, 96);
        const double e = sphere_irradiance_exact_sized(F, kUp, c.L, 1.0, rho, kC, kR, 1.0, azimuths);
        EXPECT_TRUE(std::isfinite(e) && e >= 0.0) << c.name << " rho " << rho << " point " << i;
        diff += std::abs(e - ref);
        sum += ref;
    }
    if (sum_ref) *sum_ref = sum;
    return diff / sum;
}

// Bounds: the measured figures (printed) x ~1.5. Below, the set of normals is a smooth ellipse
// and the rule converges spectrally (2.3e-5 at 0.3: the 3-node Gauss rule along the rays); beside
// and grazing, the visible cap clips the rays near the shadow's edge, and the trapezoid's error
// at those kinks dominates (7.0e-4 beside at 0.3 with 12 azimuths).
TEST(SphereSizedExact, MatchesTheSurfaceIntegral) {
    struct Bound {
        double rho, below, beside, grazing;
    } bounds[] = {
        {1e-3, 2e-6, 2e-6, 2e-6}, {1e-2, 5e-6, 5e-6, 1e-5}, {0.1, 2e-5, 3e-4, 3e-4}, {0.3, 1e-4, 1.2e-3, 1.2e-3}};
    for (const Bound& b : bounds) {
        const double limit[3] = {b.below, b.beside, b.grazing};
        for (int k = 0; k < 3; ++k) {
            double sum = 0.0;
            const double e = line_error(kLines[k], b.rho, kSphereSizedAzimuths, &sum);
            std::printf("%-8s rho/D %-6g rel-L1 %.2e\n", kLines[k].name, b.rho, e);
            EXPECT_GT(sum, 0.0) << kLines[k].name << ": the line must cross the patch";
            EXPECT_LE(e, limit[k]) << kLines[k].name << " rho " << b.rho;
        }
    }
}

// More azimuths shrink the error at the shadow's edge (the trapezoid's kinks): the option is real.
TEST(SphereSizedExact, MoreAzimuthsConvergeAtTheShadowEdge) {
    const double e12 = line_error(kLines[1], 0.3, 12), e32 = line_error(kLines[1], 0.3, 32);
    std::printf("beside rho/D 0.3: 12 azimuths %.2e, 32 azimuths %.2e\n", e12, e32);
    EXPECT_LT(e32, 0.5 * e12);
}

// rho = 0 and rho = 1e-7: the point formula (its limit R I h(n0)/|det J| is Coddington's, so the
// difference is rounding: measured 4e-16 at 0, 4e-15 at 1e-7, where the linear model's
// neglected terms are ~1e-14).
TEST(SphereSizedExact, TinyRadiusIsThePointFormula) {
    for (const Line& c : kLines)
        for (int i = 0; i < 40; ++i) {
            const dvec3 F = c.F0 + (c.F1 - c.F0) * (i / 39.0);
            const double point = sphere_irradiance_exact_at(F, kUp, c.L, 1.0, kC, kR, 1.0);
            for (double rho : {0.0, 1e-7}) {
                const double e = sphere_irradiance_exact_sized(F, kUp, c.L, 1.0, rho, kC, kR, 1.0);
                EXPECT_NEAR(e, point, 1e-12 * std::max(point, 1e-3)) << c.name << " " << i << " rho " << rho;
            }
        }
}

// Any receiver: a wall facing the sphere, whose horizon clips the set of normals. Against route
// (b) at the same receivers.
TEST(SphereSizedExact, AnyReceiver) {
    const dvec3 L{0.8, 2.6, 0.0}, N = glm::dvec3(1, 0, 0);
    double diff = 0.0, sum = 0.0;
    for (int i = 0; i < 30; ++i) {
        const dvec3 F{-1.5, 0.5 + 0.1 * i, 0.2};
        const double ref = sphere_irradiance_sized_surface(F, N, L, 1.0, 0.1, kC, kR, 1.0, 48, 96);
        diff += std::abs(sphere_irradiance_exact_sized(F, N, L, 1.0, 0.1, kC, kR, 1.0) - ref);
        sum += ref;
    }
    std::printf("wall rho/D 0.1: rel-L1 %.2e\n", diff / sum);
    EXPECT_GT(sum, 0.0);
    EXPECT_LE(diff / sum, 1e-3);
}

}  // namespace
