// The exact sphere in one fetch (issue 15 item 2, docs/physics.md "The sphere in one fetch"):
// the tabulated field (glsl/floor/sphere_tables.glsl, filled on the GPU by the exact solver)
// against the solve per fragment, at the same points: the real-time pass (one evaluation at each
// pixel's center), so the difference is the table's interpolation alone. Bilinear filtering in
// the warped coordinate is second order: a table of side n errs ~ (1/n)^2 times the field's
// curvature there. Measured on llvmpipe (this run prints them), rel-L1 of 256^2 maps:
//   n = 64: 1.9e-4 .. 2.7e-4; 128: 4.7e-5 .. 7.0e-5; 256: 1.1e-5 .. 1.5e-5 (plus float32's 1e-7),
// the same as a double-precision prototype of the same table (the fill's float32 adds nothing
// visible). Where the sphere's geometric shadow falls on the floor in view (a low light beside a
// sphere touching the floor), E drops to 0 along a curve the bilinear fetch smears over a texel:
// 2.3e-3 at 64, 6.3e-4 at 128, 1.7e-4 at 256 (the max, at the edge, falls as 1/n: 7.6e-3, 5.2e-3,
// 2.2e-3). Bound: 1e-3 at n = 64 (the issue's target; 128 with a shadow edge in view) and a 3.5x
// fall per doubling up to 256,
// where the ratio of a second-order method is 4 (a test that would catch a table read off by half
// a texel: that error is first order, ratio 2).
// Also: the fill again after nothing moved gives the same map bit for bit, and the table's
// variant holds no solver in its floor shader.
#include "../support/gl_fixture.hpp"
#include "gl/map_pass.hpp"
#include "gl/view_pass.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

struct TableCase {
    const char* name;
    const char* json;
    double x0, z0, x1, z1;
    int side_for_1e3 = 64;  // the table side that reaches rel-L1 1e-3
};

const TableCase kCases[] = {
    {"fig4a below", R"({"light": {"position": [0, 0.8, 0]}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
     -3.2, -1.8, 3.2, 1.8},
    {"fig4b offset", R"({"light": {"position": [0.3, 1.0, 0]}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
     -3.8, -1.8, 2.6, 1.8},
    {"beside, D = 2.01 r", R"({"light": {"position": [0.9, 1.6, 0.2]}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
     -5.0, -2.0, 2.0, 2.0},
    {"wide floor", R"({"light": {"position": [0, 0.8, 0]}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
     -53.0, -30.0, 53.0, 30.0},
    {"touching the floor", R"({"light": {"position": [1.2, 0.3, 0]}, "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1}]})",
     -4.0, -3.0, 6.0, 3.0, 128},
    // Lights with a size: the table holds the integral over the mirror's normals, whose field is
    // smoother than the point light's (its shadow's edge a penumbra).
    {"fig4b offset, rho 0.1", R"({"light": {"position": [0.3, 1.0, 0], "radius": 0.1}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
     -3.8, -1.8, 2.6, 1.8},
    // (its penumbra in view: 1.2e-3 at 64, 3.0e-4 at 128, 7.1e-5 at 256 on llvmpipe)
    {"beside, rho 0.3", R"({"light": {"position": [0.8, 2.6, 0], "radius": 0.3}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
     -6.0, -3.0, 2.0, 3.0, 128},
    {"far off, 2 lights x 2 spheres",
     R"({"lights": [{"position": [1000.2, 0.9, -2000]}, {"position": [998.5, 1.2, -2000.4], "intensity": 2}],
         "objects": [{"type": "sphere", "center": [1000, 2, -2000], "radius": 0.5},
                     {"type": "sphere", "center": [998, 3, -2001], "radius": 0.8, "reflectance": 0.6}]})",
     994.0, -2005.0, 1004.0, -1995.0},
};

srefl::MapPassOptions real_time(int table) {
    srefl::MapPassOptions o;
    o.subsamples = 1;
    o.sphere_table = table;
    return o;
}

class SphereTable_GL : public ::testing::TestWithParam<TableCase> {};

TEST_P(SphereTable_GL, ConvergesToTheSolve) {
    SREFL_REQUIRE_CONTEXT();
    const TableCase c = GetParam();
    const srefl::Scene scene = srefl::parse_scene(c.json);
    const srefl::FloorGrid grid{c.x0, c.z0, c.x1, c.z1, 256, 256};
    const srefl::Image solved = srefl::MapPass(scene, srefl::Method::exact, grid, real_time(0)).render();
    double previous = 0.0;
    for (int n : {64, 128, 256}) {
        srefl::MapPass pass(scene, srefl::Method::exact, grid, real_time(n));
        ASSERT_EQ(pass.variant().sphere_table, n);
        const srefl::MapError e = srefl::compare_maps(pass.render(), solved);
        std::printf("%-30s n = %4d  rel-L1 %.2e  max %.2e\n", c.name, n, e.rel_l1, e.rel_max);
        ASSERT_TRUE(e.finite);
        if (n == c.side_for_1e3) {
            EXPECT_LE(e.rel_l1, 1e-3) << c.name;
        }
        if (n > 64) {
            EXPECT_LE(e.rel_l1, previous / 3.5) << c.name << ": not second order at n = " << n;
        }
        previous = e.rel_l1;
    }
}

INSTANTIATE_TEST_SUITE_P(Scenes, SphereTable_GL, ::testing::ValuesIn(kCases));

TEST(SphereTableFill_GL, RefillIsIdempotent) {
    SREFL_REQUIRE_CONTEXT();
    const TableCase& c = kCases[1];
    srefl::MapPass pass(srefl::parse_scene(c.json), srefl::Method::exact, {c.x0, c.z0, c.x1, c.z1, 64, 64}, real_time(128));
    const srefl::Image first = pass.render();
    pass.fill_sphere_tables();
    EXPECT_EQ(pass.render().pixels, first.pixels);
}

TEST(SphereTableFill_GL, PaperAndMapsSolve) {
    SREFL_REQUIRE_CONTEXT();
    const TableCase& c = kCases[0];
    const srefl::Scene scene = srefl::parse_scene(c.json);
    const srefl::FloorGrid grid{c.x0, c.z0, c.x1, c.z1, 16, 16};
    EXPECT_EQ(srefl::MapPass(scene, srefl::Method::paper, grid, real_time(64)).variant().sphere_table, 0);
    EXPECT_EQ(srefl::MapPass(scene, srefl::Method::exact, grid).variant().sphere_table, 0);
}

}  // namespace

// The camera view with tables: the same picture as the solve (within one 8-bit level: the
// table's 1e-4 is far below a level), and the tables filled again only when a sphere moves.
TEST(SphereTableView_GL, SamePictureFilledOnChangeOnly) {
    SREFL_REQUIRE_CONTEXT();
    srefl::Scene scene = srefl::parse_scene(kCases[1].json);
    srefl::ViewPass pass(320, 180);
    srefl::ViewSettings settings;
    pass.draw(scene, settings);
    const std::vector<std::uint8_t> solved = pass.read_rgb();
    settings.sphere_table = 256;
    pass.draw(scene, settings);
    const std::vector<std::uint8_t> tabulated = pass.read_rgb();
    ASSERT_EQ(tabulated.size(), solved.size());
    int worst = 0, differ = 0;
    for (size_t k = 0; k < solved.size(); ++k) {
        worst = std::max(worst, std::abs(int(tabulated[k]) - int(solved[k])));
        differ += tabulated[k] != solved[k];
    }
    std::printf("view: %d of %zu bytes differ, by at most %d\n", differ, solved.size(), worst);
    EXPECT_LE(worst, 1);
    EXPECT_EQ(pass.sphere_table_fills(), 1);
    pass.draw(scene, settings);
    EXPECT_EQ(pass.sphere_table_fills(), 1) << "nothing moved: no fill";
    scene.objects[0].center.x += 0.1;
    pass.draw(scene, settings);
    EXPECT_EQ(pass.sphere_table_fills(), 2) << "the sphere moved: one fill";
}

// The real-time defaults (render, view) under a light with a size read the exact spheres from
// tables of side kSizedSphereTable, filled by the integral over the light (its per-fragment
// solve costs ~600x a PBR floor by ACO's estimate; the table one fetch); point lights keep the
// solve; --sphere-table N and the paper's method as before. The table's error against the solve:
// SphereTable_GL's cases "fig4b offset, rho 0.1" and "beside, rho 0.3" (7.1e-5 rel-L1 at 256).
TEST(SphereTableView_GL, SizedLightsTakeATableByDefault) {
    const srefl::Scene sized = srefl::parse_scene(kCases[5].json), point = srefl::parse_scene(kCases[1].json);
    srefl::ViewSettings settings;
    EXPECT_EQ(srefl::view_floor(sized, settings, 960, 540).variant.sphere_table, srefl::kSizedSphereTable);
    EXPECT_EQ(srefl::view_floor(point, settings, 960, 540).variant.sphere_table, 0);
    settings.sphere_table = 64;
    EXPECT_EQ(srefl::view_floor(sized, settings, 960, 540).variant.sphere_table, 64);
    settings.sphere_table = 0;
    settings.method = srefl::Method::paper;
    EXPECT_EQ(srefl::view_floor(sized, settings, 960, 540).variant.sphere_table, 0);
}
