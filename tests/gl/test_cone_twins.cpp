// The cone's GLSL functions (glsl/lib/cone_*.glsl) against their double twins (host/reference/cone.hpp),
// in float32 on the GPU (Mesa llvmpipe here) at random floor points, by scene family: the
// half-angle near 0 (a cylinder), ordinary frustums, near 90 degrees (a flat annulus), a cone
// with its apex, and a large radius far from the origin; the reflection point's refinement stop
// against every iteration; then whole GPU floor maps against the double reference's
// (ref::floor_map), the figure docs/physics.md "Cones" states.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "gl/map_pass.hpp"
#include "reference/cone.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

using glm::dvec3;
using srefl::test::GlslInput;

struct Family {
    const char* name;
    double k_min, k_max;  // |r1 - r0|/h = tan(beta), log-uniform
    bool apex;            // r0 = 0 or r1 = 0
    double offset;        // the scene's distance from the origin (the floor points' too)
    double scale;         // the cone's size
    double bound;         // the worst scene's rel-L1 allowed: measured x ~3 (below)
};

// The bound on the worst scene's rel-L1 (pooled over its lit points): about 3x the worst measured
// on llvmpipe (the test prints them; docs/physics.md "Cones" has the table). What is left is the
// grazing incidence's: there the reflection point of a float32 solve moves by ~1e-5 of the path
// (cos_i ~ 1e-3), and a scene whose light mostly grazes the surface pools that.
const Family kFamilies[] = {
    {"near_cylinder", 1e-6, 1e-3, false, 0.0, 1.0, 2.5e-4},
    {"frustum", 0.05, 2.0, false, 0.0, 1.0, 1e-5},
    {"near_annulus", 20.0, 1e3, false, 0.0, 1.0, 1.5e-4},
    {"apex", 0.1, 3.0, true, 0.0, 1.0, 3e-5},
    {"large_offset", 0.05, 2.0, false, 1e3, 30.0, 5e-5},
};

glm::vec4 v4(dvec3 v, double w) { return glm::vec4(float(v.x), float(v.y), float(v.z), float(w)); }
dvec3 d3(glm::vec4 v) { return dvec3(v.x, v.y, v.z); }

struct SceneDraw {
    dvec3 C, a, L;
    double r0, r1, h;
};

// A cone of the family and a light outside it, beside or below it, above the floor; float32
// parameters (what the GPU gets), read back as doubles for the twin.
SceneDraw draw_scene(std::mt19937_64& g, const Family& f) {
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> n;
    SceneDraw s;
    for (;;) {
        s.a = glm::normalize(dvec3(n(g), n(g), n(g)));
        const dvec3 base{f.offset * (2 * u(g) - 1), 0.0, f.offset * (2 * u(g) - 1)};
        s.C = base + dvec3(0.0, f.scale * (1.5 + u(g)), 0.0);
        s.h = f.scale * (0.3 + 1.5 * u(g));
        const double k = f.k_min * std::pow(f.k_max / f.k_min, u(g)) * (u(g) < 0.5 ? 1 : -1);
        const double rmin = f.apex ? 0.0 : f.scale * (0.1 + 0.8 * u(g));
        const double dr = k * s.h;
        s.r0 = dr > 0 ? rmin : rmin - dr, s.r1 = s.r0 + dr;
        if (f.k_min >= 20.0) s.h = std::max(s.h, 1e-3 * f.scale), s.r0 = std::min(s.r0, 3 * f.scale), s.r1 = std::min(s.r1, 3 * f.scale);
        s.L = s.C + f.scale * dvec3(3 * (2 * u(g) - 1), -u(g) * 1.2, 3 * (2 * u(g) - 1));
        // Float32 parameters, read back: the twin sees what the shader sees.
        const glm::vec4 Cf = v4(s.C, s.r0), af = v4(s.a, s.h), Lf = v4(s.L, s.r1);
        s.C = d3(Cf), s.a = d3(af), s.L = d3(Lf), s.r0 = Cf.w, s.h = af.w, s.r1 = Lf.w;
        const dvec3 w = s.L - s.C;
        const double z = glm::dot(w, s.a), q = glm::length(w - z * s.a);
        const double r = s.r0 + (s.r1 - s.r0) * (z / s.h + 0.5);
        if (s.L.y > 0.05 * f.scale && (std::abs(z) > 0.5 * s.h || q > 1.02 * r + 1e-3 * f.scale)) return s;
    }
}

TEST(ConeTwins_GL, FunctionsMatchTheirTwins) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937_64 g(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const dvec3 wall = glm::normalize(dvec3(0.3, 1.0, -0.2));
    constexpr int kScenes = 16, kPoints = 512;
    // Every family's scenes in one batch (one program a function).
    std::vector<SceneDraw> scenes;
    std::vector<GlslInput> in;
    std::vector<dvec3> F;
    for (const Family& f : kFamilies)
        for (int scene = 0; scene < kScenes; ++scene) {
            const SceneDraw s = draw_scene(g, f);
            scenes.push_back(s);
            const dvec3 base{s.C.x, 0.0, s.C.z};
            for (int i = 0; i < kPoints; ++i) {
                const glm::vec4 pf = v4(base + 6.0 * f.scale * dvec3(u(g), 0.0, u(g)), 0.0);
                F.push_back(d3(pf));
                in.push_back({pf, v4(s.L, s.r1), v4(s.C, s.r0), v4(s.a, s.h)});
            }
        }
    const char* lib = "lib/cone_irradiance_exact.glsl";
    const auto E = srefl::test::eval_glsl_at_points(
        "srefl_cone_irradiance_exact(in0.xyz, in1.xyz, 1.0, in2.xyz, in3.xyz, in2.w, in1.w, in3.w, 1.0)", {lib}, in);
    const auto Eat = srefl::test::eval_glsl_at_points(
        "srefl_cone_irradiance_exact_at(in0.xyz, normalize(vec3(0.3, 1.0, -0.2)), in1.xyz, 1.0, in2.xyz, in3.xyz, "
        "in2.w, in1.w, in3.w, 1.0)",
        {lib}, in);
    const auto S = srefl::test::eval_glsl_at_points(
        "srefl_cone_reflection_point(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in2.w, in1.w, in3.w)", {lib}, in);
    size_t i = 0, n = 0;
    for (const Family& f : kFamilies) {
        double worst = 0.0, worst_at = 0.0, worst_flips = 0.0, worst_S = 0.0;
        int lit_scenes = 0;
        for (int scene = 0; scene < kScenes; ++scene, ++n) {
            const SceneDraw& s = scenes[n];
            double d = 0, sum = 0, d_at = 0, sum_at = 0;
            int flips = 0;
            for (int p = 0; p < kPoints; ++p, ++i) {
                const double ref = srefl::ref::cone_irradiance_exact(F[i], s.L, 1.0, s.C, s.a, s.r0, s.r1, s.h, 1.0);
                const double ref_at =
                    srefl::ref::cone_irradiance_exact_at(F[i], wall, s.L, 1.0, s.C, s.a, s.r0, s.r1, s.h, 1.0);
                ASSERT_TRUE(std::isfinite(E[i].x) && std::isfinite(Eat[i].x) && std::isfinite(S[i].x)) << f.name;
                if ((E[i].x > 0.0f) != (ref > 0.0)) ++flips;
                else d += std::abs(E[i].x - ref), sum += ref;
                if ((Eat[i].x > 0.0f) == (ref_at > 0.0)) d_at += std::abs(Eat[i].x - ref_at), sum_at += ref_at;
                // The reflection point: its twin's, against the path's length (what it is solved in).
                const auto Sr = srefl::ref::cone_reflection_point(F[i], s.L, s.C, s.a, s.r0, s.r1, s.h);
                if (Sr.found && S[i].w > 0.0f)
                    worst_S = std::max(worst_S, glm::length(d3(S[i]) - Sr.S) /
                                                    (glm::length(Sr.S - s.L) + glm::length(Sr.S - F[i])));
            }
            if (sum > 0.0) {
                ++lit_scenes;
                worst = std::max(worst, d / sum);
                if (sum_at > 0.0) worst_at = std::max(worst_at, d_at / sum_at);
            }
            worst_flips = std::max(worst_flips, double(flips) / kPoints);
        }
        std::printf("    %-14s %d lit scenes x %d points: worst rel-L1 floor %.2e, tilted receiver %.2e; lit/unlit "
                    "flips %.2e; max |S - S_ref|/path %.2e\n",
                    f.name, lit_scenes, kPoints, worst, worst_at, worst_flips, worst_S);
        EXPECT_GE(lit_scenes, kScenes / 3) << f.name;
        EXPECT_LT(worst, f.bound) << f.name;
        EXPECT_LT(worst_at, f.bound) << f.name;
        EXPECT_LT(worst_flips, 3e-3) << f.name;  // points within float32 rounding of a rim or the silhouette
    }
}

// The refinement's stop (SREFL_CONE_REFLECTION_POINT_TOLERANCE: an Illinois step under 6e-8 of
// its bracket) against every iteration (0): the same points lit, the same root to float32's
// rounding. A stop that came early (a larger tolerance) moves S by the iterates' remaining error.
TEST(ConeTwins_GL, RefinementStopKeepsTheRoot) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937_64 g(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    constexpr int kScenes = 8, kPoints = 512;
    std::vector<GlslInput> in;
    for (const Family& f : kFamilies)
        for (int scene = 0; scene < kScenes; ++scene) {
            const SceneDraw s = draw_scene(g, f);
            const dvec3 base{s.C.x, 0.0, s.C.z};
            for (int i = 0; i < kPoints; ++i)
                in.push_back({v4(base + 6.0 * f.scale * dvec3(u(g), 0.0, u(g)), 0.0), v4(s.L, s.r1), v4(s.C, s.r0),
                              v4(s.a, s.h)});
        }
    const std::string call = "srefl_cone_reflection_point(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in2.w, in1.w, in3.w)";
    const char* lib = "lib/cone_reflection_point.glsl";
    const auto stop = srefl::test::eval_glsl_at_points(call, {lib}, in);
    const auto all =
        srefl::test::eval_glsl_at_points(call, {lib}, in, "#define SREFL_CONE_REFLECTION_POINT_TOLERANCE 0.0\n");
    // Against the path and against float32's spacing at S (|S| + the path: the positions' own
    // rounding, which the large offset's family makes the larger).
    int lit = 0, flips = 0;
    double worst = 0.0, worst_ulp = 0.0;
    for (size_t i = 0; i < in.size(); ++i) {
        if ((stop[i].w > 0.5f) != (all[i].w > 0.5f)) ++flips;
        if (!(stop[i].w > 0.5f) || !(all[i].w > 0.5f)) continue;
        ++lit;
        const dvec3 S = d3(all[i]), F = d3(in[i][0]), L = d3(in[i][1]);
        const double d = glm::length(d3(stop[i]) - S), path = glm::length(S - L) + glm::length(S - F);
        worst = std::max(worst, d / path);
        worst_ulp = std::max(worst_ulp, d / (glm::length(S) + path));
    }
    std::printf("    %d lit points of %zu: lit/unlit flips %d; max |S_stop - S_all|/path %.2e, /(|S| + path) %.2e\n",
                lit, in.size(), flips, worst, worst_ulp);
    EXPECT_GT(lit, int(in.size()) / 10);
    EXPECT_EQ(flips, 0);
    EXPECT_LT(worst, 1e-6);      // measured 4.2e-7
    EXPECT_LT(worst_ulp, 3e-7);  // measured 1.9e-7: a few float32 roundings
}

// Whole maps: the GPU floor pass (its sub-samples and refinement) against ref::floor_map on the
// same grid. The scenes of tests/scenes/cone.
TEST(ConeFloor_GL, MapMatchesTheReference) {
    SREFL_REQUIRE_CONTEXT();
    for (const char* name : {"shade_light_beside", "oblique_light_below", "pointed_light_beside"}) {
        const srefl::Scene scene = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/cone/" + name + ".json");
        const srefl::FloorGrid grid{-4, -4, 4, 4, 16, 16};
        const srefl::Image gpu = srefl::MapPass(scene, srefl::Method::exact, grid).render();
        const srefl::Image ref = srefl::ref::floor_map(scene, srefl::Method::exact, grid);
        const srefl::MapError e = srefl::compare_maps(gpu, ref);
        std::printf("    %-22s GPU vs double: rel-L1 %.2e, max %.2e, IoU %.6f\n", name, e.rel_l1, e.rel_max, e.iou);
        EXPECT_GT(*std::max_element(ref.pixels.begin(), ref.pixels.end()), 0.0f) << name;
        EXPECT_TRUE(e.finite);
        EXPECT_LT(e.rel_l1, 1e-6) << name;  // measured <= 1.1e-7 (docs/physics.md "Cones")
    }
}

}  // namespace
