// GPU floor maps (EGL, float32) against the double-precision CPU reference, both methods, at
// 256x256, on the scenes issues 2 and 3 name. Both maps use the same sub-sample points
// (floor_map.hpp), so they differ only where float32 rounding moves a sample across an edge or
// changes E in its 7th digit: measured rel-L1 <= 1.7e-7 (discs) and 1.4e-6 (spheres) on llvmpipe.
// Bounds: discs rel-L1 <= 1e-3 and lit-mask IoU >= 0.995 (issue 2); spheres rel-L1 <= 2e-3
// (issue 3; the float32 solver's own error is ~2e-7, glsl/lib/sphere_irradiance_exact.glsl):
// room for GPUs with 2.5-ULP division.
#include "../support/gl_fixture.hpp"
#include "gl/map_pass.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>

namespace {

struct Case {
    const char* scene;  // under tests/scenes/
    double x0, z0, x1, z1;
    bool lit;  // the exact map holds light (the paper's sphere model may not, see far.json)
};

class FloorPixels_GL : public ::testing::TestWithParam<Case> {};

TEST_P(FloorPixels_GL, GpuMatchesReference) {
    SREFL_REQUIRE_CONTEXT();
    const Case c = GetParam();
    const bool sphere = std::string(c.scene).rfind("sphere/", 0) == 0;
    const srefl::Scene scene = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/" + c.scene);
    const srefl::FloorGrid grid{c.x0, c.z0, c.x1, c.z1, 256, 256};
    for (srefl::Method method : {srefl::Method::exact, srefl::Method::paper}) {
        srefl::MapPass pass(scene, method, grid);
        const srefl::Image gpu = pass.render();
        const srefl::Image cpu = srefl::ref::floor_map(scene, method, grid);
        const srefl::MapError e = srefl::compare_maps(gpu, cpu);
        std::printf("%-24s %-5s rel-L1 %.2e  max %.2e  IoU %.5f\n", c.scene, srefl::to_string(method), e.rel_l1,
                    e.rel_max, e.iou);
        ASSERT_TRUE(e.finite);
        EXPECT_LE(e.rel_l1, sphere ? 2e-3 : 1e-3) << c.scene << " " << srefl::to_string(method);
        if (!sphere) { EXPECT_GE(e.iou, 0.995) << c.scene << " " << srefl::to_string(method); }
        const float cpu_max = *std::max_element(cpu.pixels.begin(), cpu.pixels.end());
        const float gpu_max = *std::max_element(gpu.pixels.begin(), gpu.pixels.end());
        if (!c.lit) {
            EXPECT_EQ(cpu_max, 0.0f);  // e.g. the light above the disc: an all-zero map
            EXPECT_EQ(gpu_max, 0.0f);
        } else if (method == srefl::Method::exact || !sphere) {
            // The paper's tangency disc faces up, and sends nothing down, when the light is
            // above the sphere (far.json); everything else must be inside the extent.
            EXPECT_GT(cpu_max, 0.0f) << "the patch must be inside the extent: " << c.scene;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, FloorPixels_GL,
    ::testing::Values(Case{"circle/below.json", -2, -2, 2, 2, true},          // light straight below
                      Case{"circle/offset_x.json", -4, -2.5, 1, 2.5, true},  // offset in x
                      Case{"circle/offset_xz.json", -3, -1, 1, 3.5, true},   // offset in x and z
                      Case{"circle/off_centre.json", 0.5, -4.5, 5, 0, true}, // disc off the origin
                      Case{"circle/tilted.json", -3, -3, 3, 3, true},        // tilted disc
                      Case{"circle/light_above.json", -3, -3, 3, 3, false},  // all-zero map
                      Case{"sphere/below.json", -4, -4, 4, 4, true},         // light straight below
                      Case{"sphere/inside_xl.json", -4, -4, 4, 4, true},     // |xl| < r
                      Case{"sphere/outside_xl.json", -6, -4, 2, 4, true},    // |xl| > r
                      Case{"sphere/zl.json", -4, -3, 4, 5, true},            // zl != 0
                      Case{"sphere/close.json", -3, -3, 3, 3, true},         // D = 1.01 r
                      Case{"sphere/far.json", -3, -2, 1, 2, true}),          // D = 100 r, shadow edge
    [](const auto& info) {
        std::string n = info.param.scene;
        n = n.substr(0, n.find('.'));
        std::replace(n.begin(), n.end(), '/', '_');
        return n;
    });

}  // namespace
