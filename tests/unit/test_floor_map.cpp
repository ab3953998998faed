// The CPU floor map's pixel means (adaptive 4x4 / 16x16 sub-sampling) against an independent
// brute force: 64x64 point samples per pixel of a disc's patch written from the geometry
// (the patch is the disc seen from L', E = R I cos / |F - L'|^2), not from the library.
// docs/physics.md: 4x4 against 32x32 differs by 0.2-0.3 % at 64x64 pixels; the adaptive scheme must
// do far better, and be within the 1e-3 the acceptance checks allow, at small and large grids.
#include "../support/pixel_mean.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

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
