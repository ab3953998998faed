// GPU floor maps of flat convex polygons lit by lights with a size (issue 12's "with a size").
// Before this the floor pass took a sized light's polygons by the point formula (a sharp patch,
// the radius ignored). Now every polygon takes srefl_polygon_irradiance_sized (the point formula
// times the share of the cone's trace inside the outline) with the light's radius, under both
// methods, and the paper's characteristic points are not used.
//  - exact: against ref::floor_map exact, the cone quadrature (polygon_irradiance_sized_cone),
//    on the same sub-sample points: rel-L1 within the closed form's error. The closed form takes
//    the cone's trace exactly (srefl_cone_trace_ellipse), clips it by the outline exactly where
//    two edges cross it (srefl_disc_polygon_overlap) and weights it linearly. Measured here
//    (llvmpipe; the GPU is the closed form to 2.5e-7, see paper): square 1.7e-7 at rho/D = 0.01,
//    1.5e-5 at 0.1, 7.8e-4 at 0.3; triangle tilted 1.0e-5 at 0.1; hexagon tilted (short edges,
//    six corners) 1.9e-7 at 0.03, 8.4e-6 at 0.1, 7.0e-4 at 0.3. Issue 11's 2e-3 holds in every
//    case to rho/D = 0.3. Before: with the per-edge losses summed about Q0 (a corner's overlap
//    counted twice) 3.4e-5, 3.4e-3, -; 1.7e-3; 1.5e-3, 1.7e-2, 1.5e-1; with the corners clipped
//    but the trace as its support circle about Q0 and a uniform weight 1.4e-6, 4.0e-4, 6.7e-3;
//    4.2e-4; 2.6e-5, 4.2e-4, 6.4e-3. Bounds: the measured x1.5 (1e-5 at the least: float32).
//  - paper: against ref::floor_map paper, which takes the same closed form in double: float32
//    only, rel-L1 <= 2e-5 (the fraction's float32 error is <= 1e-6 absolute,
//    ProbeKinds_GL.OverlapFractionsFloat32 and DiscPolygonOverlap_GL.Float32, amplified where
//    the penumbra is narrow).
// Maps are 16x16 (the cone quadrature costs ~1.5 ms a sample point).
#include "../support/gl_fixture.hpp"
#include "gl/map_pass.hpp"
#include "compose/shader_compose.hpp"
#include "draw/draw_list.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <string>

namespace {

struct Case {
    const char* name;
    const char* json;
    double x0, z0, x1, z1, exact_bound;
};

// Light-to-polygon distance D ~ 1, so radius ~ rho/D.
const Case kCases[] = {
    {"square horizontal rho 0.01",
     R"({"light": {"position": [0.2, 1, 0.1], "radius": 0.01}, "objects": [{"type": "polygon", "vertices": [[-0.6, 2, -0.6], [0.6, 2, -0.6], [0.6, 2, 0.6], [-0.6, 2, 0.6]]}]})",
     -2.5, -2.5, 2.5, 2.5, 1e-5},
    {"square horizontal rho 0.1",
     R"({"light": {"position": [0.2, 1, 0.1], "radius": 0.1}, "objects": [{"type": "polygon", "vertices": [[-0.6, 2, -0.6], [0.6, 2, -0.6], [0.6, 2, 0.6], [-0.6, 2, 0.6]]}]})",
     -2.8, -2.8, 2.8, 2.8, 2.5e-5},
    {"square horizontal rho 0.3",
     R"({"light": {"position": [0.2, 1, 0.1], "radius": 0.3}, "objects": [{"type": "polygon", "vertices": [[-0.6, 2, -0.6], [0.6, 2, -0.6], [0.6, 2, 0.6], [-0.6, 2, 0.6]]}]})",
     -2.8, -2.8, 2.8, 2.8, 1.2e-3},
    {"triangle tilted rho 0.1",
     R"({"light": {"position": [0, 1, 0.2], "radius": 0.1}, "objects": [{"type": "polygon", "vertices": [[-0.7, 2.2, -0.5], [0.8, 1.9, -0.4], [0.1, 2.1, 0.8]]}]})",
     -3, -3, 3, 3, 1.6e-5},
    {"hexagon tilted rho 0.03",
     R"({"light": {"position": [0.3, 0.9, 0], "radius": 0.03}, "objects": [{"type": "polygon", "vertices": [[0.5, 2.1, 0], [0.25, 2.05, 0.43], [-0.25, 1.95, 0.43], [-0.5, 1.9, 0], [-0.25, 1.95, -0.43], [0.25, 2.05, -0.43]]}]})",
     -4, -3.5, 3, 3.5, 1e-5},
    {"hexagon tilted rho 0.1",
     R"({"light": {"position": [0.3, 0.9, 0], "radius": 0.1}, "objects": [{"type": "polygon", "vertices": [[0.5, 2.1, 0], [0.25, 2.05, 0.43], [-0.25, 1.95, 0.43], [-0.5, 1.9, 0], [-0.25, 1.95, -0.43], [0.25, 2.05, -0.43]]}]})",
     -4, -3.5, 3, 3.5, 1.3e-5},
    {"hexagon tilted rho 0.3",
     R"({"light": {"position": [0.3, 0.9, 0], "radius": 0.3}, "objects": [{"type": "polygon", "vertices": [[0.5, 2.1, 0], [0.25, 2.05, 0.43], [-0.25, 1.95, 0.43], [-0.5, 1.9, 0], [-0.25, 1.95, -0.43], [0.25, 2.05, -0.43]]}]})",
     -4, -3.5, 3, 3.5, 1.1e-3},
};

TEST(FloorSizedPolygons_GL, GpuMatchesTheExactIntegralAndTheClosedForm) {
    SREFL_REQUIRE_CONTEXT();
    for (const Case& c : kCases) {
        const srefl::Scene scene = srefl::parse_scene(c.json);
        const srefl::FloorGrid grid{c.x0, c.z0, c.x1, c.z1, 16, 16};
        for (srefl::Method method : {srefl::Method::exact, srefl::Method::paper}) {
            const srefl::Image gpu = srefl::MapPass(scene, method, grid).render();
            const srefl::Image cpu = srefl::ref::floor_map(scene, method, grid);
            const srefl::MapError e = srefl::compare_maps(gpu, cpu);
            const double bound = method == srefl::Method::exact ? c.exact_bound : 2e-5;
            std::printf("%-28s %-5s rel-L1 %.2e  max %.2e  (bound %.0e)\n", c.name, srefl::to_string(method), e.rel_l1,
                        e.rel_max, bound);
            ASSERT_TRUE(e.finite);
            EXPECT_GT(*std::max_element(cpu.pixels.begin(), cpu.pixels.end()), 0.0f) << "the patch must be in the extent";
            EXPECT_LE(e.rel_l1, bound) << c.name << " " << srefl::to_string(method);
        }
    }
}

// The composed floor shader: sized polygons take the sized form and no characteristic points,
// under both methods; point lights none of the size code.
TEST(FloorSizedPolygons, ComposedText) {
    for (srefl::Method m : {srefl::Method::exact, srefl::Method::paper}) {
        srefl::FloorVariant v{m, 2};
        v.polygons = 2;
        v.polygon_patches = m == srefl::Method::paper;
        const std::string point = srefl::compose_floor_shader(v, srefl::FloorStage::map_fragment, srefl::Target::gl330);
        EXPECT_EQ(point.find("srefl_polygon_irradiance_sized"), std::string::npos);
        EXPECT_EQ(point.find("srefl_light_size"), std::string::npos);
        v.sized_lights = true;
        const std::string sized = srefl::compose_floor_shader(v, srefl::FloorStage::map_fragment, srefl::Target::gl330);
        EXPECT_NE(sized.find("float srefl_polygon_irradiance_sized("), std::string::npos);
        EXPECT_NE(sized.find("srefl_light_size[SREFL_HOST_LIGHT_COUNT]"), std::string::npos);
        EXPECT_EQ(sized.find("float srefl_polygon_irradiance_patch("), std::string::npos);
        EXPECT_EQ(sized.find("SreflPolygonPairs"), std::string::npos);
    }
    // The draw list drops the characteristic points for a sized light.
    const srefl::Scene scene = srefl::parse_scene(kCases[0].json);
    const srefl::DrawList d = srefl::make_draw_list(scene, {srefl::Method::paper, false});
    EXPECT_FALSE(d.polygon_patches);
    EXPECT_FALSE(srefl::variant_of(d, srefl::Method::paper).polygon_patches);
}

}  // namespace
