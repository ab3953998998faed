// glsl/lib/sphere_irradiance_exact.glsl itself, in float32 on the GPU (tests/support/glsl_eval.hpp),
// against its double twin ref::sphere_irradiance_exact: how its Halley step count was chosen.
// Print the figures with
//   srefl_gl_tests --gtest_filter='SphereExactGlsl_GL.*'
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "../support/random_sphere_scene.hpp"
#include "reference/sphere.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using glm::dvec3;
using srefl::test::GlslInput;

const char* kCall = "srefl_sphere_irradiance_exact(in0.xyz, in1.xyz, in0.w, in2.xyz, in1.w, in2.w)";

// F, L, C relative to the origin o = (C.x, 0, C.z), as the floor shader gets them.
GlslInput input(dvec3 F, dvec3 L, double I, dvec3 C, double r, double R) {
    const dvec3 o{C.x, 0.0, C.z};
    return {glm::vec4(glm::vec3(F - o), float(I)), glm::vec4(glm::vec3(L - o), float(r)),
            glm::vec4(glm::vec3(C - o), float(R)), glm::vec4(0.0f)};
}

std::vector<float> eval_sphere(const std::vector<GlslInput>& points, int steps) {
    const std::vector<glm::vec4> out =
        srefl::test::eval_glsl_at_points(kCall, {"lib/sphere_irradiance_exact.glsl"}, points,
                                         "#define SREFL_SPHERE_IRRADIANCE_EXACT_STEPS " + std::to_string(steps) + "\n");
    std::vector<float> e(out.size());
    for (size_t k = 0; k < out.size(); ++k) e[k] = out[k].x;
    return e;
}

// rel-L1 of the GLSL against the double reference: per scene over random floor points (a quarter
// out to 1e3 r, a quarter to 30 r, half to 5 r, weighted by the area each stands for) over 1000
// random scenes, and over three 64x64 maps.
struct F32Error {
    double worst_scene = 0.0, pooled = 0.0, worst_map = 0.0;
    int non_finite = 0;
};

F32Error float32_error(int steps) {
    F32Error err;
    std::mt19937_64 g(6);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    struct Sample {
        int scene;
        double weight, reference;
    };
    std::vector<GlslInput> points;
    std::vector<Sample> samples;
    constexpr int kScenes = 1000;
    for (int sc = 0; sc < kScenes; ++sc) {
        const srefl::test::RandomSphereScene s = srefl::test::random_sphere_scene(g);
        for (int k = 0; k < 400; ++k) {
            const double ext = (k % 4 == 0 ? 1000.0 : k % 4 == 1 ? 30.0 : 5.0) * s.r;
            const dvec3 F{s.C.x + ext * U(g), 0.0, s.C.z + ext * U(g)};
            samples.push_back({sc, ext * ext, srefl::ref::sphere_irradiance_exact(F, s.L, 1.0, s.C, s.r, 1.0)});
            points.push_back(input(F, s.L, 1.0, s.C, s.r, 1.0));
        }
    }
    const dvec3 maps[3][2] = {{{0, 0.8, 0}, {0, 2, 0}},                    // straight below
                              {{0.9, 1.0, 0.2}, {0, 2, 0}},                // offset
                              {{1000.7, 1.6, 999.6}, {1000, 2.2, 1000}}};  // far from the origin
    for (int m = 0; m < 3; ++m) {
        const dvec3 L = maps[m][0], C = maps[m][1];
        for (int j = 0; j < 64; ++j)
            for (int i = 0; i < 64; ++i) {
                const dvec3 F{C.x - 4 + (i + 0.5) / 8, 0, C.z - 4 + (j + 0.5) / 8};
                samples.push_back({kScenes + m, 1.0, srefl::ref::sphere_irradiance_exact(F, L, 1.0, C, 0.5, 1.0)});
                points.push_back(input(F, L, 1.0, C, 0.5, 1.0));
            }
    }
    const std::vector<float> gpu = eval_sphere(points, steps);
    std::vector<double> diff(kScenes + 3, 0.0), ref(kScenes + 3, 0.0);
    for (size_t k = 0; k < samples.size(); ++k) {
        if (!std::isfinite(gpu[k])) {
            ++err.non_finite;
            continue;
        }
        diff[samples[k].scene] += samples[k].weight * std::abs(gpu[k] - samples[k].reference);
        ref[samples[k].scene] += samples[k].weight * samples[k].reference;
    }
    double sum_diff = 0.0, sum_ref = 0.0;
    for (int sc = 0; sc < kScenes; ++sc) {
        if (ref[sc] > 0.0) err.worst_scene = std::max(err.worst_scene, diff[sc] / ref[sc]);
        sum_diff += diff[sc], sum_ref += ref[sc];
    }
    err.pooled = sum_diff / sum_ref;
    for (int m = 0; m < 3; ++m) err.worst_map = std::max(err.worst_map, diff[kScenes + m] / ref[kScenes + m]);
    return err;
}

TEST(SphereExactGlsl_GL, TwoHalleyStepsReachTheFloat32Floor) {
    SREFL_REQUIRE_CONTEXT();
    for (int steps = 1; steps <= 3; ++steps) {
        const F32Error e = float32_error(steps);
        std::printf("    %d steps: rel-L1 worst scene %.2e, pooled %.2e, worst 64x64 map %.2e, "
                    "non-finite %d\n", steps, e.worst_scene, e.pooled, e.worst_map, e.non_finite);
        EXPECT_EQ(e.non_finite, 0);
        if (steps == 1) {  // one step is not enough ...
            EXPECT_GT(e.worst_scene, 1e-3);
        } else {           // ... two are (the count in the GLSL), and a third gains nothing
            EXPECT_LT(e.worst_scene, 1e-5);
            EXPECT_LT(e.pooled, 1e-6);
            EXPECT_LT(e.worst_map, 1e-5);
        }
    }
}

// The double reference's degenerate sweeps (SphereExact.NeverNaNOverDegenerateSweeps), through
// the GLSL: finite and >= 0 everywhere, with the library's default step count.
TEST(SphereExactGlsl_GL, NeverNaNOverDegenerateSweeps) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<std::pair<dvec3, dvec3>> lc;  // (L, C) pairs, r = 0.5
    lc.push_back({{0, 0.8, 0}, {0, 2, 0}});                // straight below
    lc.push_back({{0, 4, 0}, {0, 2, 0}});                  // straight above
    lc.push_back({{1.5, 2, 0}, {0, 2, 0}});                // beside
    lc.push_back({{0.5 + 1e-12, 2, 0}, {0, 2, 0}});        // on the surface, barely outside
    lc.push_back({{0, 1e-9, 0}, {0, 0.5, 0}});             // sphere on the floor, light at the floor
    lc.push_back({{0, 0.0, 0}, {0, 2, 0}});                // light in the floor: nothing
    lc.push_back({{1000.3, 1, 1000.1}, {1000, 2, 1000}});  // large coordinates
    std::vector<GlslInput> points;
    std::vector<dvec3> where;
    for (auto [L, C] : lc)
        for (int i = -200; i <= 200; ++i)
            for (double scale : {1e-9, 1e-3, 0.02, 1.0, 5.0, 1e3 / 200})
                for (int axis = 0; axis < 3; ++axis) {
                    const double u = i * scale;
                    const dvec3 F = axis == 0   ? dvec3(C.x + u, 0, C.z)
                                    : axis == 1 ? dvec3(C.x, 0, C.z + u)
                                                : dvec3(C.x + u, 0, C.z + 0.7 * u);
                    points.push_back(input(F, L, 1.0, C, 0.5, 1.0));
                    where.push_back(F);
                }
    const std::vector<glm::vec4> out =
        srefl::test::eval_glsl_at_points(kCall, {"lib/sphere_irradiance_exact.glsl"}, points);
    int bad = 0;
    for (size_t k = 0; k < out.size(); ++k)
        if (!(std::isfinite(out[k].x) && out[k].x >= 0.0f) && ++bad <= 5)
            ADD_FAILURE() << "E = " << out[k].x << " at " << where[k].x << " " << where[k].z;
    EXPECT_EQ(bad, 0);
    EXPECT_EQ(out.size(), points.size());
}

// The harness itself: a known expression at known points, every point in its own place.
TEST(GlslEval_GL, EvaluatesEachPointInOrder) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<GlslInput> points;
    for (int k = 0; k < 2500; ++k)  // more than one row of the target
        points.push_back({glm::vec4(float(k), 0.5f, 0, 0), glm::vec4(0), glm::vec4(0), glm::vec4(0, 0, 0, 2.0f)});
    const std::vector<glm::vec4> out = srefl::test::eval_glsl_at_points(
        "vec2(in0.x * in3.w + in0.y, srefl_point_irradiance(vec3(0.0), vec3(0.0, 2.0, 0.0), 8.0))",
        {"lib/point_irradiance.glsl"}, points);
    ASSERT_EQ(out.size(), points.size());
    for (int k = 0; k < 2500; ++k) {
        ASSERT_EQ(out[size_t(k)].x, 2.0f * float(k) + 0.5f) << k;  // exact in float
        ASSERT_FLOAT_EQ(out[size_t(k)].y, 2.0f) << k;                // I / y^2 = 8 / 4
        ASSERT_EQ(out[size_t(k)].z, 0.0f);
    }
}

}  // namespace
