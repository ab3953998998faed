// The disc's closed forms (paper eq. 2-3, generalized) and the exact inverse test against a brute
// force: rays from the light through points of the disc, reflected by the law of reflection.
#include "../support/mirror_landing.hpp"
#include "reference/circle.hpp"
#include "reference/reach.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cmath>
#include <random>
#include <type_traits>

namespace {

using glm::dvec3;
using namespace srefl::ref;

using srefl::test::mirror_landing;

TEST(CircleReference, ClosedFormMatchesBruteForceRim) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 200; ++trial) {
        const dvec3 P{3 * u(rng), 1.5 + u(rng), 3 * u(rng)};
        const double r = 0.1 + 0.5 * (u(rng) + 1);
        const dvec3 L{P.x + 2 * u(rng), P.y * (0.05 + 0.45 * (u(rng) + 1)), P.z + 2 * u(rng)};
        const dvec3 patch = circle_patch_paper(L, P, r);
        ASSERT_GT(patch.z, 0.0);
        const dvec3 center = mirror_landing(L, P, {0, -1, 0});
        const double scale = patch.z;
        EXPECT_NEAR(center.x, patch.x, 1e-12 * (scale + std::abs(patch.x)));
        EXPECT_NEAR(center.z, patch.y, 1e-12 * (scale + std::abs(patch.y)));
        for (int k = 0; k < 64; ++k) {  // the rim lands on the patch circle
            const double t = 2 * M_PI * k / 64;
            const dvec3 Q = P + r * dvec3(std::cos(t), 0, std::sin(t));
            const dvec3 F = mirror_landing(L, Q, {0, -1, 0});
            EXPECT_NEAR(std::hypot(F.x - patch.x, F.z - patch.y), patch.z, 1e-11 * scale);
        }
    }
}

TEST(CircleReference, PaperFormsOnTheAxis) {
    // Paper eq. (2) x_s = d x_l/(y_l - d) and eq. (3) r1 = r - d r/(y_l - d), as printed (xp = 0).
    const double d = 2.0, r = 0.5;
    for (double xl : {0.0, 0.3, -0.7}) {
        for (double yl : {0.2, 1.0, 1.9}) {
            const dvec3 patch = circle_patch_paper({xl, yl, 0}, {0, d, 0}, r);
            EXPECT_NEAR(patch.x, d * xl / (yl - d), 1e-14);
            EXPECT_NEAR(patch.z, r - d * r / (yl - d), 1e-13);
        }
    }
}

TEST(CircleReference, NoPatchWhenLightAboveDiscOrUnderFloor) {
    EXPECT_LT(circle_patch_paper({0, 2.5, 0}, {0, 2, 0}, 0.5).z, 0.0);
    EXPECT_LT(circle_patch_paper({0, 2.0, 0}, {0, 2, 0}, 0.5).z, 0.0);
    EXPECT_LT(circle_patch_paper({0, -1, 0}, {0, 2, 0}, 0.5).z, 0.0);
    for (double x = -10; x <= 10; x += 0.25)
        for (double z = -10; z <= 10; z += 0.25) {
            EXPECT_EQ(circle_irradiance_exact({x, 0, z}, {0.1, 2.5, 0}, 1, {0, 2, 0}, {0, -1, 0}, 0.5, 1), 0.0);
            EXPECT_EQ(circle_irradiance_exact({x, 0, z}, {0.1, -0.5, 0}, 1, {0, 2, 0}, {0, -1, 0}, 0.5, 1), 0.0);
        }
    EXPECT_FALSE(reflection_reach({{0, 2.5, 0}, 1}, {srefl::ObjectType::circle, {0, 2, 0}, 0.5, 1, {0, -1, 0}}).reflects);
    EXPECT_FALSE(reflection_reach({{0, -1, 0}, 1}, {srefl::ObjectType::circle, {0, 2, 0}, 0.5, 1, {0, -1, 0}}).reflects);
    EXPECT_TRUE(reflection_reach({{0, 1, 0}, 1}, {srefl::ObjectType::circle, {0, 2, 0}, 0.5, 1, {0, -1, 0}}).reflects);
}

// The exact inverse test against the brute force for tilted discs: a floor point is lit iff a
// brute-force ray lands on it; test near the patch edge by shooting rays through points just
// inside and just outside the rim and checking the inverse test on where they land.
TEST(CircleReference, InverseTestMatchesBruteForceTilted) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int checked = 0;
    for (int trial = 0; trial < 100; ++trial) {
        const dvec3 P{u(rng), 2 + 0.5 * u(rng), u(rng)};
        const dvec3 n = glm::normalize(dvec3(0.5 * u(rng), -1, 0.5 * u(rng)));
        const double r = 0.3 + 0.2 * u(rng);
        const dvec3 L{P.x + u(rng), 0.3 + 0.5 * (u(rng) + 1), P.z + u(rng)};
        const dvec3 e1 = glm::normalize(glm::cross(n, dvec3(1, 0, 0)));
        const dvec3 e2 = glm::cross(n, e1);
        for (int k = 0; k < 32; ++k) {
            const double t = 2 * M_PI * k / 32;
            for (double f : {0.99, 1.01}) {
                const dvec3 Q = P + f * r * (std::cos(t) * e1 + std::sin(t) * e2);
                // A ray through a point outside the rim does not reflect; follow it as the virtual
                // light would: straight from L' through Q.
                const dvec3 Lv = mirror_virtual_light(L, P, n);
                const dvec3 dir = Q - Lv;
                if (dir.y >= 0) continue;
                const dvec3 F = Q + dir * (Q.y / -dir.y);
                if (f < 1) {
                    const dvec3 G = mirror_landing(L, Q, n);
                    ASSERT_NEAR(glm::length(G - F), 0.0, 1e-9 * (1 + glm::length(F)));
                }
                EXPECT_EQ(disc_coverage(F, L, P, n, r), f < 1 ? 1.0 : 0.0);
                ++checked;
            }
        }
    }
    EXPECT_GT(checked, 3000);
}

TEST(CircleReference, IrradianceIsPointSourceAtVirtualLight) {
    // E = R I cos(theta)/|F - L'|^2 (docs/physics.md): inside the patch, at its center, L' straight up.
    const dvec3 L{0, 1, 0}, P{0, 2, 0};
    const double E = circle_irradiance_exact({0, 0, 0}, L, 2.0, P, {0, -1, 0}, 0.5, 0.5);
    EXPECT_NEAR(E, 0.5 * 2.0 / (3.0 * 3.0), 1e-15);
    // Scale invariance: every length times k leaves the picture and scales E by 1/k^2.
    const double k = 1e3;
    const dvec3 F{0.4, 0, 0.3};
    EXPECT_NEAR(circle_irradiance_exact(k * F, k * L, 1, k * P, {0, -1, 0}, k * 0.5, 1) * k * k,
                circle_irradiance_exact(F, L, 1, P, {0, -1, 0}, 0.5, 1), 1e-12);
}

TEST(CircleReference, InverseStaysRightAsLightNearsThePlane) {
    // h/d = 1e-7: the patch is a circle of radius r (2d - yl)/h around xs; the inverse test must
    // agree with the closed form in double at points well inside and outside.
    const double d = 2.0, r = 0.5, h = 2e-7;
    const dvec3 L{0.1, d - h, 0}, P{0, d, 0};
    const dvec3 patch = circle_patch_paper(L, P, r);
    for (double f : {0.5, 0.9, 1.1, 2.0}) {
        const dvec3 F{patch.x + f * patch.z, 0, patch.y};
        EXPECT_EQ(disc_coverage(F, L, P, {0, -1, 0}, r), f < 1 ? 1.0 : 0.0) << f;
    }
}

// The paper's per-fragment form holds for horizontal discs only. It used to take a normal and gave
// a tilted disc's normal to the virtual light while testing the horizontal disc's patch circle:
// silently wrong (rel-L1 0.93 on a tilted disc). It takes no normal now, so that call does not compile.
static_assert(!std::is_invocable_v<decltype(&circle_irradiance_paper), dvec3, dvec3, double, dvec3, dvec3,
                                   double, double>,
              "circle_irradiance_paper must not take a normal: the paper's form is for horizontal discs");
static_assert(std::is_invocable_v<decltype(&circle_irradiance_paper), dvec3, dvec3, double, dvec3, double, double>);

TEST(CircleReference, PaperFormIsTheExactOneForHorizontalDiscs) {
    // The forward test (patch circle of eq. 2-3) and the inverse aperture test must agree for a
    // horizontal disc, given either face's normal to the exact one. Floor points closer to the
    // patch's rim than 1e-9 of its radius are skipped: there the two tests' roundings may differ.
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int lit = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const dvec3 P{3 * u(rng), 1.5 + u(rng), 3 * u(rng)};
        const double r = 0.1 + 0.5 * (u(rng) + 1), R = 0.5 + 0.5 * u(rng), I = 1 + u(rng) + 1;
        const dvec3 L{P.x + 2 * u(rng), P.y * (0.05 + 0.45 * (u(rng) + 1)), P.z + 2 * u(rng)};
        const dvec3 patch = circle_patch_paper(L, P, r);
        for (int k = 0; k < 50; ++k) {
            const dvec3 F{patch.x + 1.5 * patch.z * u(rng), 0, patch.y + 1.5 * patch.z * u(rng)};
            if (std::abs(std::hypot(F.x - patch.x, F.z - patch.y) - patch.z) < 1e-9 * patch.z) continue;
            const double paper = circle_irradiance_paper(F, L, I, P, r, R);
            for (double ny : {-1.0, 1.0}) {
                const double exact = circle_irradiance_exact(F, L, I, P, {0, ny, 0}, r, R);
                EXPECT_NEAR(paper, exact, 1e-13 * exact) << trial << " " << k;
            }
            lit += paper > 0.0;
        }
    }
    EXPECT_GT(lit, 2000);  // both sides of the rim are exercised (pi/9 of the square is inside)
}

}  // namespace
