// GPU floor maps of polygons and cylinders (EGL, float32) against the double-precision CPU
// reference (ref::floor_map), both methods, at 256x256, on the scenes issue 12 names: squares,
// triangles and hexagons horizontal and tilted (one tilted square's patch unbounded: the paper's
// method falls back to the exact test there; its light lands from z ~ 31 on), cylinders with horizontal, vertical and oblique
// axes, the light below and beside. Both maps take the same sub-sample points (floor_map.hpp), so
// they differ only where float32 moves a sample across an edge or changes E in its 7th digit.
// Bounds (issue 12): rel-L1 <= 1e-4, lit-mask IoU >= 0.999 where the patch is bounded.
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
    bool bounded;  // the lit patch is bounded (the IoU bound applies)
    int size = 256;  // pixels a side (the CPU reference of a multi-object scene is slow)
};

class MirrorFloorPixels_GL : public ::testing::TestWithParam<Case> {};

TEST_P(MirrorFloorPixels_GL, GpuMatchesReference) {
    SREFL_REQUIRE_CONTEXT();
    const Case c = GetParam();
    const srefl::Scene scene = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/" + c.scene);
    const srefl::FloorGrid grid{c.x0, c.z0, c.x1, c.z1, c.size, c.size};
    for (srefl::Method method : {srefl::Method::exact, srefl::Method::paper}) {
        srefl::MapPass pass(scene, method, grid);
        const srefl::Image gpu = pass.render();
        const srefl::Image cpu = srefl::ref::floor_map(scene, method, grid);
        const srefl::MapError e = srefl::compare_maps(gpu, cpu);
        std::printf("%-36s %-5s rel-L1 %.2e  max %.2e  IoU %.6f\n", c.scene, srefl::to_string(method), e.rel_l1,
                    e.rel_max, e.iou);
        ASSERT_TRUE(e.finite);
        EXPECT_LE(e.rel_l1, 1e-4) << c.scene << " " << srefl::to_string(method);
        if (c.bounded) { EXPECT_GE(e.iou, 0.999) << c.scene << " " << srefl::to_string(method); }
        const float cpu_max = *std::max_element(cpu.pixels.begin(), cpu.pixels.end());
        EXPECT_GT(cpu_max, 0.0f) << "the patch must be inside the extent: " << c.scene;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, MirrorFloorPixels_GL,
    ::testing::Values(Case{"polygon/square_horizontal.json", -3, -3, 3, 3, true},
                      Case{"polygon/square_tilted_unbounded.json", -20, 28, 20, 68, false},
                      Case{"polygon/triangle_horizontal.json", -3, -3, 3, 3, true},
                      Case{"polygon/triangle_tilted.json", -4, -4, 4, 4, true},
                      Case{"polygon/hexagon_horizontal.json", -3, -3, 3, 3, true},
                      Case{"polygon/hexagon_tilted.json", -3, -3, 3, 3, true},
                      Case{"polygon/two_plates_two_lights.json", -4, -4, 4, 4, true, 128},
                      Case{"cylinder/horizontal_light_below.json", -4, -4, 4, 4, true},
                      Case{"cylinder/horizontal_light_beside.json", -4, -4, 4, 4, true},
                      Case{"cylinder/oblique_light_below.json", -4, -4, 4, 4, true},
                      Case{"cylinder/vertical_light_beside.json", -5, -5, 5, 5, true},
                      Case{"cylinder/can_and_plate.json", -4, -4, 4, 4, true, 128}),
    [](const auto& info) {
        std::string n = info.param.scene;
        n = n.substr(0, n.find('.'));
        std::replace(n.begin(), n.end(), '/', '_');
        return n;
    });

}  // namespace
