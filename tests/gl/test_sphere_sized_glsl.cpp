// glsl/lib/sphere_irradiance_exact_sized.glsl itself, in float32 on the GPU
// (tests/support/glsl_eval.hpp), against its double twin ref::sphere_irradiance_exact_sized (same
// method, same defaults), and at rho = 1e-7 against the point light's GLSL
// (srefl_sphere_irradiance_exact_at). The twin's own error against the exact integral is
// tests/unit/test_sphere_sized_exact.cpp's.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "gl/map_pass.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "reference/sphere.hpp"
#include "reference/sphere_sized_exact.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using glm::dvec3;
using srefl::test::GlslInput;

// in0 = (F, I), in1 = (N, rho), in2 = (L, r), in3 = (C, R); positions relative to (C.x, 0, C.z).
const char* kSized = "srefl_sphere_irradiance_exact_sized(in0.xyz, in1.xyz, in2.xyz, in0.w, in1.w, in3.xyz, in2.w, in3.w)";
const char* kPoint = "srefl_sphere_irradiance_exact_at(in0.xyz, in1.xyz, in2.xyz, in0.w, in3.xyz, in2.w, in3.w)";

GlslInput input(dvec3 F, dvec3 N, dvec3 L, double rho, dvec3 C, double r) {
    const dvec3 o{C.x, 0.0, C.z};
    return {glm::vec4(glm::vec3(F - o), 1.0f), glm::vec4(glm::vec3(N), float(rho)), glm::vec4(glm::vec3(L - o), float(r)),
            glm::vec4(glm::vec3(C - o), 1.0f)};
}

struct Scene {
    const char* name;
    dvec3 L, C;
    double r, half;  // the floor square's half side about C
};

// The floor tests' scenes (D = 1), and one far from the origin with a small sphere.
const Scene kScenes[] = {{"below", {0, 1, 0}, {0, 2, 0}, 0.5, 4.0},
                         {"beside", {0.8, 2.6, 0}, {0, 2, 0}, 0.5, 6.0},
                         {"far", {1000.3, 2.5, 999.8}, {1000, 3, 1000}, 0.2, 6.0}};

// Float32 against double over 48x48 floor points: rel-L1 (measured on llvmpipe, printed: 2e-7 to
// 6e-6, the most at rho/D = 0.01 where the rays' edges are found by the secant from |p| - rho
// at its smallest relative to |L - M|).
// Bound 1e-4: float32's Alhazen solve is 2.5e-7; 1e-4 still fails a wrong Gauss node or weight.
TEST(SphereSizedGlsl_GL, Float32MatchesTheDoubleTwin) {
    SREFL_REQUIRE_CONTEXT();
    for (const Scene& s : kScenes)
        for (double rho : {1e-3, 0.01, 0.1, 0.3}) {
            std::vector<GlslInput> points;
            std::vector<double> ref;
            for (int j = 0; j < 48; ++j)
                for (int i = 0; i < 48; ++i) {
                    const dvec3 F{s.C.x - s.half + 2 * s.half * (i + 0.5) / 48, 0.0, s.C.z - s.half + 2 * s.half * (j + 0.5) / 48};
                    points.push_back(input(F, {0, 1, 0}, s.L, rho, s.C, s.r));
                    ref.push_back(srefl::ref::sphere_irradiance_exact_sized(F, {0, 1, 0}, s.L, 1.0, rho, s.C, s.r, 1.0));
                }
            const auto out = srefl::test::eval_glsl_at_points(kSized, {"lib/sphere_irradiance_exact_sized.glsl"}, points);
            double diff = 0.0, sum = 0.0;
            int bad = 0;
            for (size_t k = 0; k < out.size(); ++k) {
                if (!std::isfinite(out[k].x) || out[k].x < 0.0f) ++bad;
                diff += std::abs(out[k].x - ref[k]);
                sum += ref[k];
            }
            std::printf("%-7s rho %-6g float32 vs double rel-L1 %.2e\n", s.name, rho, diff / sum);
            EXPECT_EQ(bad, 0) << s.name << " rho " << rho;
            EXPECT_GT(sum, 0.0) << s.name;
            EXPECT_LE(diff / sum, 1e-4) << s.name << " rho " << rho;
        }
}

// rho = 1e-7 (the stability case) and 0: the point light's GLSL, to float32 rounding.
TEST(SphereSizedGlsl_GL, TinyRadiusIsThePointLight) {
    SREFL_REQUIRE_CONTEXT();
    for (const Scene& s : kScenes)
        for (double rho : {0.0, 1e-7}) {
            std::vector<GlslInput> points;
            for (int j = 0; j < 32; ++j)
                for (int i = 0; i < 32; ++i)
                    points.push_back(input({s.C.x - s.half + 2 * s.half * (i + 0.5) / 32, 0.0, s.C.z - s.half + 2 * s.half * (j + 0.5) / 32},
                                           {0, 1, 0}, s.L, rho, s.C, s.r));
            const auto sized = srefl::test::eval_glsl_at_points(kSized, {"lib/sphere_irradiance_exact_sized.glsl"}, points);
            const auto point = srefl::test::eval_glsl_at_points(kPoint, {"lib/sphere_irradiance_exact_at.glsl"}, points);
            double diff = 0.0, sum = 0.0;
            for (size_t k = 0; k < sized.size(); ++k) {
                ASSERT_TRUE(std::isfinite(sized[k].x)) << s.name;
                diff += std::abs(sized[k].x - point[k].x);
                sum += point[k].x;
            }
            std::printf("%-7s rho %g vs the point light rel-L1 %.2e\n", s.name, rho, diff / sum);
            EXPECT_GT(sum, 0.0);
            EXPECT_LE(diff / sum, 1e-5) << s.name << " rho " << rho;
        }
}

// The stability cases on the floor map (the composed shader, pixel means with edge refinement):
// radius 1e-7 gives the point light's map (a penumbra 1e-7 wide moves no sub-sample); two
// spheres that occlude each other and two lights, one of them a point among the sized (its
// radius 0 takes the integral's rho = 0 form, Coddington's). This scene caught the azimuths as a
// loop: llvmpipe ends the loops nested in one outermost loop after 65535 iterations in all, and
// an edge pixel's 32 x 32 sub-samples are one (5.7e-3 rel-L1, 20 % of E lost along the occlusion
// shadow's edge pixels; the rays are now written out).
TEST(SphereSizedMap_GL, TinyRadiusIsThePointLight) {
    SREFL_REQUIRE_CONTEXT();
    const char* point = R"({"lights": [{"position": [0.3, 1, 0.2]}, {"position": [-0.4, 0.9, 0]}], "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}, {"type": "sphere", "center": [1.2, 2.4, 0.3], "radius": 0.3}]})";
    const char* tiny = R"({"lights": [{"position": [0.3, 1, 0.2], "radius": 1e-7}, {"position": [-0.4, 0.9, 0]}], "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}, {"type": "sphere", "center": [1.2, 2.4, 0.3], "radius": 0.3}]})";
    const srefl::FloorGrid grid{-5, -5, 5, 5, 64, 64};
    const srefl::Image a = srefl::MapPass(srefl::parse_scene(point), srefl::Method::exact, grid).render();
    srefl::MapPass sized(srefl::parse_scene(tiny), srefl::Method::exact, grid);
    ASSERT_TRUE(sized.variant().sized_lights);
    const srefl::MapError e = srefl::compare_maps(sized.render(), a);
    std::printf("spheres, radius 1e-7 vs point: rel-L1 %.2e  max %.2e  IoU %.6f\n", e.rel_l1, e.rel_max, e.iou);
    ASSERT_TRUE(e.finite);
    EXPECT_LE(e.rel_l1, 1e-5);  // float32: the two forms' rounding (measured: printed)
    EXPECT_GE(e.iou, 0.999);
}

// The exact sphere's extremes (a light 1e-3 from the mirror, a huge light far off) are cases of
// FloorSizedExtremes_GL (tests/gl/test_floor_sized.cpp).

}  // namespace
