// The mirror sphere's double reference (host/reference/sphere.hpp, docs/physics.md "Sphere"). Its
// GLSL twin's float32 figures are measured on the GLSL itself: tests/gl/test_sphere_exact_glsl.cpp.
#include "../support/random_sphere_scene.hpp"
#include "reference/circle.hpp"
#include "reference/sphere.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using glm::dvec2;
using glm::dvec3;
using namespace srefl::ref;

using RandomScene = srefl::test::RandomSphereScene;
RandomScene random_scene(std::mt19937_64& g) { return srefl::test::random_sphere_scene(g); }

double rel(double a, double b) { return std::abs(a - b) / std::max(std::abs(b), 1e-300); }

// ---- tangency circle and tangent lines (paper eq. 7-8, docs/physics.md errata) ----

TEST(SphereTangency, TangentPointsAreOnTheSphereAndTangent) {
    std::mt19937_64 g(1);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        const RandomScene s = random_scene(g);
        const dvec3 in_plane{U(g), U(g), U(g)};
        dvec3 tp, tm;
        sphere_tangent_points(s.L, s.C, s.r, in_plane, tp, tm);
        const TangencyCircle tc = sphere_tangency(s.L, s.C, s.r);
        for (dvec3 T : {tp, tm}) {
            EXPECT_LT(rel(glm::length(T - s.C), s.r), 1e-12);
            // (T - L).(T - C) = 0 relative to |T - L| r: the ray from L grazes the sphere at T.
            EXPECT_LT(std::abs(glm::dot(T - s.L, T - s.C)) / (glm::length(T - s.L) * s.r), 1e-12);
            EXPECT_LT(rel(glm::length(T - tc.center), tc.radius), 1e-12);  // on the tangency circle
            EXPECT_LT(std::abs(glm::dot(T - tc.center, tc.normal)) / s.r, 1e-12);
            // in the plane of L, C and in_plane
            EXPECT_LT(std::abs(glm::dot(T - s.C, glm::normalize(glm::cross(s.L - s.C, in_plane)))) / s.r,
                      1e-12);
        }
    }
}

// Tangent points of the circle of radius r at the origin from (X, Y), in the plane z = 0, and
// their slopes (T.y - Y)/(T.x - X), sorted.
dvec2 vector_form_slopes(double X, double Y, double r) {
    dvec3 tp, tm;
    sphere_tangent_points({X, Y, 0}, {0, 0, 0}, r, {-Y, X, 0}, tp, tm);
    const double kp = (tp.y - Y) / (tp.x - X), km = (tm.y - Y) / (tm.x - X);
    return {std::min(kp, km), std::max(kp, km)};
}
dvec2 sorted(dvec2 k) { return {std::min(k.x, k.y), std::max(k.x, k.y)}; }

TEST(SphereTangency, CorrectedSlopesMatchTheVectorForm) {
    std::mt19937_64 g(2);
    std::uniform_real_distribution<double> U(-4.0, 4.0);
    int checked = 0;
    while (checked < 1000) {
        const double r = 0.5, X = U(g), Y = U(g);
        // Away from the slope form's own singularity |X| = r and from the sphere.
        if (X * X + Y * Y < 1.05 * r * r || std::abs(std::abs(X) - r) < 0.05) continue;
        const dvec2 a = sorted(sphere_tangent_slopes(X, Y, r)), b = vector_form_slopes(X, Y, r);
        // Slopes up to |k| ~ 100 here; cancellation in the slope form costs a few digits.
        EXPECT_NEAR(a.x, b.x, 1e-9 * std::max(1.0, std::abs(b.x)));
        EXPECT_NEAR(a.y, b.y, 1e-9 * std::max(1.0, std::abs(b.y)));
        ++checked;
    }
}

TEST(SphereTangency, PaperEq8HoldsOnlyForTheLightStraightBelow) {
    const double d = 2.0, yl = 0.8;  // r = 1 as eq. (8) assumes; the light below the circle
    const dvec2 at0 = sorted(sphere_tangent_slopes_paper(0.0, yl, d));
    const dvec2 ok0 = vector_form_slopes(0.0, yl - d, 1.0);
    EXPECT_NEAR(at0.x, ok0.x, 1e-12);
    EXPECT_NEAR(at0.y, ok0.y, 1e-12);
    // ... and only for r = 1, which it assumes: for r = 0.5 the slopes are +-sqrt(Y^2 - r^2)/r.
    const dvec2 half = vector_form_slopes(0.0, yl - d, 0.5);
    EXPECT_NEAR(half.y, std::sqrt(1.44 - 0.25) / 0.5, 1e-12);
    EXPECT_GT(std::abs(half.y - at0.y), 1.0);
    // xl = 0.3: the printed form drops X Y: slopes +-0.695 instead of -0.404 and 1.196.
    const dvec2 at3 = sorted(sphere_tangent_slopes_paper(0.3, yl, d));
    const dvec2 ok3 = vector_form_slopes(0.3, yl - d, 1.0);
    EXPECT_GT(std::max(std::abs(at3.x - ok3.x), std::abs(at3.y - ok3.y)), 0.25);
    EXPECT_NEAR(ok3.x, -0.4044, 1e-3);
    EXPECT_NEAR(ok3.y, 1.1956, 1e-3);
    // (1 - X^2)(1 - Y^2) > 0 outside the circle: the sqrt argument is negative, no value,
    // though the tangents exist: beside-above (0.8, 0.8) and below-beside (1.5, -1.5).
    for (dvec2 XY : {dvec2(0.8, 0.8), dvec2(1.5, -1.5)}) {
        EXPECT_TRUE(std::isnan(sphere_tangent_slopes_paper(XY.x, d + XY.y, d).x));
        const dvec2 ok = vector_form_slopes(XY.x, XY.y, 1.0);
        EXPECT_TRUE(std::isfinite(ok.x) && std::isfinite(ok.y));
    }
}

TEST(SphereTangency, SlopeFormIsSingularAtXEqualsRTheVectorFormIsNot) {
    const double r = 0.5, X = r, Y = -1.5;
    const dvec2 k = sphere_tangent_slopes(X, Y, r);
    EXPECT_TRUE(std::isinf(k.x) || std::isinf(k.y));  // the vertical tangent
    EXPECT_TRUE(std::isnan(k.x) || std::isnan(k.y));  // the other one: 0/0 in this form
    dvec3 tp, tm;
    sphere_tangent_points({X, Y, 0}, {0, 0, 0}, r, {1, 0, 0}, tp, tm);
    for (dvec3 T : {tp, tm}) {
        EXPECT_TRUE(std::isfinite(T.x) && std::isfinite(T.y));
        EXPECT_NEAR(glm::length(T), r, 1e-15);
    }
    // One tangent point is (r, 0): the vertical line x = r; the other has the conjugate form's
    // slope (Y^2 - r^2)/(2 X Y).
    const dvec3 vertical = std::abs(tp.x - X) < std::abs(tm.x - X) ? tp : tm;
    const dvec3 other = vertical == tp ? tm : tp;
    EXPECT_NEAR(vertical.x, X, 1e-15);
    EXPECT_NEAR(vertical.y, 0.0, 1e-15);
    EXPECT_NEAR((other.y - Y) / (other.x - X), (Y * Y - r * r) / (2 * X * Y), 1e-13);
}

// ---- the paper's model ----

TEST(SpherePaperModel, VirtualLightIsTheLightMirroredInTheTangencyPlane) {
    std::mt19937_64 g(3);
    for (int k = 0; k < 200; ++k) {
        const RandomScene s = random_scene(g);
        const TangencyCircle tc = sphere_tangency(s.L, s.C, s.r);
        const dvec3 a = sphere_virtual_light_paper(s.L, s.C, s.r);
        const dvec3 b = mirror_virtual_light(s.L, tc.center, tc.normal);
        EXPECT_LT(glm::length(a - b) / glm::length(s.L - s.C), 1e-14);
    }
}

// Light straight below the center: the circle formulas with d -> yc - r^2/D and r -> rt.
TEST(SpherePaperModel, StraightBelowIsTheCircleOfTheTangencyDisc) {
    const dvec3 C{0.4, 2.0, -0.3}, L{0.4, 0.8, -0.3};
    const double r = 0.5, D = 1.2;
    const dvec3 P{C.x, C.y - r * r / D, C.z};
    const double rt = r * std::sqrt(D * D - r * r) / D;
    const TangencyCircle tc = sphere_tangency(L, C, r);
    EXPECT_NEAR(tc.radius, rt, 1e-15);
    EXPECT_NEAR(glm::length(tc.center - P), 0.0, 1e-15);
    for (int i = -40; i <= 40; ++i)
        for (int j = -40; j <= 40; ++j) {
            const dvec3 F{C.x + 0.05 * i, 0, C.z + 0.05 * j};
            EXPECT_NEAR(sphere_irradiance_paper(F, L, 1.5, C, r, 0.9),
                        circle_irradiance_exact(F, L, 1.5, P, {0, -1, 0}, rt, 0.9), 1e-12);
        }
    const glm::dvec3 patch = circle_patch_paper(L, P, rt);  // (xs, zs, r1)
    const SpherePatchPaper sp = sphere_patch_paper(L, C, r, 64);
    ASSERT_TRUE(sp.bounded);
    ASSERT_EQ(sp.boundary.size(), 64u);
    EXPECT_NEAR(sp.center.x, patch.x, 1e-12);
    EXPECT_NEAR(sp.center.z, patch.y, 1e-12);
    for (const dvec3& q : sp.boundary) {
        EXPECT_EQ(q.y, 0.0);
        EXPECT_NEAR(std::hypot(q.x - patch.x, q.z - patch.y), patch.z, 1e-12);
    }
}

TEST(SpherePaperModel, PatchIsUnboundedWhenTheTangencyDiscTurnsUp) {
    // The light beside the sphere, at its height: the tangency plane is vertical, rays from
    // L'_paper through its upper half go up.
    const SpherePatchPaper sp = sphere_patch_paper({1.5, 2, 0}, {0, 2, 0}, 0.5, 64);
    EXPECT_FALSE(sp.bounded);
    EXPECT_GT(sp.boundary.size(), 0u);
    EXPECT_LT(sp.boundary.size(), 64u);
    // Offset but below: an ellipse, every point hit.
    const SpherePatchPaper e = sphere_patch_paper({0.3, 1.0, 0.1}, {0, 2, 0}, 0.5, 64);
    EXPECT_TRUE(e.bounded);
    EXPECT_EQ(e.boundary.size(), 64u);
}

// ---- the exact model ----

TEST(SphereExact, LawOfReflectionHoldsAtS) {
    std::mt19937_64 g(4);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    int found = 0;
    for (int k = 0; k < 300; ++k) {
        const RandomScene s = random_scene(g);
        for (int q = 0; q < 20; ++q) {
            const double ext = (q % 2 ? 3.0 : 30.0) * s.r;
            const dvec3 F{s.C.x + ext * U(g), 0.0, s.C.z + ext * U(g)};
            const SphereReflection res = sphere_reflection_point(F, s.L, s.C, s.r);
            if (!res.found) continue;
            ++found;
            const dvec3 m = (res.S - s.C) / s.r;
            const dvec3 uL = glm::normalize(s.L - res.S), uF = glm::normalize(F - res.S);
            EXPECT_LT(std::abs(glm::length(res.S - s.C) - s.r) / s.r, 1e-14);
            EXPECT_GT(glm::dot(uL, m), 0.0);  // both on the outer side: S faces them
            EXPECT_GT(glm::dot(uF, m), 0.0);
            EXPECT_LT(std::abs(glm::dot(uL, m) - glm::dot(uF, m)), 1e-10);   // angle in = out
            EXPECT_LT(std::abs(glm::dot(glm::cross(uL, uF), m)), 1e-10);    // coplanar
            EXPECT_LT(glm::length(uL + uF - 2.0 * glm::dot(uL, m) * m), 1e-10);  // mirrored
        }
    }
    EXPECT_GT(found, 3000);
}

// Where the floor is hit by the ray that leaves L in direction d, reflected once by the sphere.
bool trace_to_floor(dvec3 L, dvec3 C, double r, dvec3 d, dvec2& out) {
    const dvec3 oc = L - C;
    const double b = glm::dot(oc, d);
    const dvec3 h = oc - b * d;
    const double disc = r * r - glm::dot(h, h);
    if (disc < 0.0 || b >= 0.0) return false;
    const double t = (glm::dot(oc, oc) - r * r) / (-b + std::sqrt(disc));
    const dvec3 P = oc + t * d, m = P / r, o = d - 2.0 * glm::dot(d, m) * m;
    if (o.y >= 0.0) return false;
    const double s = -(P.y + C.y) / o.y;
    out = {P.x + C.x + s * o.x, P.z + C.z + s * o.z};
    return true;
}

// E = R I dOmega/dA: the Jacobian of the map from directions at L to floor points, by central
// differences. Step 1e-7 rad: the truncation error goes as h^2 (1e-5 at h = 1e-5 near grazing,
// cos_i ~ 0.1), rounding as 1e-16/h; at 1e-7 the worst measured difference is 2.7e-9.
TEST(SphereExact, IrradianceMatchesFiniteDifferenceJacobian) {
    std::mt19937_64 g(5);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    int checked = 0;
    double worst = 0.0;
    for (int k = 0; k < 300 && checked < 2000; ++k) {
        const RandomScene s = random_scene(g);
        for (int q = 0; q < 20; ++q) {
            const dvec3 F{s.C.x + 6 * s.r * U(g), 0.0, s.C.z + 6 * s.r * U(g)};
            const SphereReflection res = sphere_reflection_point(F, s.L, s.C, s.r);
            const double E = sphere_irradiance_exact(F, s.L, 1.0, s.C, s.r, 1.0);
            if (!res.found || E <= 0.0) continue;
            const dvec3 d0 = glm::normalize(res.S - s.L);
            // Not within a few degrees of grazing, where the map's derivatives blow up.
            if (glm::dot(-d0, (res.S - s.C) / s.r) < 0.1) continue;
            const dvec3 e1 = glm::normalize(glm::cross(d0, std::abs(d0.x) < 0.5 ? dvec3(1, 0, 0)
                                                                             : dvec3(0, 1, 0)));
            const dvec3 e2 = glm::cross(d0, e1);
            const double h = 1e-7;
            dvec2 p[4];
            bool ok = true;
            const dvec3 dirs[4] = {d0 + h * e1, d0 - h * e1, d0 + h * e2, d0 - h * e2};
            for (int i = 0; i < 4; ++i) ok &= trace_to_floor(s.L, s.C, s.r, glm::normalize(dirs[i]), p[i]);
            if (!ok) continue;
            const dvec2 du = (p[0] - p[1]) / (2 * h), dv = (p[2] - p[3]) / (2 * h);
            const double E_fd = 1.0 / std::abs(du.x * dv.y - du.y * dv.x);
            worst = std::max(worst, rel(E, E_fd));
            EXPECT_LT(rel(E, E_fd), 2e-8) << "L " << s.L.x << "," << s.L.y << "," << s.L.z;
            ++checked;
        }
    }
    std::printf("    %d points, worst relative difference %.2e\n", checked, worst);
    EXPECT_GT(checked, 1000);
}

// r -> infinity with the sphere's bottom fixed at height 2: a horizontal planar mirror at y = 2,
// E -> R I cos(theta)/|F - L'|^2, i.e. R I/(s + t)^2 times the floor's cosine. The sphere's
// curvature changes E by O(s t/(r (s + t))), so the difference must shrink like 1/r.
TEST(SphereExact, LargeRadiusApproachesThePlanarMirror) {
    const dvec3 L{0.3, 1.0, 0.2}, Lv{0.3, 3.0, 0.2};
    double prev = 1.0;
    for (double r : {1e2, 1e4, 1e6}) {
        const dvec3 C{0, 2 + r, 0};
        double worst = 0.0;
        for (int i = -10; i <= 10; ++i)
            for (int j = -10; j <= 10; ++j) {
                const dvec3 F{0.3 * i, 0, 0.3 * j};
                worst = std::max(worst, rel(sphere_irradiance_exact(F, L, 1.0, C, r, 0.8),
                                            0.8 * point_irradiance(F, Lv, 1.0)));
            }
        EXPECT_LT(worst, 10.0 / r) << r;  // measured 6.95/r at all three radii
        EXPECT_LT(worst, prev);
        prev = worst;
    }
}

TEST(SphereExact, StraightBelowIsRotationallySymmetricAndCollinearIsCovered) {
    const dvec3 C{0, 2, 0}, L{0, 0.8, 0};
    const double r = 0.5;
    // F exactly under L and C: phi = 0, S is the sphere's lowest point.
    const SphereReflection s0 = sphere_reflection_point({0, 0, 0}, L, C, r);
    ASSERT_TRUE(s0.found);
    EXPECT_NEAR(glm::length(s0.S - dvec3(0, 1.5, 0)), 0.0, 1e-15);
    const double E0 = sphere_irradiance_exact({0, 0, 0}, L, 1.0, C, r, 1.0);
    EXPECT_GT(E0, 0.0);
    // Continuous there (no special case visible).
    EXPECT_LT(rel(sphere_irradiance_exact({1e-9, 0, 0}, L, 1.0, C, r, 1.0), E0), 1e-8);
    for (double rho : {0.1, 1.0, 5.0, 50.0}) {
        const double a = sphere_irradiance_exact({rho, 0, 0}, L, 1.0, C, r, 1.0);
        const double b = sphere_irradiance_exact({0, 0, -rho}, L, 1.0, C, r, 1.0);
        const double c = sphere_irradiance_exact({rho * 0.6, 0, rho * 0.8}, L, 1.0, C, r, 1.0);
        EXPECT_GT(a, 0.0);
        EXPECT_LT(rel(b, a), 1e-12);
        EXPECT_LT(rel(c, a), 1e-12);
    }
    // Far away E falls as 1/rho^3: E(2 rho)/E(rho) -> 1/8.
    const double e1 = sphere_irradiance_exact({1e3, 0, 0}, L, 1.0, C, r, 1.0);
    const double e2 = sphere_irradiance_exact({2e3, 0, 0}, L, 1.0, C, r, 1.0);
    EXPECT_NEAR(e2 / e1, 0.125, 1e-3);
    // phi = pi: the light straight above the sphere, F straight below: in the shadow.
    EXPECT_FALSE(sphere_reflection_point({0, 0, 0}, {0, 4, 0}, C, r).found);
    EXPECT_EQ(sphere_irradiance_exact({0, 0, 0}, {0, 4, 0}, 1.0, C, r, 1.0), 0.0);
}

TEST(SphereExact, GoesToZeroAtTheShadowEdge) {
    // Light beside the sphere at its height: the floor on the far side lies in the shadow.
    const dvec3 C{0, 2, 0}, L{1.5, 2, 0};
    const double r = 0.5;
    double lit = 0.0, dark = -10.0;  // along z = 0, x from 0 (lit) to -10 (shadow)
    ASSERT_TRUE(sphere_reflection_point({lit, 0, 0}, L, C, r).found);
    ASSERT_FALSE(sphere_reflection_point({dark, 0, 0}, L, C, r).found);
    for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lit + dark);
        (sphere_reflection_point({mid, 0, 0}, L, C, r).found ? lit : dark) = mid;
    }
    const double inside = sphere_irradiance_exact({lit, 0, 0}, L, 1.0, C, r, 1.0);
    const double near = sphere_irradiance_exact({lit + 0.01, 0, 0}, L, 1.0, C, r, 1.0);
    const double mid = sphere_irradiance_exact({lit + 0.5, 0, 0}, L, 1.0, C, r, 1.0);
    EXPECT_TRUE(std::isfinite(inside));
    EXPECT_LT(inside, 1e-5 * mid);  // zero at the edge ...
    EXPECT_LT(near, mid);           // ... rising smoothly away from it
    EXPECT_EQ(sphere_irradiance_exact({dark, 0, 0}, L, 1.0, C, r, 1.0), 0.0);
}

TEST(SphereExact, NeverNaNOverDegenerateSweeps) {
    std::vector<std::pair<dvec3, dvec3>> lc;  // (L, C) pairs, r = 0.5
    lc.push_back({{0, 0.8, 0}, {0, 2, 0}});          // straight below
    lc.push_back({{0, 4, 0}, {0, 2, 0}});            // straight above
    lc.push_back({{1.5, 2, 0}, {0, 2, 0}});          // beside
    lc.push_back({{0.5 + 1e-12, 2, 0}, {0, 2, 0}});  // on the surface, barely outside
    lc.push_back({{0, 1e-9, 0}, {0, 0.5, 0}});       // sphere on the floor, light at the floor
    lc.push_back({{0, 0.0, 0}, {0, 2, 0}});          // light in the floor: nothing
    lc.push_back({{1000.3, 1, 1000.1}, {1000, 2, 1000}});  // large coordinates
    const double r = 0.5;
    for (auto [L, C] : lc)
        for (int i = -200; i <= 200; ++i)
            for (double scale : {1e-9, 1e-3, 0.02, 1.0, 5.0, 1e3 / 200}) {
                for (int axis = 0; axis < 3; ++axis) {
                    const double u = i * scale;
                    const dvec3 F = axis == 0   ? dvec3(C.x + u, 0, C.z)
                                    : axis == 1 ? dvec3(C.x, 0, C.z + u)
                                                : dvec3(C.x + u, 0, C.z + 0.7 * u);
                    const double e = sphere_irradiance_exact(F, L, 1.0, C, r, 1.0);
                    ASSERT_TRUE(std::isfinite(e) && e >= 0.0) << F.x << " " << F.z;
                    // The GLSL's float32 on the same sweep: SphereExactGlsl_GL.NeverNaNOverDegenerateSweeps.
                }
            }
    // F inside the sphere (it touches the floor at its foot) and at the foot point itself.
    EXPECT_EQ(sphere_irradiance_exact({0, 0, 0}, {0, 1e-9, 0.7}, 1.0, {0, 0.5, 0}, 0.5, 1.0), 0.0);
    EXPECT_EQ(sphere_irradiance_exact({0, 0.5, 0}, {1, 1, 0}, 1.0, {0, 0.5, 0}, 0.5, 1.0), 0.0);
}

}  // namespace
