// GPU floor maps of cylinders under a light with a size (issue 21) against the double exact
// integral over the light (ref::floor_map, Method::exact: cylinder_irradiance_sized_surface) and
// against the GPU form's twin (Method::paper: cylinder_irradiance_sized), on the same sub-sample
// points. Against the exact integral: the model's error plus float32 plus the exact rule's own,
// held to issue 11's 2e-3 at rho/D = 0.03; at 0.3 the form misses it (llvmpipe: 4.9e-2 vertical
// beside, 4.5e-2 horizontal below, as the twin's table in tests/unit/test_cylinder_sized.cpp),
// held to 1.5x that; against the twin: float32 alone, 1e-4 (the header of
// glsl/lib/cylinder_irradiance_sized.glsl states the measured figure). Two of
// tests/unit/test_cylinder_sized.cpp's configurations (D = |L - C| = 1.5 and 1), on 4x4 maps (the
// exact integral costs ~1.2 ms a sub-sample point, and an edge pixel has 1024: ~15 s in all).
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "gl/map_pass.hpp"
#include "reference/cylinder.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <vector>
#include <cstdio>
#include <string>

namespace {

struct CylinderCase {
    const char* name;
    std::string json;
    double bound;  // against the exact integral: issue 11's 2e-3 where the form reaches it, else measured x 1.5
};

// The lit extent (the twin on a coarse grid), padded a little.
srefl::FloorGrid lit_extent(const srefl::Scene& s, int size) {
    const srefl::Object& o = s.objects[0];
    const srefl::Light& l = s.lights[0];
    double x0 = 1e9, z0 = 1e9, x1 = -1e9, z1 = -1e9;
    for (int j = 0; j <= 200; ++j)
        for (int i = 0; i <= 200; ++i) {
            const glm::dvec3 F{-12.0 + 0.12 * i, 0.0, -12.0 + 0.12 * j};
            if (srefl::ref::cylinder_irradiance_sized(F, {0, 1, 0}, l.position, 1.0, l.radius, o.center, o.axis,
                                                      o.radius, o.height, 1.0) > 0.0)
                x0 = std::min(x0, F.x), x1 = std::max(x1, F.x), z0 = std::min(z0, F.z), z1 = std::max(z1, F.z);
        }
    return {x0 - 0.2, z0 - 0.2, x1 + 0.2, z1 + 0.2, size, size};
}

std::string vertical_beside(const char* rho) {
    return std::string(R"({"light": {"position": [1.5, 2, 0], "radius": )") + rho +
           R"(}, "objects": [{"type": "cylinder", "center": [0, 2, 0], "axis": [0, 1, 0], "radius": 0.5, "height": 2}]})";
}
std::string horizontal_below(const char* rho) {
    return std::string(R"({"light": {"position": [0, 1, 0], "radius": )") + rho +
           R"(}, "objects": [{"type": "cylinder", "center": [0, 2, 0], "axis": [0, 0, 1], "radius": 0.5, "height": 2}]})";
}

class FloorSizedCylinders_GL : public ::testing::TestWithParam<CylinderCase> {};

TEST_P(FloorSizedCylinders_GL, GpuMatchesExactIntegral) {
    SREFL_REQUIRE_CONTEXT();
    const CylinderCase c = GetParam();
    const srefl::Scene scene = srefl::parse_scene(c.json);
    const srefl::FloorGrid grid = lit_extent(scene, 4);
    const srefl::Image gpu = srefl::MapPass(scene, srefl::Method::exact, grid).render();
    const srefl::Image exact = srefl::ref::floor_map(scene, srefl::Method::exact, grid);
    const srefl::Image twin = srefl::ref::floor_map(scene, srefl::Method::paper, grid);
    const srefl::MapError e = srefl::compare_maps(gpu, exact), f = srefl::compare_maps(gpu, twin);
    std::printf("%-26s vs exact rel-L1 %.2e  max %.2e | vs twin (float32) rel-L1 %.2e\n", c.name, e.rel_l1, e.rel_max,
                f.rel_l1);
    ASSERT_TRUE(e.finite);
    EXPECT_GT(*std::max_element(exact.pixels.begin(), exact.pixels.end()), 0.0f) << "the patch must be in the extent";
    EXPECT_LE(e.rel_l1, c.bound) << c.name;
    EXPECT_LE(f.rel_l1, 1e-4) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, FloorSizedCylinders_GL,
                         ::testing::Values(CylinderCase{"vertical_beside_rho003", vertical_beside("0.045"), 2e-3},
                                           CylinderCase{"vertical_beside_rho03", vertical_beside("0.45"), 7.5e-2},
                                           CylinderCase{"horizontal_below_rho03", horizontal_below("0.3"), 7e-2}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace

namespace {

// srefl_cylinder_irradiance_sized itself against its twin ref::cylinder_irradiance_sized, point
// by point (float32 inputs on both sides): a vertical cylinder beside a light of radius 0.15 (its
// rims' penumbrae in the lattice), floor receivers. Bound: 1e-5 of the lattice's peak, float32's
// rounding through 13 in-plane solves (measured in the output).
TEST(FloorSizedCylinders_GL, FunctionMatchesItsTwin) {
    SREFL_REQUIRE_CONTEXT();
    const glm::dvec3 L{1.5, 2.0, 0.0}, C{0.0, 2.0, 0.0}, axis{0.0, 1.0, 0.0};
    const double rho = 0.15, r = 0.5, h = 2.0;
    std::vector<srefl::test::GlslInput> in;
    std::vector<double> twin;
    for (int j = -20; j <= 20; ++j)
        for (int i = -20; i <= 20; ++i) {
            const glm::dvec3 F{0.15 * i - 1.0, 0.0, 0.15 * j};
            in.push_back({glm::vec4(glm::vec3(F), 0.0f), glm::vec4(glm::vec3(L), float(rho)), glm::vec4(glm::vec3(C), float(r)),
                          glm::vec4(glm::vec3(axis), float(h))});
            twin.push_back(srefl::ref::cylinder_irradiance_sized(F, {0, 1, 0}, L, 1.0, rho, C, axis, r, h, 1.0));
        }
    const std::vector<glm::vec4> gpu = srefl::test::eval_glsl_at_points(
        "srefl_cylinder_irradiance_sized(in0.xyz, vec3(0.0, 1.0, 0.0), in1.xyz, 1.0, in1.w, in2.xyz, in3.xyz, in2.w, in3.w, 1.0)",
        {"lib/cylinder_irradiance_sized.glsl"}, in);
    double peak = 0.0, worst = 0.0;
    int lit = 0;
    for (size_t k = 0; k < twin.size(); ++k) {
        peak = std::max(peak, twin[k]);
        worst = std::max(worst, std::abs(double(gpu[k].x) - twin[k]));
        lit += twin[k] > 0.0;
    }
    std::printf("%d of %zu points lit: worst |E_gpu - E_twin| %.2e of the peak %.3g\n", lit, twin.size(), worst / peak, peak);
    EXPECT_GT(lit, 50);
    EXPECT_LE(worst, 1e-5 * peak);
}

}  // namespace
