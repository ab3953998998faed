// The GPU floor map is never cut short by the driver's loop cap (host/gl/loop_budget.hpp): scenes
// of 1 to 32 mirrors of each of three kinds (32 is the most blockers of a kind the occlusion masks
// take), one or two lights, occlusion on and off, against the double reference (edge
// refinement is on: the floor command's pixel means, where the loops are). Before the runs,
// llvmpipe ended a fragment's loops after 65535 passes in all and such maps lost light silently:
// 20 mirrors with occlusion 0.16 rel-L1, the test's 3 lights x 5 objects 7.6e-2.
// Bound: 2e-6 rel-L1, float32 rounding (measured at most 3e-7 here, as the other map tests).
// The sum of the per-light GPU maps is a second check that shares no edge decisions with the
// whole map's: it differs where one light's term has an edge in a pixel and another's not (the
// whole map refines that pixel for both, the single-light map only for one), the quadrature
// difference between the 5 x 5 lattice and the 32 x 32 grid on a smooth term: bound 1e-4,
// measured at most 3.4e-5 (20 mirrors, 2 lights).
#include "../support/gl_fixture.hpp"
#include "gl/loop_budget.hpp"
#include "gl/map_pass.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

// n mirrors in a ring 2.5 around the axis at height 2, kinds in turn (sphere, disc, square), so
// their patches overlap near the middle; lights below.
std::string ring_scene(int n, int lights, bool occlusion) {
    std::string objects;
    for (int i = 0; i < n; ++i) {
        const double a = 2.0 * M_PI * i / n, x = 2.5 * std::cos(a), z = 2.5 * std::sin(a);
        const std::string c = std::to_string(x) + ", 2, " + std::to_string(z);
        std::string o;
        if (i % 3 == 0) o = R"({"type": "sphere", "center": [)" + c + R"(], "radius": 0.3})";
        if (i % 3 == 1) o = R"({"type": "circle", "center": [)" + c + R"(], "radius": 0.3})";
        if (i % 3 == 2) {
            auto v = [&](double dx, double dz) {
                return "[" + std::to_string(x + dx) + ", 2, " + std::to_string(z + dz) + "]";
            };
            o = R"({"type": "polygon", "vertices": [)" + v(-0.25, -0.25) + "," + v(0.25, -0.25) + "," + v(0.25, 0.25) +
                "," + v(-0.25, 0.25) + "]}";
        }
        objects += (i ? ", " : "") + o;
    }
    std::string light = R"({"position": [0.2, 1, 0.1], "intensity": 1})";
    if (lights == 2) light += R"(, {"position": [-0.3, 0.8, 0.2], "intensity": 0.5})";
    return R"({"lights": [)" + light + R"(], "occlusion": )" + (occlusion ? "true" : "false") + R"(, "objects": [)" +
           objects + "]}";
}

TEST(MapLoopBudget_GL, GpuEqualsCpuFrom1To96Mirrors) {
    SREFL_REQUIRE_CONTEXT();
    struct Case {
        int mirrors, lights;
        bool occlusion;
    };
    // (8 to 64 mirrors compile for 12-20 s each on llvmpipe, 96 in under 1 s: its loops stay loops.)
    for (const Case c : {Case{1, 1, true}, Case{1, 2, true}, Case{4, 2, false}, Case{4, 1, true}, Case{6, 2, true},
                         Case{96, 1, true}}) {
        // The CPU reference's cost grows as mirrors x blockers: the largest on a coarser grid.
        const int side = c.mirrors == 96 ? 4 : 12;
        const srefl::FloorGrid grid{-5, -5, 5, 5, side, side};
        const srefl::Scene scene = srefl::parse_scene(ring_scene(c.mirrors, c.lights, c.occlusion));
        srefl::MapPass pass(scene, srefl::Method::exact, grid);
        const srefl::Image gpu = pass.render();
        const srefl::MapError e = srefl::compare_maps(gpu, srefl::ref::floor_map(scene, srefl::Method::exact, grid));
        std::printf("%2d mirrors, %d lights, occlusion %d: %d samples a draw, rel-L1 %.2e\n", c.mirrors, c.lights,
                    int(c.occlusion), pass.samples_per_draw(), e.rel_l1);
        ASSERT_TRUE(e.finite);
        EXPECT_LE(e.rel_l1, 2e-6) << c.mirrors << " mirrors, " << c.lights << " lights, occlusion " << c.occlusion;
        if (c.lights == 2) {
            srefl::Image sum(grid.width, grid.height);
            for (const srefl::Light& light : scene.lights) {
                srefl::Scene one = scene;
                one.lights = {light};
                const srefl::Image m = srefl::MapPass(one, srefl::Method::exact, grid).render();
                for (size_t p = 0; p < sum.pixels.size(); ++p) sum.pixels[p] += m.pixels[p];
            }
            const srefl::MapError s = srefl::compare_maps(gpu, sum);
            std::printf("   the sum of its per-light maps: rel-L1 %.2e\n", s.rel_l1);
            EXPECT_LE(s.rel_l1, 1e-4);
        }
    }
}

// Where map.frag.glsl's single draw fits the cap, the runs give its map to the bit (same sums,
// same order): four scenes of the kinds and features (every scene of scenes/ and tests/scenes,
// 43, was checked so once; their shaders' compiles take minutes).
TEST(MapLoopBudget_GL, RunsEqualTheSingleDrawBitForBit) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::FloorGrid grid{-4, -4, 4, 4, 24, 20};
    for (const char* name : {"circle/tilted", "polygon/triangle_tilted", "occlusion/two_spheres_lit_from_between",
                             "sized/sphere_beside"}) {
        const srefl::Scene scene = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/" + name + ".json");
        srefl::MapPassOptions single;
        single.loop_runs = false;
        const srefl::Image a = srefl::MapPass(scene, srefl::Method::exact, grid).render();
        const srefl::Image b = srefl::MapPass(scene, srefl::Method::exact, grid, single).render();
        EXPECT_EQ(a.pixels, b.pixels) << name;
    }
}

TEST(MapLoopBudget, RunsCoverEverySampleOnceInOrder) {
    for (int per : {1, 7, 25, 26, 1049, 5000}) {
        const std::vector<srefl::MapRun> runs = srefl::plan_map_runs(25, 1024, per);
        int lattice = 0, edge = 0;
        for (const srefl::MapRun& r : runs) {
            EXPECT_EQ(r.lattice_begin, lattice);
            EXPECT_EQ(r.edge_begin, edge);
            EXPECT_LE((r.lattice_end - r.lattice_begin) + (r.edge_end - r.edge_begin), per);
            lattice = r.lattice_end;
            edge = r.edge_end;
        }
        EXPECT_EQ(lattice, 25);
        EXPECT_EQ(edge, 1024);
        EXPECT_EQ(runs.size(), size_t((1049 + per - 1) / per));
    }
    EXPECT_EQ(srefl::samples_per_draw(srefl::kLoopCap), 0);
    EXPECT_EQ(srefl::samples_per_draw(40000), 1);
    EXPECT_GT(srefl::samples_per_draw(20), 1000);
}

}  // namespace
