// GPU floor maps of lights with a size (issue 11, phase 2) against the double EXACT integral
// (ref::floor_map with Method::exact: the disc by the cone quadrature, the sphere by the integral
// over the light's surface, sized_light_exact.hpp). The GPU evaluates the closed forms (discs:
// srefl_circle_irradiance_sized, horizontal ones too; spheres: srefl_sphere_irradiance_exact_sized,
// the integral over the mirror's normals), so this measures their error plus float32, on the
// same sub-sample points.
// Bound: rel-L1 <= 2e-3 (issue 11's "done when") in every case. The discs, measured on llvmpipe:
// 1.3e-7 (below, 0.01), 1.6e-7 (below, 0.1), 9.4e-6 (below, 0.3), 2.8e-4 (offset, 0.3), 2.0e-7
// (tilted, 0.03), 1.7e-5 (tilted, 0.3); the closed form's header table gives <= 1.6e-4 along a
// line at 0.3, so 2e-3 is the issue's bound with room for other GPUs' float32, not a bound fitted
// to these figures. The spheres (llvmpipe: below 3.2e-5, 4.6e-4, 1.4e-3 at rho/D 0.01, 0.1, 0.3;
// beside 2.1e-5, 1.6e-4, 7.4e-4), where the point formula at the light's center was 4.8e-2 below
// and 3.2e-2 beside at 0.3. Below at 0.3 most of the 1.4e-3 is the CPU side's: its surface rule at
// floor_map's 12 x 24 nodes is off by 1.8e-3 there against 48 x 96 on a line through the patch,
// where the GPU's function (its twin) is off by 3.9e-5. Maps are 24x24 (discs), 8x8 (spheres
// below) and 4x4 (beside, whose shadow edge's pixels are refined 32x32): the exact CPU integral costs ~1.5 ms a disc sample point's pixel and
// ~25 ms a sphere's; the error is a mean over the patch and its penumbra, which the edge pixels'
// 32x32 refinement resolves on both sides alike.
// Also: a point-light scene compiles none of the size code (tests/unit/test_shader_compose.cpp
// checks the text); radius 1e-7 gives the point light's map.
#include "../support/gl_fixture.hpp"
#include "gl/map_pass.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <string>

// FloorSizedExtremes_GL's bounds: measured rel-L1 6.7e-3 (touching) and 6.8e-4 (huge) on
// llvmpipe (8.8e-2 and 5.5e-2 before the gnomonic chart), the closed form's dropped terms at
// rho/D ~ 1 (a cap of tan(beta) ~ 0.2 to 0.35: the weight's cubic terms); the bounds leave ~1.5x.
constexpr double kBoundTouching = 1e-2, kBoundHuge = 1e-3;

namespace {

struct SizedCase {
    const char* name;
    const char* json;
    double x0, z0, x1, z1;
    int size = 24;
    double bound = 2e-3;
};

class FloorSized_GL : public ::testing::TestWithParam<SizedCase> {};

TEST_P(FloorSized_GL, GpuMatchesExactIntegral) {
    SREFL_REQUIRE_CONTEXT();
    const SizedCase c = GetParam();
    const srefl::Scene scene = srefl::parse_scene(c.json);
    const srefl::FloorGrid grid{c.x0, c.z0, c.x1, c.z1, c.size, c.size};
    const srefl::Image gpu = srefl::MapPass(scene, srefl::Method::exact, grid).render();
    const srefl::Image cpu = srefl::ref::floor_map(scene, srefl::Method::exact, grid);
    const srefl::MapError e = srefl::compare_maps(gpu, cpu);
    std::printf("%-28s rel-L1 %.2e  max %.2e\n", c.name, e.rel_l1, e.rel_max);
    ASSERT_TRUE(e.finite);
    EXPECT_GT(*std::max_element(cpu.pixels.begin(), cpu.pixels.end()), 0.0f) << "the patch must be in the extent";
    EXPECT_LE(e.rel_l1, c.bound) << c.name;
}

// Light-to-object distance D = 1 in every case (center to center), so radius = rho/D.
INSTANTIATE_TEST_SUITE_P(
    Scenes, FloorSized_GL,
    ::testing::Values(
        SizedCase{"disc_below_rho001",
                  R"({"light": {"position": [0, 1, 0], "radius": 0.01}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1}]})",
                  -3.5, -3.5, 3.5, 3.5},
        SizedCase{"disc_below_rho01",
                  R"({"light": {"position": [0, 1, 0], "radius": 0.1}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1}]})",
                  -3.8, -3.8, 3.8, 3.8},
        SizedCase{"disc_below_rho03",
                  R"({"light": {"position": [0, 1, 0], "radius": 0.3}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1}]})",
                  -4.5, -4.5, 4.5, 4.5},
        SizedCase{"disc_offset_rho03",
                  R"({"light": {"position": [0.6, 1.2, 0], "radius": 0.3}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1}]})",
                  -8.5, -6, 3.5, 6},
        SizedCase{"disc_tilted_rho003",
                  R"({"light": {"position": [0.3, 1.05, 0], "radius": 0.03}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1, "normal": [0.3, -1, 0.2]}]})",
                  -6, -5, 4, 5},
        SizedCase{"disc_tilted_rho03",
                  R"({"light": {"position": [0.3, 1.05, 0], "radius": 0.3}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1, "normal": [0.3, -1, 0.2]}]})",
                  -7, -6, 5, 6},
        SizedCase{"sphere_below_rho001",
                  R"({"light": {"position": [0, 1, 0], "radius": 0.01}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
                  -4, -4, 4, 4, 8},
        SizedCase{"sphere_below_rho01",
                  R"({"light": {"position": [0, 1, 0], "radius": 0.1}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
                  -4, -4, 4, 4, 8},
        SizedCase{"sphere_below_rho03",
                  R"({"light": {"position": [0, 1, 0], "radius": 0.3}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
                  -4, -4, 4, 4, 8},
        SizedCase{"sphere_beside_rho001",
                  R"({"light": {"position": [0.8, 2.6, 0], "radius": 0.01}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
                  -6, -3, 2, 3, 4},
        SizedCase{"sphere_beside_rho01",
                  R"({"light": {"position": [0.8, 2.6, 0], "radius": 0.1}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
                  -6, -3, 2, 3, 4},
        SizedCase{"sphere_beside_rho03",
                  R"({"light": {"position": [0.8, 2.6, 0], "radius": 0.3}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
                  -6, -3, 2, 3, 4}),
    [](const auto& info) { return std::string(info.param.name); });

// Radius 1e-7 (the stability catalog's case): the sized closed form's map equals the point
// light's to float32 rounding at the edge pixels (a penumbra 1e-7 wide moves no sub-sample).
TEST(FloorSizedTiny_GL, TinyRadiusIsThePointLight) {
    SREFL_REQUIRE_CONTEXT();
    const char* point = R"({"light": {"position": [0.3, 1, 0.2]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1}, {"type": "circle", "center": [0.5, 2.5, 0], "radius": 0.5, "normal": [0.2, -1, 0]}]})";
    const char* tiny = R"({"light": {"position": [0.3, 1, 0.2], "radius": 1e-7}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1}, {"type": "circle", "center": [0.5, 2.5, 0], "radius": 0.5, "normal": [0.2, -1, 0]}]})";
    const srefl::FloorGrid grid{-5, -5, 5, 5, 64, 64};
    const srefl::Image a = srefl::MapPass(srefl::parse_scene(point), srefl::Method::exact, grid).render();
    const srefl::Image b = srefl::MapPass(srefl::parse_scene(tiny), srefl::Method::exact, grid).render();
    const srefl::MapError e = srefl::compare_maps(b, a);
    std::printf("radius 1e-7 vs point: rel-L1 %.2e  max %.2e  IoU %.6f\n", e.rel_l1, e.rel_max, e.iou);
    EXPECT_LE(e.rel_l1, 1e-5);
    EXPECT_GE(e.iou, 0.999);
}

// Two lights over one plate whose patches meet: light A's patch ends where light B's begins, so
// at every lattice point of a pixel across that edge one term is lit, A's or B's. The count of lit
// terms stays 1 there; the map refines the pixel because which term is lit changes
// (glsl/floor/floor_term.glsl; its twin in host/reference/floor_map.cpp).
// (1) A and B point lights, B 3x as bright (A at (0.75, 1, 0), B at (-0.75, 1, 0): patches
// x in [-3, 0] and [0, 3]): the GPU's pixel across x = 0 against 256 x 256 samples, within the
// 32 x 32 grid's 1.5 % (the edge at 0.26 of the pixel, the grid's at 9/32); it was 8.6 % off with
// the count alone (the 5 x 5 trapezoid), as the CPU map was (tests/unit/test_floor_map.cpp).
// (2) A a point light, B a light of radius 0.05 whose penumbra begins where A's patch ends
// (x = -0.10196, found by bisection on the exact integral): the GPU map against --cpu within the
// closed forms' 2e-3 of this file (measured 3.4e-6), and each light alone the same. With the count
// alone both maps took the edge pixel's trapezoid alike, 4.5 % under its refined mean (srefl floor
// of that build against this one): (1) is the check that fails there, (2) that the rule is one.
TEST(FloorTermsMeet_GL, AnEdgeWhereOneTermEndsAsAnotherBeginsIsRefined) {
    SREFL_REQUIRE_CONTEXT();
    const std::string plate = R"("objects": [{"type": "polygon", "vertices": [[-0.5, 2, -0.5], [0.5, 2, -0.5], [0.5, 2, 0.5], [-0.5, 2, 0.5]]}]})";
    const srefl::Scene points = srefl::parse_scene(
        R"({"lights": [{"position": [0.75, 1, 0]}, {"position": [-0.75, 1, 0], "intensity": 3}], )" + plate);
    const srefl::FloorGrid grid{-0.326, -0.05, 0.274, 0.05, 6, 1};  // pixel 3: x in [-0.026, 0.074]
    const srefl::Image map = srefl::MapPass(points, srefl::Method::exact, grid).render();
    for (int j = 0; j < grid.height; ++j) {
        double truth = 0.0;
        for (int b = 0; b < 256; ++b)
            for (int a = 0; a < 256; ++a) {
                const glm::dvec2 xz = grid.at(3 + (a + 0.5) / 256, j + (b + 0.5) / 256);
                truth += srefl::ref::floor_irradiance(points, srefl::Method::exact, {xz.x, 0.0, xz.y}) / (256.0 * 256.0);
            }
        std::printf("two point lights, row %d: GPU %.6g, 256x256 mean %.6g\n", j, map.at(3, j), truth);
        EXPECT_NEAR(map.at(3, j), truth, 1.5e-2 * truth) << "row " << j;
    }
    const char* lights[] = {R"({"position": [0.80098, 1, 0]})", R"({"position": [-0.75, 1, 0], "radius": 0.05, "intensity": 3})"};
    const srefl::FloorGrid near{-0.428, -0.05, 0.172, 0.05, 6, 1};  // the edge at 0.26 of pixel 3
    for (const std::string& l : {std::string(lights[0]) + ", " + lights[1], std::string(lights[0]), std::string(lights[1])}) {
        const srefl::Scene scene = srefl::parse_scene(R"({"lights": [)" + l + "], " + plate);
        const srefl::Image gpu = srefl::MapPass(scene, srefl::Method::exact, near).render();
        const srefl::Image cpu = srefl::ref::floor_map(scene, srefl::Method::exact, near);
        const srefl::MapError e = srefl::compare_maps(gpu, cpu);
        std::printf("%-100s rel-L1 %.2e  max %.2e\n", l.c_str(), e.rel_l1, e.rel_max);
        EXPECT_LE(e.rel_l1, 2e-3) << l;
        EXPECT_LE(e.rel_max, 2e-3) << l;
    }
}

// Extremes (issue 11's stability cases; not in tests/stability/catalog.json, whose long-double
// twin has no light with a size and whose 128x128 maps the exact cone integral makes minutes
// long): a light sphere 5e-4 from the disc's plane (rho/D ~ 1: the cone's trace reaches to the
// horizon) and a huge light (radius 99.9) 0.1 under a disc of radius 100. No NaN, no negative,
// and the closed form's error at rho/D ~ 1, measured on llvmpipe (printed), within its bound.
// The exact sphere's: the light sphere 1e-3 from the mirror (rho/gap = 500, rho/D = 0.5: the set
// of normals spans ~60 degrees) and a huge light far off (rho = 10 at D = 40), the integral within
// its measured error of the CPU's surface integral (llvmpipe: 4.2e-3 and 1.9e-3, most of it the CPU
// rule's, its 12 x 24 nodes on a set of light points this wide; bounds ~1.5x), on 8x8 maps.
TEST(FloorSizedExtremes_GL, FiniteAndBoundedAtRhoOverDNearOne) {
    SREFL_REQUIRE_CONTEXT();
    struct Extreme {
        const char* name;
        const char* json;
        double half;
        int size;
        double bound;
    } cases[] = {
        {"touching the plane", R"({"light": {"position": [0, 1.5, 0], "radius": 0.4995}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})",
         7.0, 16, kBoundTouching},
        {"huge under the disc", R"({"light": {"position": [0, 100, 0], "radius": 99.9}, "objects": [{"type": "circle", "center": [0, 200, 0], "radius": 100}]})",
         700.0, 16, kBoundHuge},
        {"1e-3 from the mirror", R"({"light": {"position": [0, 1, 0], "radius": 0.499}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
         4.0, 8, 6e-3},
        {"huge and far", R"({"light": {"position": [30, 28, 0], "radius": 10}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
         6.0, 8, 3e-3},
    };
    for (const Extreme& c : cases) {
        const srefl::Scene scene = srefl::parse_scene(c.json);
        const srefl::FloorGrid grid{-c.half, -c.half, c.half, c.half, c.size, c.size};
        const srefl::Image gpu = srefl::MapPass(scene, srefl::Method::exact, grid).render();
        const srefl::Image cpu = srefl::ref::floor_map(scene, srefl::Method::exact, grid);
        const srefl::MapError e = srefl::compare_maps(gpu, cpu);
        std::printf("%-22s rel-L1 %.2e  max %.2e\n", c.name, e.rel_l1, e.rel_max);
        ASSERT_TRUE(e.finite) << c.name;
        EXPECT_GE(*std::min_element(gpu.pixels.begin(), gpu.pixels.end()), 0.0f) << c.name;
        EXPECT_GT(*std::max_element(cpu.pixels.begin(), cpu.pixels.end()), 0.0f) << c.name;
        EXPECT_LE(e.rel_l1, c.bound) << c.name;
    }
}

}  // namespace
