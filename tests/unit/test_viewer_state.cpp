// The viewer's keys (host/viewer/viewer_state.hpp), without a window.
#include "viewer/viewer_state.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

namespace srefl {
namespace {

Scene disc_scene() {
    return parse_scene(R"({"light": {"position": [0, 1, 0]},
        "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}],
        "camera": {"position": [0, 4, 8], "target": [0, 0, 0], "fov_deg": 45}})");
}

TEST(ViewerState, PairsMoveTheLightAndTheCameraByWholeSteps) {
    ViewerState s(disc_scene());
    for (char k : std::string("VVVBNNCYYSD")) EXPECT_FALSE(s.apply(k)) << k;
    EXPECT_DOUBLE_EQ(s.scene().lights[0].position.x, 0.2);  // +3 -1 steps of 0.1
    EXPECT_DOUBLE_EQ(s.scene().lights[0].position.y, 1.2);
    EXPECT_DOUBLE_EQ(s.scene().camera.position.x, 0.5);     // Y Y: +2 steps of 0.25
    EXPECT_DOUBLE_EQ(s.scene().camera.position.y, 4.25);
    EXPECT_DOUBLE_EQ(s.scene().camera.position.z, 8.0);     // S then D
    EXPECT_EQ(s.scene().camera.target, disc_scene().camera.target);
}

TEST(ViewerState, RefusesTheLightAtTheDiscOrTheFloor) {
    ViewerState s(disc_scene());
    for (int k = 0; k < 9; ++k) EXPECT_FALSE(s.apply('N'));
    const auto refused = s.apply('N');  // y = 1 + 10 (0.1) = 2 = d exactly: no reflection
    ASSERT_TRUE(refused);
    EXPECT_NE(refused->find("y < 2.00"), std::string::npos) << *refused;
    EXPECT_DOUBLE_EQ(s.scene().lights[0].position.y, 1.9);
    for (int k = 0; k < 18; ++k) EXPECT_FALSE(s.apply('M'));  // 1.9 - 1.8 = 0.1
    EXPECT_TRUE(s.apply('M'));                                // 0.0: on the floor
}

TEST(ViewerState, GrowsAndShrinksTheLightUntilItsSphereMeetsTheDisc) {
    ViewerState s(disc_scene());  // light at y = 1, the disc's plane at y = 2: distance 1
    EXPECT_TRUE(s.apply('H'));    // below 0: refused
    EXPECT_EQ(s.scene().lights[0].radius, 0.0);
    for (int k = 0; k < 49; ++k) EXPECT_FALSE(s.apply('G')) << k;
    EXPECT_NEAR(s.scene().lights[0].radius, 0.98, 1e-12);
    EXPECT_NE(s.status().find("radius 0.98"), std::string::npos) << s.status();
    const auto refused = s.apply('G');  // 1.00 would touch the floor (y = 1)
    ASSERT_TRUE(refused);
    EXPECT_NE(refused->find("radius"), std::string::npos) << *refused;
    EXPECT_NEAR(s.scene().lights[0].radius, 0.98, 1e-12);
    EXPECT_TRUE(s.apply('N'));  // up 0.1: the sphere (0.98) would meet the disc 0.9 away
    for (int k = 0; k < 49; ++k) EXPECT_FALSE(s.apply('h'));
    EXPECT_EQ(s.scene().lights[0].radius, 0.0);  // a point again, exactly
    EXPECT_EQ(s.status().find("radius"), std::string::npos);
}

TEST(ViewerState, SwitchesTheObjectUnlessTheLightWouldBeInside) {
    ViewerState s(disc_scene());
    EXPECT_FALSE(s.apply('L'));  // y 1 < sphere bottom 1.5
    EXPECT_EQ(s.scene().objects[0].type, ObjectType::sphere);
    EXPECT_FALSE(s.apply('k'));  // lower case too
    EXPECT_EQ(s.scene().objects[0].type, ObjectType::circle);
    for (int k = 0; k < 6; ++k) EXPECT_FALSE(s.apply('N'));  // y 1.6
    EXPECT_TRUE(s.apply('L'));
    EXPECT_EQ(s.scene().objects[0].type, ObjectType::circle);
}

// O cycles circle -> sphere -> polygon -> cylinder -> circle; each stays a valid mirror the light
// is below (the polygon's lowest vertex, the lying can's bottom).
TEST(ViewerState, ObjectKeyCyclesThroughTheFourKinds) {
    ViewerState s(disc_scene());
    const ObjectType order[] = {ObjectType::sphere, ObjectType::polygon, ObjectType::cylinder, ObjectType::circle};
    for (ObjectType want : order) {
        EXPECT_FALSE(s.apply('o'));
        EXPECT_EQ(s.scene().objects[0].type, want);
    }
    s.apply('O'), s.apply('O');  // a polygon
    const Object& p = s.scene().objects[0];
    ASSERT_EQ(p.vertices.size(), 4u);
    EXPECT_GT(glm::dot(glm::cross(p.vertices[1] - p.vertices[0], p.vertices[2] - p.vertices[0]), p.normal), 0.0);
    s.apply('O');
    EXPECT_EQ(s.scene().objects[0].axis, glm::dvec3(1, 0, 0));
    // Raise the light to the can's bottom (2 - 0.25): refused, as for the sphere.
    bool refused = false;
    for (int k = 0; k < 12 && !refused; ++k) refused = bool(s.apply('N'));
    EXPECT_TRUE(refused);
    EXPECT_LT(s.scene().lights[0].position.y, s.scene().objects[0].center.y - s.scene().objects[0].radius);
}

TEST(ViewerState, StatusShowsTheClosedFormPatch) {
    ViewerState s(disc_scene());
    for (char k : std::string("VVVVNN2")) s.apply(k);
    // h = 0.8, xs = -d xl/h = -1, r1 = r (2d - yl)/h = 1.75 (docs/physics.md, "Circle").
    EXPECT_EQ(s.status(), "light (0.40, 1.20, 0.00)  h 0.80  patch (-1.00, 0.00) r 1.75  circle  exact");
    s.apply('1');
    s.apply('R');
    EXPECT_EQ(s.settings().method, Method::paper);
    EXPECT_TRUE(s.settings().reflection_only);
    EXPECT_TRUE(s.settings().filtered_edges);  // the view's default
    s.apply('E');
    EXPECT_FALSE(s.settings().filtered_edges);
    EXPECT_NE(s.status().find("edges unfiltered"), std::string::npos);
    s.apply('e');
    EXPECT_TRUE(s.settings().filtered_edges);
    EXPECT_TRUE(s.apply('Q'));  // not a key
    EXPECT_FALSE(ViewerState::is_key('Q'));
}

}  // namespace
}  // namespace srefl
