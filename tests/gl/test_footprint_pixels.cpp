// Draw only where there is light (issue 15): the real-time floor map drawn with each bounded
// term over its footprint (MapPassOptions::footprints) against the same map drawn full-screen.
// Every fragment of the footprint draw runs the same term at the same pixel as the full pass,
// so the maps differ only in the order the terms are added (float32 rounding, ~1e-7 of a
// pixel's value); a footprint that cut a patch would leave lit pixels out: rel-L1 <= 1e-6 (the
// issue's bound) catches a single missing pixel of a patch (1/area of the patch, 1e-4 here).
#include "../support/gl_fixture.hpp"
#include "gl/map_pass.hpp"
#include "reference/map_error.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cstdio>

namespace {

using namespace srefl;

Object disc(glm::dvec3 center, double r, glm::dvec3 normal = {0, -1, 0}) {
    Object o;
    o.center = center, o.radius = r, o.normal = glm::normalize(normal);
    return o;
}

Object plate(double y, double a) {
    Object o;
    o.type = ObjectType::polygon;
    o.vertices = {{a, y, 0}, {0, y, -a}, {-a, y, 0}, {0, y, a}};
    o.center = {0, y, 0}, o.normal = {0, 1, 0}, o.radius = a;
    return o;
}

Object sphere(glm::dvec3 center, double r) {
    Object o;
    o.type = ObjectType::sphere, o.center = center, o.radius = r;
    return o;
}

Object can(glm::dvec3 center) {
    Object o;
    o.type = ObjectType::cylinder, o.center = center, o.axis = {1, 0, 0}, o.radius = 0.3, o.height = 1.5;
    return o;
}

Scene scene_of(std::vector<Light> lights, std::vector<Object> objects) {
    Scene s;
    s.lights = std::move(lights), s.objects = std::move(objects);
    s.occlusion = false;
    return s;
}

Light light(glm::dvec3 p, double radius = 0.0) {
    Light l;
    l.position = p, l.radius = radius;
    return l;
}

struct Case {
    const char* name;
    Scene scene;
};

std::vector<Case> cases() {
    return {
        {"horizontal_disc", scene_of({light({0.5, 1, 0})}, {disc({0, 2, 0}, 0.5)})},
        {"tilted_disc", scene_of({light({0.3, 1, 0.2})}, {disc({0, 2, 0}, 0.6, {0.3, -1, 0.2})})},
        {"polygon", scene_of({light({0.2, 1, 0.1})}, {plate(2.0, 0.5)})},
        {"sized_light", scene_of({light({0.5, 1, 0}, 0.15)}, {disc({0, 2, 0}, 0.5), disc({1.5, 2.2, 1}, 0.4, {0.2, -1, 0})})},
        {"several_objects",
         scene_of({light({0.1, 1, 0.05}), light({-0.6, 1.3, 0.4})},
                  {disc({0, 2, 0}, 0.4), disc({2, 2.5, -1}, 0.5, {-0.3, -1, 0.1}), plate(2.2, 0.4), sphere({-2, 2, 1}, 0.4),
                   can({1, 2.5, 2})})},
    };
}

MapPassOptions real_time(bool footprints) {
    MapPassOptions o;
    o.subsamples = 1;
    o.footprints = footprints;
    return o;
}

TEST(FootprintPixels_GL, EqualToTheFullScreenPass) {
    SREFL_REQUIRE_CONTEXT();
    const FloorGrid grid{-5, -5, 5, 5, 256, 256};
    for (const Case& c : cases())
        for (Method method : {Method::exact, Method::paper}) {
            MapPass full(c.scene, method, grid, real_time(false));
            MapPass drawn(c.scene, method, grid, real_time(true));
            const Image a = full.render(), b = drawn.render();
            const MapError e = compare_maps(b, a);
            std::printf("%-16s %-5s: %d terms over footprints (%.1f %% of the map), full pass keeps %d objects: rel-L1 %.2e, max %.2e\n",
                        c.name, to_string(method), drawn.footprint_terms(), 100.0 * drawn.footprint_share(),
                        drawn.variant().circles + drawn.variant().spheres + drawn.variant().polygons + drawn.variant().cylinders,
                        e.rel_l1, e.rel_max);
            ASSERT_TRUE(e.finite);
            EXPECT_GT(drawn.footprint_terms(), 0) << c.name;
            EXPECT_LT(drawn.footprint_share(), 1.0) << c.name;  // the footprints (overlaps counted twice) are not the whole map
            EXPECT_LE(e.rel_l1, 1e-6) << c.name << " " << to_string(method);
            double lit = 0.0;
            for (float v : a.pixels) lit += v > 0.0f;
            EXPECT_GT(lit, 1000) << c.name;  // the scene lights the map: the comparison means something
        }
}

TEST(FootprintPixels_GL, UnboundedTermsTakeTheFullFloorAndNoFootprintCode) {
    SREFL_REQUIRE_CONTEXT();
    const FloorGrid grid{-5, -5, 5, 5, 64, 64};
    // The exact sphere has no edge, a cylinder's patch is bounded along its axis only: no footprint
    // term, so the pass compiles no footprint program (they are compiled per term).
    const Scene s = scene_of({light({0.1, 1, 0.05})}, {sphere({0, 2, 0}, 0.5), can({1, 2.5, 1})});
    MapPass drawn(s, Method::exact, grid, real_time(true));
    EXPECT_EQ(drawn.footprint_terms(), 0);
    EXPECT_EQ(drawn.variant().spheres, 1);
    EXPECT_EQ(drawn.variant().cylinders, 1);
    // The floor command's pixel means (4x4 lattice, edge refinement) keep the full pass.
    MapPassOptions means;
    means.footprints = true;
    MapPass mean_pass(cases()[0].scene, Method::exact, grid, means);
    EXPECT_EQ(mean_pass.footprint_terms(), 0);
}

}  // namespace
