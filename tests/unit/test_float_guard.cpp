// The float32 guards (host/draw/float_guard.hpp): where rounding would put a light on a disc's or
// a polygon's plane, or on a sphere's or a cylinder's surface, the uploaded floats are moved a few
// ULP so the shader's own float test keeps the double scene's answer; elsewhere they are the plain
// rounding. And the polygons' route: the host's characteristic points where float32 cannot hold the
// per-fragment test at the map. (The maps these give: the catalog's *_tie and *_1e-8 cases and
// polygon_grazing_1e4, GPU rel-L1 1.0 or 5.2e-3 without the guards, ~1e-7 with them.)
#include "draw/draw_list.hpp"
#include "draw/float_guard.hpp"
#include "floor_grid.hpp"
#include "scene_file.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

namespace {

using glm::dvec3;
using glm::vec3;

// The side of the plane (P, n) the shader sees the light on: dot(L - P, n) in float32.
float float_side(dvec3 L, vec3 Pf, dvec3 n) { return glm::dot(vec3(L) - Pf, vec3(n)); }

TEST(FloatGuard, PolygonKeepsTheLightsSideWhereRoundingTies) {
    // d = 1.05, the light 1e-7 d under it: float(yl) == float(d) (the catalog's polygon_h1e-7_tie).
    const double d = 1.05;
    const dvec3 L{0.2, d * (1 - 1e-7), 0.1}, P{0.0, d, 0.0}, n{0.0, -1.0, 0.0};
    ASSERT_EQ(float(L.y), float(d)) << "the case must tie, or it tests nothing";
    ASSERT_EQ(float_side(L, vec3(P), n), 0.0f);  // unguarded: the light sits in the float plane
    const std::vector<dvec3> V{{-0.5, d, -0.5}, {0.5, d, -0.5}, {0.5, d, 0.5}, {-0.5, d, 0.5}};
    const srefl::FloatPolygon f = srefl::float_polygon(P, n, V, {L});
    EXPECT_GT(float_side(L, f.center, n), 0.0f);  // the double side: (L - P).n = 1.05e-7 > 0
    // Moved by a few ULP only, and the vertices with it (the outline stays in the side test's plane).
    EXPECT_LT(glm::length(f.center - vec3(P)), 1e-6f);
    ASSERT_EQ(f.vertices.size(), V.size());
    for (size_t i = 0; i < V.size(); ++i) EXPECT_EQ(f.vertices[i] - vec3(V[i]), f.center - vec3(P));
}

TEST(FloatGuard, PolygonIsThePlainRoundingWhereNothingTies) {
    const dvec3 P{0.1, 2.0, -0.2}, n{0.0, -1.0, 0.0};
    const std::vector<dvec3> V{{-0.5, 2, -0.5}, {0.5, 2, -0.5}, {0.5, 2, 0.5}};
    const srefl::FloatPolygon f = srefl::float_polygon(P, n, V, {{0.3, 1.0, 0.2}, {-1.0, 0.5, 0.0}});
    EXPECT_EQ(f.center, vec3(P));
    for (size_t i = 0; i < V.size(); ++i) EXPECT_EQ(f.vertices[i], vec3(V[i]));
}

// The distance from the axis the shader's in-plane solver starts from, in float32.
float float_across(dvec3 L, vec3 Cf, dvec3 axis) {
    const vec3 V = vec3(L) - Cf, a(axis);
    return glm::length(V - glm::dot(V, a) * a);
}

TEST(FloatGuard, CylinderKeepsTheLightOutsideWhereRoundingTies) {
    // A horizontal can (axis x, r = 0.4 about y = 2) and a light 1e-8 r under its surface.
    const dvec3 C{0.0, 2.0, 0.0}, axis{1.0, 0.0, 0.0};
    const double r = 0.4;
    const dvec3 L{0.0, 1.6 - 0.4e-8, 0.0};
    ASSERT_GT(2.0 - L.y, r);                                  // outside in double
    ASSERT_LE(float_across(L, vec3(C), axis), float(r));      // on or inside in float: the tie
    const float rf = srefl::float_cylinder_radius(C, axis, r, {L});
    EXPECT_LT(rf, float_across(L, vec3(C), axis));
    EXPECT_GT(rf, float(r) * (1.0f - 1e-6f));  // a few ULP, not a visible change of the can
}

TEST(FloatGuard, CylinderIsThePlainRoundingWhereNothingTies) {
    const dvec3 C{0.0, 2.0, 0.0}, axis{0.0, 0.0, 1.0};
    // A light beside the can, and one beyond its cap within r of the axis (it reflects nothing,
    // in double as in float: left alone).
    const std::vector<dvec3> lights{{1.0, 1.0, 0.0}, {0.0, 2.1, 5.0}};
    EXPECT_EQ(srefl::float_cylinder_radius(C, axis, 0.4, lights), 0.4f);
}

TEST(FloatGuard, SphereAndDiscTies) {
    // The sphere: float(D) == float(r) for a light 1e-7 r under it (sphere_touching_1e-7).
    const dvec3 C{0.0, 2.0, 0.0};
    const double r = 0.5;
    const dvec3 L{0.0, 2.0 - r * (1 + 1e-7), 0.0};
    const float rf = srefl::float_sphere_radius(C, r, {L});
    EXPECT_LT(rf, glm::length(vec3(L) - vec3(C)));
    EXPECT_EQ(srefl::float_sphere_radius(C, r, {{0.3, 0.8, 0.2}}), float(r));
    // The disc at d = 1.05 (circle_h1e-7_tie).
    const dvec3 Ld{0.2, 1.05 * (1 - 1e-7), 0.1}, P{0.0, 1.05, 0.0}, n{0.0, -1.0, 0.0};
    EXPECT_GT(float_side(Ld, srefl::float_disc_center(P, n, {Ld}), n), 0.0f);
}

srefl::Scene plate_scene(double xl) {
    return srefl::parse_scene(R"({"light": {"position": [)" + std::to_string(xl) +
                              R"(, 1.0, 0.0]}, "objects": [{"type": "polygon", "vertices":
        [[-0.5, 2, -0.5], [0.5, 2, -0.5], [0.5, 2, 0.5], [-0.5, 2, 0.5]]}]})");
}

TEST(FloatGuard, PolygonsTakeHostPatchesOnlyWhereFloat32CannotHoldThem) {
    srefl::DrawListOptions opt;  // the exact method
    // An ordinary plate: the inverse test, no characteristic points compiled in.
    const srefl::FloorGrid near{-3.0, -3.0, 3.0, 3.0, 64, 64};
    opt.extent = &near;
    EXPECT_FALSE(srefl::make_draw_list(plate_scene(0.3), opt).polygon_patches);
    // The light 2e4 to the side, the map around its patch 4e4 away (polygon_grazing_1e4).
    const srefl::FloorGrid far{39990.0, -10.0, 40010.0, 10.0, 64, 64};
    opt.extent = &far;
    EXPECT_TRUE(srefl::make_draw_list(plate_scene(-20000.37), opt).polygon_patches);
    // The paper's method always takes them.
    opt.method = srefl::Method::paper;
    opt.extent = &near;
    EXPECT_TRUE(srefl::make_draw_list(plate_scene(0.3), opt).polygon_patches);
}

}  // namespace
