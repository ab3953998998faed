// GPU floor maps (EGL, float32, 2 Halley steps) against the double-precision CPU reference
// (Illinois root to 1e-15), mirror spheres (issue 3): rel-L1 <= 2e-3 at 256x256, both methods,
// on the six configurations the issue names. The float32 solver's own error is ~2e-7 rel-L1
// (glsl/lib/sphere_irradiance_exact.glsl); the bound leaves room for 2.5-ULP GPU division and for
// sub-samples that float rounding moves across a shadow edge or the paper model's conic edge.
#include "../support/gl_fixture.hpp"
#include "gl/floor_pass.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>

namespace {

struct Case {
    const char* scene;
    double x0, z0, x1, z1;
};

class SpherePixels_GL : public ::testing::TestWithParam<Case> {};

TEST_P(SpherePixels_GL, GpuMatchesReference) {
    SREFL_REQUIRE_CONTEXT();
    const Case c = GetParam();
    const srefl::Scene scene = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/sphere/" + c.scene);
    const srefl::FloorGrid grid{c.x0, c.z0, c.x1, c.z1, 256, 256};
    for (srefl::Method method : {srefl::Method::exact, srefl::Method::paper}) {
        srefl::FloorPass pass(scene, method, grid);
        const srefl::Image gpu = pass.render();
        const srefl::Image cpu = srefl::ref::floor_map(scene, method, grid);
        const srefl::MapError e = srefl::compare_maps(gpu, cpu);
        std::printf("%-16s %-5s rel-L1 %.2e  max %.2e  IoU %.5f\n", c.scene, srefl::to_string(method), e.rel_l1,
                    e.rel_max, e.iou);
        ASSERT_TRUE(e.finite);
        EXPECT_LE(e.rel_l1, 2e-3) << c.scene << " " << srefl::to_string(method);
        // The exact reflection reaches the floor in every case; the paper's tangency disc faces
        // up, and sends nothing down, when the light is above the sphere (far.json).
        if (method == srefl::Method::exact)
            EXPECT_GT(*std::max_element(cpu.pixels.begin(), cpu.pixels.end()), 0.0f) << c.scene;
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, SpherePixels_GL,
                         ::testing::Values(Case{"below.json", -4, -4, 4, 4},        // light straight below
                                           Case{"inside_xl.json", -4, -4, 4, 4},    // |xl| < r
                                           Case{"outside_xl.json", -6, -4, 2, 4},   // |xl| > r
                                           Case{"zl.json", -4, -3, 4, 5},           // zl != 0
                                           Case{"close.json", -3, -3, 3, 3},        // D = 1.01 r
                                           Case{"far.json", -3, -2, 1, 2}),         // D = 100 r, shadow edge
                         [](const auto& info) {
                             std::string n = info.param.scene;
                             return n.substr(0, n.find('.'));
                         });

}  // namespace
