// Many lights and objects in one pass (issue 6): the GPU map of the whole scene against an
// independent reference, the sum of the CPU maps of every (light, object) pair on its own.
// Tolerance rel-L1 <= 5e-3 (the issue's); measured 9e-7 (float32 rounding) once the map pass
// refines a pixel where any term's lit state changes (a disc's edge inside a sphere's light). The last disc sits
// above two of the lights (their reflection goes up): the culled pairs must add nothing.
#include "../support/gl_fixture.hpp"
#include "gl/map_pass.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <cstdio>

namespace {

TEST(MultiPixels_GL, SumOfPairs) {
    SREFL_REQUIRE_CONTEXT();
    srefl::Scene scene = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/multi/three_lights_five_objects.json");
    // The sum of the pairs is the additive map: occlusion off (its own check is
    // tests/gl/test_floor_occlusion.cpp).
    scene.occlusion = false;
    const srefl::FloorGrid grid{-5, -5, 5, 5, 160, 160};
    for (srefl::Method method : {srefl::Method::exact, srefl::Method::paper}) {
        srefl::Image sum(grid.width, grid.height);
        for (const srefl::Light& light : scene.lights)
            for (const srefl::Object& object : scene.objects) {
                srefl::Scene pair;
                pair.lights = {light};
                pair.objects = {object};
                const srefl::Image m = srefl::ref::floor_map(pair, method, grid);
                for (size_t p = 0; p < sum.pixels.size(); ++p) sum.pixels[p] += m.pixels[p];
            }
        srefl::MapPass pass(scene, method, grid);
        const srefl::MapError e = srefl::compare_maps(pass.render(), sum);
        std::printf("%s: rel-L1 %.2e, max %.2e, IoU %.5f (%d circles, %d spheres, %d lights drawn)\n",
                    srefl::to_string(method), e.rel_l1, e.rel_max, e.iou, pass.variant().circles,
                    pass.variant().spheres, pass.variant().lights);
        ASSERT_TRUE(e.finite);
        EXPECT_LE(e.rel_l1, 5e-3);
    }
}

}  // namespace
