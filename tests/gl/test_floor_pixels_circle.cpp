// GPU floor maps (EGL, float32) against the double-precision CPU reference, mirror discs
// (issue 2). Tolerances: rel-L1 <= 1e-3 and lit-mask IoU >= 0.995 at 256x256. Both maps use the
// same sub-sample points (floor_map.hpp), so they differ only where float32 rounding moves a
// sample across the patch's edge or changes E in its 7th digit: measured well below both bounds
// on llvmpipe; the bounds leave room for GPUs with 2.5-ULP division.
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

class CirclePixels_GL : public ::testing::TestWithParam<Case> {};

TEST_P(CirclePixels_GL, GpuMatchesReference) {
    SREFL_REQUIRE_CONTEXT();
    const Case c = GetParam();
    const srefl::Scene scene = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/circle/" + c.scene);
    const srefl::FloorGrid grid{c.x0, c.z0, c.x1, c.z1, 256, 256};
    for (srefl::Method method : {srefl::Method::exact, srefl::Method::paper}) {
        srefl::FloorPass pass(scene, method, grid);
        const srefl::Image gpu = pass.render();
        const srefl::Image cpu = srefl::ref::floor_map(scene, method, grid);
        const srefl::MapError e = srefl::compare_maps(gpu, cpu);
        ASSERT_TRUE(e.finite);
        std::printf("%-18s %-5s rel-L1 %.2e  max %.2e  IoU %.5f\n", c.scene, srefl::to_string(method), e.rel_l1,
                    e.rel_max, e.iou);
        EXPECT_LE(e.rel_l1, 1e-3) << c.scene << " " << srefl::to_string(method);
        EXPECT_GE(e.iou, 0.995) << c.scene << " " << srefl::to_string(method);
        const float cpu_max = *std::max_element(cpu.pixels.begin(), cpu.pixels.end());
        if (std::string(c.scene) == "light_above.json") {
            EXPECT_EQ(cpu_max, 0.0f);
            EXPECT_EQ(*std::max_element(gpu.pixels.begin(), gpu.pixels.end()), 0.0f);
        } else {
            EXPECT_GT(cpu_max, 0.0f) << "the patch must be inside the extent: " << c.scene;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, CirclePixels_GL,
                         ::testing::Values(Case{"below.json", -2, -2, 2, 2}, Case{"offset_x.json", -4, -2.5, 1, 2.5},
                                           Case{"offset_xz.json", -3, -1, 1, 3.5},
                                           Case{"off_centre.json", 0.5, -4.5, 5, 0},
                                           Case{"tilted.json", -3, -3, 3, 3}, Case{"light_above.json", -3, -3, 3, 3}),
                         [](const auto& info) {
                             std::string n = info.param.scene;
                             return n.substr(0, n.find('.'));
                         });

}  // namespace
