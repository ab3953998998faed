// The CPU floor map's pixel means (adaptive 4x4 / 16x16 sub-sampling) against an independent
// brute force: 64x64 point samples per pixel of a disc's patch written from the geometry
// (the patch is the disc seen from L', E = R I cos / |F - L'|^2), not from the library.
// docs/physics.md: 4x4 against 32x32 differs by 0.2-0.3 % at 64x64 pixels; the adaptive scheme must
// do far better, and be within the 1e-3 the acceptance checks allow, at small and large grids.
#include "../support/pixel_mean.hpp"
#include "reference/floor_map.hpp"
#include "scene_file.hpp"
#include "reference/map_error.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using glm::dvec3;

double brute_irradiance(dvec3 F, dvec3 L, dvec3 P, double r) {
    const dvec3 Lv{L.x, 2 * P.y - L.y, L.z};           // mirrored in the plane y = P.y
    const double s = (P.y - F.y) / (Lv.y - F.y);        // where F -> L' crosses the disc's plane
    const dvec3 Q = F + s * (Lv - F);
    if (glm::length(Q - P) > r) return 0.0;
    const dvec3 v = Lv - F;
    return v.y / std::pow(glm::dot(v, v), 1.5);
}

srefl::Image brute_map(const srefl::FloorGrid& g, dvec3 L, dvec3 P, double r, int k) {
    srefl::Image m(g.width, g.height);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            m.at(i, j) = float(srefl::test::pixel_mean(g, i, j, k, [&](dvec3 F) { return brute_irradiance(F, L, P, r); }));
    return m;
}

TEST(FloorMap, PixelMeansMatchBruteForce) {
    srefl::Scene scene;
    const dvec3 L{0.4, 1.1, -0.2}, P{0.1, 2, 0.05};
    scene.lights.push_back({L, 1.0});
    scene.objects.push_back({srefl::ObjectType::circle, P, 0.5, 1.0, {0, -1, 0}});
    for (int size : {32, 64, 128}) {
        const srefl::FloorGrid grid{-3.5, -2.5, 1.5, 2.5, size, size};
        const srefl::MapError e = srefl::compare_maps(srefl::ref::floor_map(scene, srefl::Method::exact, grid),
                                                      brute_map(grid, L, P, 0.5, 64));
        // 64x64 brute force is itself within ~1/128 px of the edge; the bound is 1/4 of 1e-3.
        std::printf("%dx%d: rel-L1 %.2e, IoU %.5f\n", size, size, e.rel_l1, e.iou);
        EXPECT_LT(e.rel_l1, 2.5e-4) << size;
        EXPECT_GT(e.iou, 0.99) << size;
    }
}

// Two lights over one plate whose patches abut: light A's ends at x = 0 where light B's begins
// (A at (0.75, 1, 0) and B at (-0.75, 1, 0) under the square [-0.5, 0.5]^2 at y = 2: patches
// x in [-3, 0] and [0, 3]), B three times as bright, so E steps at x = 0. Every lattice point of a
// pixel across x = 0 sees one lit term, A's or B's: the count stays 1 and only which term is lit
// changes. The pixel must be refined as any edge pixel is (before, the 5 x 5 trapezoid took it:
// 0.375 of the pixel for A's side where 0.26 is, 9.2 % off). Truth: 256 x 256 midpoint samples.
// Bound 1.5 %: the 32 x 32 grid puts the edge at 9/32 = 0.281 for 0.26, 1.5 % of the pixel's mean.
TEST(FloorMap, AnEdgeWhereOneTermEndsAsAnotherBeginsIsRefined) {
    const std::string plate = R"("objects": [{"type": "polygon", "vertices": [[-0.5, 2, -0.5], [0.5, 2, -0.5], [0.5, 2, 0.5], [-0.5, 2, 0.5]]}])";
    const srefl::Scene scene = srefl::parse_scene(
        R"({"lights": [{"position": [0.75, 1, 0]}, {"position": [-0.75, 1, 0], "intensity": 3}], )" + plate + "}");
    // Pixel (3, 3) covers x in [-0.026, 0.074] (the step at 0.26 of it; no lattice point at 0).
    const srefl::FloorGrid grid{-0.326, -0.3, 0.274, 0.3, 6, 6};
    const srefl::Image map = srefl::ref::floor_map(scene, srefl::Method::exact, grid);
    for (int j = 0; j < 6; ++j) {
        const double truth = srefl::test::pixel_mean(grid, 3, j, 256, [&](dvec3 F) {
            return srefl::ref::floor_irradiance(scene, srefl::Method::exact, F);
        });
        std::printf("row %d: map %.6g, 256x256 mean %.6g\n", j, map.at(3, j), truth);
        EXPECT_NEAR(map.at(3, j), truth, 1.5e-2 * truth) << "row " << j;
    }
}

TEST(FloorMap, RowsRunAlongZFromZ0) {
    // A patch placed near z0 must appear in the top rows (row 0 covers z0), near x1 at the right.
    srefl::Scene scene;
    scene.lights.push_back({{0, 1, 0}, 1.0});
    scene.objects.push_back({srefl::ObjectType::circle, {0, 2, 0}, 0.2, 1.0, {0, -1, 0}});
    const srefl::FloorGrid grid{-0.2, -2.7, 2.8, 0.3, 30, 30};  // the patch (radius 0.6 at 0) is top-left
    const srefl::Image m = srefl::ref::floor_map(scene, srefl::Method::exact, grid);
    EXPECT_GT(m.at(2, 27), 0.0f);    // x = 0.0, z = 0.0: lit
    EXPECT_EQ(m.at(27, 2), 0.0f);    // x = 2.6, z = -2.5: dark
}

}  // namespace
