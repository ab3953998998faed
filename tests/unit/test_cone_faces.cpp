// The cone's concave face (docs/physics.md "Concave faces"): the reflection points against a ray
// traced through the law of reflection, the irradiance against a finite-difference Jacobian of the
// traced ray map (a route that shares nothing with the closed form but the geometry), r0 = r1
// against the cylinder's inner face, the map against photons (chi^2 and total power), and the
// self-occlusion rule.
#include "reference/circle.hpp"
#include "reference/cone.hpp"
#include "reference/cone_faces.hpp"
#include "reference/cylinder_faces.hpp"
#include "reference/floor_map.hpp"
#include "reference/fresnel.hpp"
#include "reference/occlusion.hpp"
#include "reference/photon_tracer.hpp"
#include "reference/reach.hpp"
#include "scene.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <optional>

namespace srefl {
namespace {

struct Frustum {
    glm::dvec3 C, axis;
    double r0, r1, h;
};

// A lamp shade: wide at the bottom, the bulb inside.
const Frustum kShade{{0.0, 1.2, 0.0}, {0.0, 1.0, 0.0}, 0.55, 0.25, 0.6};
const glm::dvec3 kBulb{0.15, 1.15, 0.08};
// A cup standing on the floor, opening upward, lit from outside over its rim.
const Frustum kCup{{0.0, 0.3, 0.0}, {0.0, 1.0, 0.0}, 0.6, 0.9, 0.6};
const glm::dvec3 kCupLight{1.7, 1.4, 0.4};
// A tilted frustum, lit from outside.
const Frustum kTilted{{0.2, 1.0, -0.1}, glm::normalize(glm::dvec3(0.4, 1.0, 0.25)), 0.3, 0.7, 0.8};
const glm::dvec3 kTiltedLight{1.6, 2.1, 0.9};

// The ray L + t d at its crossing of the side surface nearest to t_near, reflected, to the floor:
// (x, z); the face it meets is that crossing's.
std::optional<glm::dvec2> traced_floor_point(const Frustum& c, glm::dvec3 L, glm::dvec3 d, double t_near) {
    double t[2];
    const int n = ref::cone_line_roots(L, d, c.C, c.axis, c.r0, c.r1, c.h, t);
    if (n == 0) return std::nullopt;
    double best = t[0];
    for (int k = 1; k < n; ++k)
        if (std::abs(t[k] - t_near) < std::abs(best - t_near)) best = t[k];
    const glm::dvec3 S = L + best * d;
    const glm::dvec3 m = ref::cone_normal_at(S, c.C, c.axis, c.r0, c.r1, c.h);
    const glm::dvec3 out = d - 2.0 * glm::dot(d, m) * m;
    if (!(out.y < 0.0)) return std::nullopt;
    const glm::dvec3 F = S - (S.y / out.y) * out;
    return glm::dvec2(F.x, F.z);
}

// E on the floor of one path by the Jacobian of the map from the light's direction to the floor
// point: E = R I / |det d(F_x, F_z)/d(theta_1, theta_2)|, central differences.
std::optional<double> jacobian_irradiance(const Frustum& c, glm::dvec3 L, glm::dvec3 S, double I, double R) {
    const glm::dvec3 d0 = glm::normalize(S - L);
    const double t0 = glm::length(S - L);
    const glm::dvec3 helper = std::abs(d0.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 e1 = glm::normalize(glm::cross(d0, helper)), e2 = glm::cross(d0, e1);
    const double eps = 1e-7;
    std::optional<glm::dvec2> p[4] = {traced_floor_point(c, L, glm::normalize(d0 + eps * e1), t0),
                                      traced_floor_point(c, L, glm::normalize(d0 - eps * e1), t0),
                                      traced_floor_point(c, L, glm::normalize(d0 + eps * e2), t0),
                                      traced_floor_point(c, L, glm::normalize(d0 - eps * e2), t0)};
    for (const auto& q : p)
        if (!q) return std::nullopt;
    const glm::dvec2 da = (*p[0] - *p[1]) / (2 * eps), db = (*p[2] - *p[3]) / (2 * eps);
    return R * I / std::abs(da.x * db.y - da.y * db.x);
}

struct Case {
    const char* name;
    Frustum c;
    glm::dvec3 L;
    double x0, z0, x1, z1;
};

const Case kCases[] = {
    {"shade", kShade, kBulb, -2.0, -2.0, 2.0, 2.0},
    {"cup", kCup, kCupLight, -0.9, -0.9, 0.9, 0.9},
    {"tilted", kTilted, kTiltedLight, -1.5, -1.5, 2.0, 2.0},
};

TEST(ConeFaces, PathsObeyTheLawOfReflectionAndLandOnF) {
    for (const Case& k : kCases) {
        SCOPED_TRACE(k.name);
        int inner_paths = 0, max_paths = 0;
        for (int i = 0; i < 21; ++i)
            for (int j = 0; j < 21; ++j) {
                const glm::dvec3 F{k.x0 + (k.x1 - k.x0) * i / 20.0, 0.0, k.z0 + (k.z1 - k.z0) * j / 20.0};
                ref::ConePath p[ref::kConeMaxPaths];
                const int n = ref::cone_paths(F, k.L, k.c.C, k.c.axis, k.c.r0, k.c.r1, k.c.h, p);
                max_paths = std::max(max_paths, n);
                for (int q = 0; q < n; ++q) {
                    inner_paths += p[q].inner;
                    const auto back = traced_floor_point(k.c, k.L, glm::normalize(p[q].S - k.L), glm::length(p[q].S - k.L));
                    ASSERT_TRUE(back.has_value());
                    // The traced ray lands on F to the solver's rounding (bisection to the last bit of phi).
                    EXPECT_NEAR(back->x, F.x, 1e-8);
                    EXPECT_NEAR(back->y, F.z, 1e-8);
                    // The face is the one the ray meets: from inside for the inner face.
                    const glm::dvec3 d = glm::normalize(p[q].S - k.L);
                    EXPECT_EQ(glm::dot(d, p[q].n) > 0.0, p[q].inner);
                }
            }
        EXPECT_GT(inner_paths, 50);
        EXPECT_GE(max_paths, 2);
    }
}

TEST(ConeFaces, FindsEveryRootOfADenseScan) {
    // An independent count: g sampled at 4000 azimuths around the whole circle (off the solver's
    // windows and steps), each sign change bisected and kept as cone_paths keeps a root. The
    // solver must find every one (it may find more: a pair closer than the dense step).
    int dense_total = 0, missing = 0;
    for (const Case& k : kCases) {
        const ref::ConeResidualFrame fr = ref::cone_residual_frame(k.c.axis, k.c.r0, k.c.r1, k.c.h);
        for (int i = 0; i < 10; ++i)
            for (int j = 0; j < 10; ++j) {
                const glm::dvec3 F{k.x0 + (k.x1 - k.x0) * (i + 0.43) / 10, 0.0, k.z0 + (k.z1 - k.z0) * (j + 0.29) / 10};
                auto at = [&](double phi) { return ref::cone_residual(phi, fr, F, k.L, k.c.C, k.c.axis, k.c.r0, k.c.r1, k.c.h); };
                constexpr int M = 4000;
                const double start = 1.234e-4;
                int dense = 0;
                double prev = at(start).g;
                for (int m = 1; m <= M; ++m) {
                    double hi = start + 2.0 * M_PI * m / M, lo = hi - 2.0 * M_PI / M;
                    const double cur = at(hi).g;
                    if ((cur > 0.0) != (prev > 0.0)) {
                        double glo = prev;
                        for (int it = 0; it < 60; ++it) {
                            const double mid = 0.5 * (lo + hi), gm = at(mid).g;
                            ((gm > 0.0) == (glo > 0.0) ? lo : hi) = mid;
                            if ((gm > 0.0) == (glo > 0.0)) glo = gm;
                        }
                        const ref::ConeResidual r = at(0.5 * (lo + hi));
                        const double radius = k.c.r0 + (k.c.r1 - k.c.r0) * r.along;
                        if (((r.a > 0.0 && r.b > 0.0) || (r.a < 0.0 && r.b < 0.0)) && r.along >= 0.0 && r.along <= 1.0 &&
                            radius > 0.0)
                            ++dense;
                    }
                    prev = cur;
                }
                ref::ConePath p[ref::kConeMaxPaths];
                const int n = ref::cone_paths(F, k.L, k.c.C, k.c.axis, k.c.r0, k.c.r1, k.c.h, p);
                dense_total += dense;
                missing += std::max(0, dense - n);
            }
    }
    EXPECT_GT(dense_total, 200);
    EXPECT_EQ(missing, 0);
}

TEST(ConeFaces, OuterRootIsTheConvexSolversPoint) {
    int compared = 0;
    for (const Case& k : kCases) {
        for (int i = 0; i < 21; ++i)
            for (int j = 0; j < 21; ++j) {
                const glm::dvec3 F{k.x0 + (k.x1 - k.x0) * i / 20.0, 0.0, k.z0 + (k.z1 - k.z0) * j / 20.0};
                const ref::ConeReflection c = ref::cone_reflection_point(F, k.L, k.c.C, k.c.axis, k.c.r0, k.c.r1, k.c.h);
                ref::ConePath p[ref::kConeMaxPaths];
                const int n = ref::cone_paths(F, k.L, k.c.C, k.c.axis, k.c.r0, k.c.r1, k.c.h, p);
                int outer = 0;
                for (int q = 0; q < n; ++q)
                    if (!p[q].inner) {
                        ++outer;
                        if (c.found && outer == 1) {
                            EXPECT_NEAR(glm::length(p[q].S - c.S), 0.0, 1e-9);
                            ++compared;
                        }
                    }
                EXPECT_EQ(outer > 0, c.found) << k.name << " " << F.x << " " << F.z;
            }
    }
    EXPECT_GT(compared, 50);
}

TEST(ConeFaces, InnerIrradianceMatchesTheFiniteDifferenceJacobian) {
    const double I = 3.0, R = 0.9;
    double worst_all = 0.0;
    for (const Case& k : kCases) {
        int checked = 0;
        double worst = 0.0;
        for (int i = 0; i < 25; ++i)
            for (int j = 0; j < 25; ++j) {
                const glm::dvec3 F{k.x0 + (k.x1 - k.x0) * (i + 0.37) / 25.0, 0.0,
                                   k.z0 + (k.z1 - k.z0) * (j + 0.61) / 25.0};
                ref::ConePath p[ref::kConeMaxPaths];
                const int n = ref::cone_paths(F, k.L, k.c.C, k.c.axis, k.c.r0, k.c.r1, k.c.h, p);
                double sum = 0.0;
                for (int q = 0; q < n; ++q) {
                    const double e = ref::cone_path_irradiance(p[q], F, {0, 1, 0}, k.L, I, R);
                    if (p[q].inner) sum += e;
                    const auto fd = jacobian_irradiance(k.c, k.L, p[q].S, I, R);
                    // A difference quotient that straddles a rim or a fold is not the limit.
                    if (!fd || !(*fd < 1e3 * R * I)) continue;
                    worst = std::max(worst, std::abs(e - *fd) / *fd);
                    ++checked;
                }
                // The inner face's sum is cone_inner_irradiance's (no occlusion: every inner path).
                EXPECT_DOUBLE_EQ(ref::cone_inner_irradiance(F, {0, 1, 0}, k.L, I, k.c.C, k.c.axis, k.c.r0, k.c.r1,
                                                            k.c.h, R, false),
                                 sum);
            }
        std::printf("[ FD       ] %s: %d paths, worst relative error %.2e\n", k.name, checked, worst);
        EXPECT_GT(checked, 100) << k.name;
        worst_all = std::max(worst_all, worst);
    }
    // Central differences at 1e-7: rounding ~1e-16/1e-7 = 1e-9 of F's size; the truncation goes as
    // eps^2 and is largest on the cup near its folds (the worst point 4.9e-4 at eps 1e-6, 4.4e-5 at
    // 3e-7, 4.8e-6 at 1e-7: the quotients converge to the formula). 2e-5 leaves room for both; a
    // turned sign or a missing term is off by O(1).
    EXPECT_LT(worst_all, 2e-5);
}

TEST(ConeFaces, EqualRadiiAreTheCylindersInnerFace) {
    // r0 = r1: the frustum is the cylinder, its inner face's paths and E the cylinder's.
    const glm::dvec3 C{0.0, 0.25, 0.0}, axis{0.0, 1.0, 0.0};
    const double r = 1.0, h = 0.5;
    double worst = 0.0;
    int compared = 0;
    for (const glm::dvec3 L : {glm::dvec3(2.5, 1.2, 0.7), glm::dvec3(0.2, 0.3, -0.1)})
        for (bool occ : {false, true})
            for (int i = 0; i < 23; ++i)
                for (int j = 0; j < 23; ++j) {
                    const glm::dvec3 F{-1.5 + 3.0 * (i + 0.3) / 23, 0.0, -1.5 + 3.0 * (j + 0.7) / 23};
                    int pc = 0, pk = 0;
                    const double ec = ref::cylinder_inner_irradiance(F, {0, 1, 0}, L, 1.0, C, axis, r, h, 0.9, occ, &pc);
                    const double ek = ref::cone_inner_irradiance(F, {0, 1, 0}, L, 1.0, C, axis, r, r, h, 0.9, occ, &pk);
                    EXPECT_EQ(pc, pk) << F.x << " " << F.z;
                    if (ec > 0.0) worst = std::max(worst, std::abs(ek - ec) / ec), ++compared;
                    else EXPECT_EQ(ek, 0.0);
                }
    std::printf("[ r0 = r1  ] %d points, worst relative difference %.2e\n", compared, worst);
    EXPECT_GT(compared, 300);
    // Both bisect to the last bit of phi: E agrees to ~1e-12 except where it is steep near a
    // fold (E ~ 1/sqrt of the distance): 1e-6.
    EXPECT_LT(worst, 1e-6);
}

// The half-angle's limits, the inner face's map (rel-L1 over a 30 x 30 grid of floor points, the
// catalog's concave_cone_* cases): beta = 1e-6 rad against the cylinder of the mean radius, and
// beta = 90 degrees - 1e-6 rad (a flat ring facing down) against the flat mirror's ring, the disc
// of the outer radius less the disc of the inner one (one plane: the same E where lit).
TEST(ConeFaces, HalfAngleLimits) {
    const glm::dvec3 axis{0.0, 1.0, 0.0};
    for (bool occ : {false, true}) {
        double diff = 0.0, sum = 0.0;
        const glm::dvec3 C{0.0, 0.25, 0.0}, L{1.6, 1.1, 0.3};
        const double h = 0.5, r0 = 1.0, r1 = 1.0 + 0.5e-6;  // tan(beta) = 1e-6
        for (int i = 0; i < 30; ++i)
            for (int j = 0; j < 30; ++j) {
                const glm::dvec3 F{-1.2 + 2.4 * (i + 0.5) / 30, 0.0, -1.2 + 2.4 * (j + 0.5) / 30};
                const double ec =
                    ref::cylinder_inner_irradiance(F, {0, 1, 0}, L, 1.0, C, axis, 0.5 * (r0 + r1), h, 1.0, occ);
                const double ek = ref::cone_inner_irradiance(F, {0, 1, 0}, L, 1.0, C, axis, r0, r1, h, 1.0, occ);
                diff += std::abs(ek - ec), sum += ec;
            }
        std::printf("[ limits   ] half-angle 1e-6 rad against the cylinder%s: rel-L1 %.2e\n", occ ? " (occlusion)" : "",
                    diff / sum);
        ASSERT_GT(sum, 0.0);
        // E moves by ~beta relative (the surface's tilt) away from the folds; a fold's 1/sqrt
        // moves by ~beta r and a grid point within that of it changes by more: 1e-4.
        EXPECT_LT(diff / sum, 1e-4);
    }
    for (bool occ : {false, true}) {
        double diff = 0.0, sum = 0.0;
        const glm::dvec3 C{0.0, 1.0, 0.0}, L{0.2, 0.5, 0.1};
        const double r0 = 1.5, r1 = 0.3, h = 1.2e-6;  // narrowing upward: the inner face faces down
        for (int i = 0; i < 30; ++i)
            for (int j = 0; j < 30; ++j) {
                const glm::dvec3 F{-4.0 + 8.0 * (i + 0.5) / 30, 0.0, -4.0 + 8.0 * (j + 0.5) / 30};
                const double ed = ref::circle_irradiance_exact_at(F, {0, 1, 0}, L, 1.0, C, axis, r0, 1.0) -
                                  ref::circle_irradiance_exact_at(F, {0, 1, 0}, L, 1.0, C, axis, r1, 1.0);
                const double ek = ref::cone_inner_irradiance(F, {0, 1, 0}, L, 1.0, C, axis, r0, r1, h, 1.0, occ);
                diff += std::abs(ek - ed), sum += ed;
            }
        std::printf("[ limits   ] half-angle 90 deg - 1e-6 rad against the flat ring%s: rel-L1 %.2e\n",
                    occ ? " (occlusion)" : "", diff / sum);
        ASSERT_GT(sum, 0.0);
        // The ring's tilt of 1e-6 rad moves E by ~1e-6 relative and its rims by ~1e-6 of the path:
        // 1e-4 leaves room for a grid point that falls between the two rims.
        EXPECT_LT(diff / sum, 1e-4);
    }
}

Scene cone_scene(const Frustum& c, Side side, bool occlusion, glm::dvec3 L) {
    Scene s;
    Light l;
    l.position = L;
    l.intensity = 1.0;
    s.lights = {l};
    Object o;
    o.type = ObjectType::cone;
    o.center = c.C;
    o.axis = c.axis;
    o.normal = c.axis;
    o.radius = c.r0;
    o.radius1 = c.r1;
    o.height = c.h;
    o.side = side;
    s.objects = {o};
    s.occlusion = occlusion;
    return s;
}

TEST(ConeFaces, BothIsOuterPlusInner) {
    for (bool occ : {false, true})
        for (int i = 0; i < 40; ++i) {
            const glm::dvec3 F{-2.0 + 0.1 * i, 0.0, 0.9 - 0.05 * i};
            const double both = ref::floor_irradiance(cone_scene(kCup, Side::both, occ, kCupLight), Method::exact, F);
            const double outer = ref::floor_irradiance(cone_scene(kCup, Side::outer, occ, kCupLight), Method::exact, F);
            const double inner = ref::floor_irradiance(cone_scene(kCup, Side::inner, occ, kCupLight), Method::exact, F);
            EXPECT_DOUBLE_EQ(both, outer + inner) << F.x << " " << F.z;
        }
}

TEST(ConeFaces, OwnWallBlocksALowRingsInside) {
    // A ring-like cone on the floor lit from outside: below its rim every path into its inside
    // crosses the wall, so with occlusion the inside is dark (without, it is lit); from above the
    // rim the inside is lit over the rim, less than without occlusion.
    const Frustum ring{{0.0, 0.2, 0.0}, {0.0, 1.0, 0.0}, 1.0, 0.85, 0.4};
    for (const glm::dvec3 L : {glm::dvec3(3.0, 0.3, 0.0), glm::dvec3(1.6, 0.47, 0.3)}) {
        double lit_without = 0.0, lit_with = 0.0;
        for (int i = 0; i < 15; ++i)
            for (int j = 0; j < 15; ++j) {
                const glm::dvec3 F{-0.9 + 0.12 * i, 0.0, -0.6 + 0.085 * j};
                if (glm::length(F) > 0.8) continue;
                lit_without += ref::floor_irradiance(cone_scene(ring, Side::inner, false, L), Method::exact, F);
                lit_with += ref::floor_irradiance(cone_scene(ring, Side::inner, true, L), Method::exact, F);
            }
        std::printf("[ own wall ] light at height %g: inside lit %.4g without occlusion, %.4g with\n", L.y, lit_without,
                    lit_with);
        EXPECT_GT(lit_without, 0.0);
        if (L.y < 0.4) {
            EXPECT_EQ(lit_with, 0.0);
        } else {
            EXPECT_GT(lit_with, 0.0);
            EXPECT_LT(lit_with, lit_without);
        }
    }
}

TEST(ConeFaces, OtherObjectsBlockEachPath) {
    // A disc under the bulb inside the shade: each inner path whose legs cross it is dropped (and
    // only those), path by path; the shade, an inner-faced cone, blocks the disc's light by its
    // side surface as any cone does.
    Scene s = cone_scene(kShade, Side::inner, true, kBulb);
    Object disc;
    disc.type = ObjectType::circle;
    disc.center = {0.1, 1.0, 0.05}, disc.normal = {0.0, 1.0, 0.0}, disc.radius = 0.12;
    s.objects.push_back(disc);
    int dropped = 0, kept = 0;
    for (int i = 0; i < 25; ++i)
        for (int j = 0; j < 25; ++j) {
            const glm::dvec3 F{-2.0 + 4.0 * (i + 0.5) / 25, 0.0, -2.0 + 4.0 * (j + 0.5) / 25};
            ref::ConePath p[ref::kConeMaxPaths];
            const int n = ref::cone_paths(F, kBulb, kShade.C, kShade.axis, kShade.r0, kShade.r1, kShade.h, p);
            double want = 0.0;
            int lit = 0;
            for (int q = 0; q < n; ++q) {
                if (!p[q].inner || !(p[q].S.y > 0.0)) continue;
                auto own_wall = [&](glm::dvec3 a, glm::dvec3 b) {  // its legs less 1e-4 at both ends
                    return ref::segment_meets_cone(glm::mix(a, b, 1e-4), glm::mix(a, b, 1.0 - 1e-4), kShade.C, kShade.axis,
                                                   kShade.r0, kShade.r1, kShade.h);
                };
                if (own_wall(kBulb, p[q].S) || own_wall(p[q].S, F)) continue;
                const glm::dvec3 Sa = glm::mix(p[q].S, kBulb, ref::kOcclusionEndTrim), Sb = glm::mix(p[q].S, F, ref::kOcclusionEndTrim);
                if (ref::segment_meets_disc(kBulb, Sa, disc.center, disc.normal, disc.radius) ||
                    ref::segment_meets_disc(Sb, F, disc.center, disc.normal, disc.radius)) {
                    ++dropped;
                    continue;
                }
                const double e = ref::cone_path_irradiance(p[q], F, {0, 1, 0}, kBulb, 1.0, 1.0);
                if (e > 0.0) want += e, ++lit, ++kept;
            }
            int got_paths = 0;
            const double got = ref::cone_faces_term(s, 0, s.lights[0], Method::exact, F, {0, 1, 0}, &got_paths);
            EXPECT_EQ(got_paths, lit) << F.x << " " << F.z;
            EXPECT_NEAR(got, want, 1e-12 * want) << F.x << " " << F.z;
        }
    EXPECT_GT(dropped, 20);
    EXPECT_GT(kept, 200);
    // The shade as a blocker: a segment through its side is blocked, one through its open end not.
    EXPECT_TRUE(ref::segment_meets_object({-1.0, 1.2, 0.0}, {1.0, 1.2, 0.0}, s.objects[0]));
    EXPECT_FALSE(ref::segment_meets_object({0.0, 0.5, 0.0}, {0.0, 2.0, 0.0}, s.objects[0]));
}

TEST(ConeFaces, FresnelAtEachPathsOwnAngle) {
    // Glass on the shade's inner face: each path's E times Fresnel's factor at its own incidence
    // (the photon tracer's rule, per photon), not one factor for the receiver.
    Scene glass = cone_scene(kShade, Side::inner, true, kBulb);
    glass.objects[0].fresnel.kind = FresnelKind::complex;
    glass.objects[0].fresnel.n = 1.5;
    int two_paths = 0;
    for (int i = 0; i < 25; ++i)
        for (int j = 0; j < 25; ++j) {
            const glm::dvec3 F{-2.0 + 4.0 * (i + 0.5) / 25, 0.0, -2.0 + 4.0 * (j + 0.5) / 25};
            ref::ConePath p[ref::kConeMaxPaths];
            const int n = ref::cone_paths(F, kBulb, kShade.C, kShade.axis, kShade.r0, kShade.r1, kShade.h, p);
            double want = 0.0;
            int lit = 0;
            for (int q = 0; q < n; ++q) {
                if (!p[q].inner) continue;
                const double e = ref::cone_path_irradiance(p[q], F, {0, 1, 0}, kBulb, 1.0, 1.0);
                const double c = glm::dot(glm::normalize(p[q].S - kBulb), p[q].n);  // > 0 on the inner face
                if (e > 0.0) want += e * ref::fresnel_factor(glass.objects[0].fresnel, c), ++lit;
            }
            two_paths += lit >= 2;
            // The shade's own wall drops some paths: compare where it drops none.
            int got_paths = 0;
            const double got = ref::cone_faces_term(glass, 0, glass.lights[0], Method::exact, F, {0, 1, 0}, &got_paths);
            if (got_paths == lit) {
                EXPECT_NEAR(got, want, 1e-12 * want) << F.x << " " << F.z;
            }
        }
    EXPECT_GT(two_paths, 10);
}

TEST(ConeFaces, NeverCulledWhereTheInnerFaceLights) {
    // The host's reach and culling decisions: a bulb inside the shade reaches the floor, and every
    // floor rectangle that the shade's inner face lights may be touched (a cone's patch is never
    // bounded: patch_outline has none for it).
    const Scene s = cone_scene(kShade, Side::inner, true, kBulb);
    EXPECT_TRUE(ref::reflects(s.lights[0], s.objects[0]));
    int lit = 0;
    for (int i = 0; i < 8; ++i)
        for (int j = 0; j < 8; ++j) {
            const double x0 = -2.0 + 0.5 * i, z0 = -2.0 + 0.5 * j;
            const glm::dvec3 F{x0 + 0.25, 0.0, z0 + 0.25};
            if (!(ref::floor_irradiance(s, Method::exact, F) > 0.0)) continue;
            ++lit;
            EXPECT_TRUE(ref::patch_may_touch(s.lights[0], s.objects[0], false, x0, z0, x0 + 0.5, z0 + 0.5, 0.0));
        }
    EXPECT_GT(lit, 20);
}

TEST(ConeFaces, InsideOfAnInnerConeIsLit) {
    // probe's "0 for a point inside" is the outer face's only: a receiver in the shade is lit.
    const Scene inner = cone_scene(kShade, Side::inner, true, kBulb);
    const glm::dvec3 F{0.0, 1.0, 0.0};
    EXPECT_GT(ref::receiver_irradiance(inner, Method::exact, F, {0, 1, 0}), 0.0);
    const Scene outer = cone_scene(kShade, Side::outer, true, {2.0, 1.0, 0.0});
    EXPECT_EQ(ref::receiver_irradiance(outer, Method::exact, F, {0, 1, 0}), 0.0);
}

// The floor map's pixel means against photons: chi^2 per pixel near 1 where photons are plenty,
// and the total power on the map.
void expect_photons_agree(const Scene& scene, const FloorGrid& grid, long long photons, double max_chi2,
                          const char* name) {
    const Image ref_map = ref::floor_map(scene, Method::exact, grid);
    const Image ph = ref::trace_photons(scene, grid, photons, 7);
    const double area = grid.dx() * grid.dz();
    // Every photon carries the same weight w (one pair, point light, constant R): I Omega R / N / area,
    // Omega the bounding sphere's cone (the whole sphere from inside it).
    const Object& o = scene.objects[0];
    const double D = glm::length(scene.lights[0].position - o.center);
    const double rb = std::hypot(std::max(o.radius, o.radius1), 0.5 * o.height);
    const double k = rb * rb / (D * D);
    const double omega = D > rb ? 2 * M_PI * k / (1 + std::sqrt(1 - k)) : 4 * M_PI;
    const double w = scene.lights[0].intensity * omega * o.reflectance / double(photons) / area;
    double chi2 = 0.0, sum_ref = 0.0, sum_ph = 0.0;
    int n = 0;
    for (int j = 0; j < grid.height; ++j)
        for (int i = 0; i < grid.width; ++i) {
            const double e = ref_map.at(i, j), p = ph.at(i, j);
            sum_ref += e * area, sum_ph += p * area;
            if (e / w < 50) continue;
            chi2 += (p - e) * (p - e) / (e * w);
            ++n;
        }
    const double photons_on_map = sum_ph / (w * area);
    std::printf("[ photons  ] %s: chi2/pixel %.3f over %d pixels, power photons/map %.5f (+-%.5f)\n", name, chi2 / n, n,
                sum_ph / sum_ref, 1.0 / std::sqrt(photons_on_map));
    ASSERT_GT(n, 50);
    EXPECT_LT(chi2 / n, max_chi2) << n << " pixels";
    // Total power: ~photons_on_map Poisson counts, 1/sqrt of them relative; 4 standard deviations.
    EXPECT_NEAR(sum_ph / sum_ref, 1.0, 4.0 / std::sqrt(photons_on_map));
}

TEST(ConeFaces, MapMatchesPhotons) {
    // 16 x 16 pixels (their means near the folds integrated row by row, floor_map.hpp), 2e6
    // photons: >= 50 expected a pixel where compared. The chi^2 bound: its mean over ~250 and ~80
    // pixels has a standard deviation of ~0.09 and ~0.16 at the photon noise alone; 1.5 leaves room for the fold
    // pixels' quadrature (a pixel that holds the caustic's cusps is a few % off: 1/sqrt folds are
    // what the row-by-row means are made for; at 12 x 12 the cup's chi^2 is 3.0).
    expect_photons_agree(cone_scene(kShade, Side::inner, true, kBulb), FloorGrid{-1.0, -1.0, 1.0, 1.0, 16, 16},
                         2'000'000, 1.5, "shade, bulb inside");
    expect_photons_agree(cone_scene(kCup, Side::both, true, kCupLight), FloorGrid{-1.0, -1.0, 1.0, 1.0, 16, 16},
                         2'000'000, 1.5, "cup, both faces, its own wall blocking");
}

}  // namespace
}  // namespace srefl
