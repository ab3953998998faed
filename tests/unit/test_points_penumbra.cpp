// `points` for a horizontal disc and a light with a size: the penumbra's inner and outer radii
// against the exact reference (floor_irradiance, the floor map's point values): the inner radius
// is where E starts to drop below the point formula (the whole light seen through the disc), the
// outer where it reaches 0. Found by bisection along a radius of the patch.
#include "points.hpp"
#include "reference/circle.hpp"
#include "reference/floor_map.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <cstdio>
#include <functional>

namespace {

using glm::dvec3;

// The x in [lo, hi] where pred switches from true to false (pred(lo) true, pred(hi) false).
double switch_point(const std::function<bool(double)>& pred, double lo, double hi) {
    for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (pred(mid) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

TEST(PointsPenumbra, RadiiAreWhereTheReferenceDropsAndVanishes) {
    for (double rho : {0.01, 0.1, 0.3}) {
        char text[256];
        std::snprintf(text, sizeof text, R"({"light": {"position": [0, 1, 0], "radius": %.17g},
            "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1.0}]})", rho);
        const srefl::Scene scene = srefl::parse_scene(text);
        const nlohmann::json p = srefl::points_json(scene)[0];
        ASSERT_TRUE(p.contains("penumbra"));
        const double inner = p["penumbra"]["inner"], outer = p["penumbra"]["outer"], r1 = p["radius"];
        EXPECT_LT(inner, r1);
        EXPECT_GT(outer, r1);
        const dvec3 Lv = srefl::ref::mirror_virtual_light(scene.lights[0].position, {0, 2, 0}, {0, -1, 0});
        auto E = [&](double x) { return srefl::ref::floor_irradiance(scene, srefl::Method::exact, {x, 0.0, 0.0}); };
        // Umbra: E equals the point formula at L' (to the cone quadrature's 1e-9 and rounding).
        const double x_inner = switch_point([&](double x) { return E(x) >= srefl::ref::point_irradiance({x, 0, 0}, Lv, 1.0) * (1.0 - 3e-9); }, 0.0, r1);
        const double x_outer = switch_point([&](double x) { return E(x) > 0.0; }, r1, 10.0);
        std::printf("rho %.2f: inner %.6f (reference %.6f), outer %.6f (reference %.6f)\n", rho, inner, x_inner, outer, x_outer);
        // Past the umbra's edge the lost sliver of the light grows as depth^(3/2), so a threshold of
        // 3e-9 of E (above the quadrature's 1e-9) finds the edge only to ~2e-6 (1e-7 gave 1.7e-5,
        // measured): 5e-6. The outer switch is sharp (E > 0), 1e-6.
        EXPECT_NEAR(inner, x_inner, 5e-6) << rho;
        EXPECT_NEAR(outer, x_outer, 1e-6) << rho;
    }
}

TEST(PointsPenumbra, OnlyForASizedLight) {
    const srefl::Scene scene = srefl::parse_scene(R"({"light": {"position": [0, 1, 0]},
        "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1.0}]})");
    EXPECT_FALSE(srefl::points_json(scene)[0].contains("penumbra"));
}

}  // namespace
