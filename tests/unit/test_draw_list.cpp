// The draw list (host/draw/draw_list.hpp) and the packing of its blocks (host/draw/pack_blocks.hpp),
// GL-free: the order and counts the shader relies on, and bytes that decode to the scene's values
// relative to the origin, block by block the size host/shader_interface.hpp gives.
#include "draw/draw_list.hpp"
#include "draw/footprint_terms.hpp"
#include "draw/pack_blocks.hpp"
#include "reference/polygon.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cstring>

namespace {

using namespace srefl;

Object circle(glm::dvec3 center, glm::dvec3 normal) {
    Object o;
    o.type = ObjectType::circle;
    o.center = center;
    o.normal = glm::normalize(normal);
    o.radius = 0.5;
    o.reflectance = 0.9;
    return o;
}

Scene two_lights_three_circles() {
    Scene s;
    s.lights = {{{0.0, 1.0, 0.0}, 10.0}, {{0.0, 9.0, 0.0}, 5.0}};  // the second above every circle
    s.objects = {circle({0, 3, 0}, {0.2, -1, 0}), circle({1, 2, 0}, {0, -1, 0}), circle({-1, 2, 0}, {0, 1, 0})};
    return s;
}

TEST(DrawList, HorizontalCirclesFirstAndCounted) {
    const Scene s = two_lights_three_circles();
    const DrawList d = make_draw_list(s, {Method::exact, false});
    ASSERT_EQ(d.circles.size(), 3u);
    EXPECT_EQ(d.horizontal_circles, 2);
    EXPECT_EQ(d.circles[0].center.x, 1.0);  // stable: the horizontal ones in scene order, then the tilted one
    EXPECT_EQ(d.circles[1].center.x, -1.0);
    EXPECT_EQ(d.circles[2].center.x, 0.0);
    const FloorVariant v = variant_of(d, Method::paper);
    EXPECT_EQ(v.horizontal_circles, 2);
    EXPECT_EQ(v.circles, 3);
    EXPECT_EQ(v.lights, 2);
}

TEST(DrawList, CullingDropsTheLightAboveAndEveryLightKeepsIt) {
    Scene s = two_lights_three_circles();
    s.objects.erase(s.objects.begin());  // the horizontal circles alone: the light above reaches no floor
    const DrawList culled = make_draw_list(s, {});
    ASSERT_EQ(culled.lights.size(), 1u);  // the light at y = 9 reflects upwards off both
    EXPECT_EQ(culled.lights[0].position.y, 1.0);
    DrawListOptions every;
    every.every_light = true;
    const DrawList all = make_draw_list(s, every);
    EXPECT_EQ(all.lights.size(), 2u);
    EXPECT_EQ(all.circles.size(), culled.circles.size());  // objects still culled alike
}

// The footprint route (draw/footprint_terms.hpp) has no footprint for a cone: its term stays on
// the full floor beside a disc drawn over its footprint (else the camera view's floor lost it).
TEST(DrawList, FootprintsKeepTheConesOnTheFullFloor) {
    Scene s = two_lights_three_circles();
    s.objects.resize(2);  // a tilted disc and a horizontal one
    Object cone;
    cone.type = ObjectType::cone;
    cone.center = {2.0, 3.0, 0.0}, cone.axis = {0.0, 1.0, 0.0}, cone.height = 1.0, cone.radius = 0.3, cone.radius1 = 0.6;
    s.objects.push_back(cone);
    const DrawList d = make_draw_list(s, {Method::exact, false});
    ASSERT_EQ(d.cones.size(), 1u);
    const FootprintSplit split = split_footprints(d, Method::exact, [](const std::vector<glm::dvec2>&) { return 0.0; });
    EXPECT_FALSE(split.terms.empty()) << "the horizontal disc's patch is bounded";
    ASSERT_EQ(split.full_floor.cones.size(), 1u);
    EXPECT_EQ(split.full_floor.cones[0].radius1, 0.6);
    for (const FootprintTerm& t : split.terms) EXPECT_TRUE(t.drawn.cones.empty());
}

TEST(PackBlocks, BytesDecodeRelativeToTheOrigin) {
    const Scene s = two_lights_three_circles();
    const DrawList d = make_draw_list(s, {Method::exact, false});
    const glm::dvec3 origin{100.0, 0.0, -50.0};
    const std::vector<PackedBlock> blocks = pack_floor_blocks(d, origin);
    const std::vector<BlockLayout> layouts = floor_block_layouts(block_counts(d));
    ASSERT_EQ(blocks.size(), layouts.size());
    for (size_t k = 0; k < blocks.size(); ++k) {
        EXPECT_EQ(blocks[k].binding, layouts[k].binding);
        EXPECT_EQ(blocks[k].bytes.size(), layouts[k].size) << layouts[k].name;
    }
    LightStd140 light1;
    std::memcpy(&light1, blocks[0].bytes.data() + sizeof(LightStd140), sizeof light1);
    EXPECT_EQ(light1.position[0], -100.0f);
    EXPECT_EQ(light1.position[1], 9.0f);
    EXPECT_EQ(light1.position[2], 50.0f);
    EXPECT_EQ(light1.intensity, 5.0f);
    ASSERT_EQ(blocks[1].binding, kBindingCircles);
    CircleNormalStd140 n2;  // the third circle drawn (the tilted one), in the second array
    std::memcpy(&n2, blocks[1].bytes.data() + 3 * sizeof(CircleCenterStd140) + 2 * sizeof(CircleNormalStd140), sizeof n2);
    EXPECT_FLOAT_EQ(n2.normal[0], float(glm::normalize(glm::dvec3(0.2, -1, 0)).x));
    EXPECT_EQ(n2.reflectance, 0.9f);
}

// Polygons and cylinders: routed to their vectors in scene order; the polygon pairs under the
// paper's method only, holding ref::polygon_patch_paper's corners relative to the origin.
TEST(PackBlocks, PolygonsAndCylinders) {
    Scene s;
    s.lights = {{{0.2, 1.0, 0.1}, 2.0}};
    Object square;
    square.type = ObjectType::polygon;
    square.vertices = {{-0.5, 2, -0.5}, {0.5, 2, -0.5}, {0.5, 2, 0.5}, {-0.5, 2, 0.5}};
    square.center = {0, 2, 0};
    square.normal = {0, 1, 0};
    square.radius = 0.71;
    square.reflectance = 0.5;
    Object can;
    can.type = ObjectType::cylinder;
    can.center = {0, 2, 2};
    can.axis = {1, 0, 0};
    can.radius = 0.3;
    can.height = 1.5;
    can.reflectance = 0.25;
    s.objects = {can, square};
    s.occlusion = false;  // without an extent every pair would be tested: SreflOcclusion (test_occlusion_compose.cpp)
    const glm::dvec3 origin{10.0, 0.0, -20.0};
    for (Method m : {Method::exact, Method::paper}) {
        const DrawList d = make_draw_list(s, {m, false});
        ASSERT_EQ(d.polygons.size(), 1u);
        ASSERT_EQ(d.cylinders.size(), 1u);
        EXPECT_EQ(d.polygon_patches, m == Method::paper);
        const std::vector<PackedBlock> blocks = pack_floor_blocks(d, origin);
        const std::vector<BlockLayout> layouts = floor_block_layouts(block_counts(d));
        ASSERT_EQ(blocks.size(), layouts.size());
        ASSERT_EQ(blocks.size(), m == Method::paper ? 4u : 3u);  // lights, polygons, [pairs,] cylinders
        for (size_t k = 0; k < blocks.size(); ++k) EXPECT_EQ(blocks[k].bytes.size(), layouts[k].size) << layouts[k].name;
        ASSERT_EQ(blocks[1].binding, kBindingPolygons);
        PolygonVertexStd140 v2;
        std::memcpy(&v2, blocks[1].bytes.data() + 2 * sizeof v2, sizeof v2);
        EXPECT_EQ(v2.position[0], 0.5f - 10.0f);
        EXPECT_EQ(v2.position[2], 0.5f + 20.0f);
        PolygonPlaneStd140 plane;
        std::memcpy(&plane, blocks[1].bytes.data() + 16 * sizeof(PolygonVertexStd140), sizeof plane);
        EXPECT_EQ(plane.count, 4.0f);
        EXPECT_EQ(plane.center[1], 2.0f);
        const PackedBlock& cyl = blocks.back();
        ASSERT_EQ(cyl.binding, kBindingCylinders);
        CylinderAxisStd140 axis;
        std::memcpy(&axis, cyl.bytes.data() + sizeof(CylinderCenterStd140), sizeof axis);
        EXPECT_EQ(axis.axis[0], 1.0f);
        EXPECT_EQ(axis.height, 1.5f);
        if (m == Method::paper) {
            ASSERT_EQ(blocks[2].binding, kBindingPolygonPairs);
            const ref::PolygonPatch want = ref::polygon_patch_paper(
                s.lights[0].position - origin, square.center - origin, square.normal,
                ref::polygon_vertices({square.vertices[0] - origin, square.vertices[1] - origin,
                                       square.vertices[2] - origin, square.vertices[3] - origin}),
                4);
            ASSERT_TRUE(want.bounded);
            PolygonCornerStd140 c1;
            std::memcpy(&c1, blocks[2].bytes.data() + sizeof c1, sizeof c1);
            EXPECT_FLOAT_EQ(c1.position[0], float(want.points[1].x));
            EXPECT_FLOAT_EQ(c1.position[2], float(want.points[1].z));
            PolygonPatchStd140 p;
            std::memcpy(&p, blocks[2].bytes.data() + 16 * sizeof(PolygonCornerStd140), sizeof p);
            EXPECT_EQ(p.count, 4.0f);
            EXPECT_EQ(p.power, 1.0f);  // R I = 0.5 x 2
            EXPECT_FLOAT_EQ(p.virtual_light[1], 3.0f);  // L mirrored in y = 2
        }
    }
}

TEST(PackBlocks, PastTheLimitsThrows) {
    DrawList d;
    d.lights.resize(kMaxLights + 1, Light{{0, 1, 0}, 1.0});
    EXPECT_THROW(pack_floor_blocks(d, {}), BlockLimitError);
}

}  // namespace
