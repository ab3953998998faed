// The light's "radius" (contract: "Lights with a size"): parsed, defaulted, and a light sphere
// that meets an object or the floor is refused naming light.radius / lights[k].radius.
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <string>

namespace {

std::string error_of(const std::string& json) {
    try {
        srefl::parse_scene(json);
    } catch (const srefl::SceneError& e) {
        return e.what();
    }
    return "";
}

std::string one_light(const std::string& light, const std::string& object) {
    return R"({"light": )" + light + R"(, "objects": [)" + object + "]}";
}

const std::string kDisc = R"({"type": "circle", "center": [0, 2, 0], "radius": 1.0})";
const std::string kSphere = R"({"type": "sphere", "center": [0, 2, 0], "radius": 0.5})";

TEST(SceneLightRadius, DefaultsToAPoint) {
    const srefl::Scene s = srefl::parse_scene(one_light(R"({"position": [0, 1, 0]})", kDisc));
    EXPECT_EQ(s.lights[0].radius, 0.0);
}

TEST(SceneLightRadius, Parsed) {
    const srefl::Scene s = srefl::parse_scene(one_light(R"({"position": [0, 1, 0], "radius": 0.25})", kDisc));
    EXPECT_EQ(s.lights[0].radius, 0.25);
}

TEST(SceneLightRadius, NegativeOrNotANumber) {
    EXPECT_EQ(error_of(one_light(R"({"position": [0, 1, 0], "radius": -0.1})", kDisc)).rfind("light.radius: must be >= 0", 0), 0u);
    EXPECT_EQ(error_of(one_light(R"({"position": [0, 1, 0], "radius": "big"})", kDisc)).rfind("light.radius: must be a number", 0), 0u);
}

TEST(SceneLightRadius, MeetsTheFloor) {
    EXPECT_EQ(error_of(one_light(R"({"position": [3, 0.5, 0], "radius": 0.6})", kDisc)).rfind("light.radius: the light sphere meets the floor", 0), 0u);
    EXPECT_EQ(error_of(one_light(R"({"position": [3, 0.5, 0], "radius": 0.5})", kDisc)), "");  // touching is allowed
}

// A disc: the distance from the light's center to the disc's nearest point (not to its plane).
TEST(SceneLightRadius, MeetsADisc) {
    // Below the center: distance 1 to the plane = to the disc.
    EXPECT_NE(error_of(one_light(R"({"position": [0, 1.2, 0], "radius": 0.81})", kDisc)).find("light.radius: the light sphere meets objects[0]"), std::string::npos);
    EXPECT_EQ(error_of(one_light(R"({"position": [0, 1.2, 0], "radius": 0.79})", kDisc)), "");
    // Beside the rim: the plane is 0.1 away but the rim sqrt(0.5^2 + 0.1^2) = 0.51.
    EXPECT_EQ(error_of(one_light(R"({"position": [1.5, 1.9, 0], "radius": 0.5})", kDisc)), "");
    EXPECT_NE(error_of(one_light(R"({"position": [1.5, 1.9, 0], "radius": 0.52})", kDisc)).find("meets objects[0]"), std::string::npos);
}

TEST(SceneLightRadius, MeetsASphere) {
    // |L - C| = 1, r = 0.5: radius 0.5 touches (allowed), 0.51 meets.
    EXPECT_EQ(error_of(one_light(R"({"position": [0, 1, 0], "radius": 0.5})", kSphere)), "");
    EXPECT_NE(error_of(one_light(R"({"position": [0, 1, 0], "radius": 0.51})", kSphere)).find("light.radius: the light sphere meets objects[0]"), std::string::npos);
}

TEST(SceneLightRadius, NamesTheLightOfMany) {
    const std::string json = R"({"lights": [{"position": [2, 1, 0]}, {"position": [0, 1, 0], "radius": 1.5}],
                                 "objects": [)" + kDisc + "]}";
    EXPECT_EQ(error_of(json).rfind("lights[1].radius: ", 0), 0u) << error_of(json);
}

TEST(SceneLightRadius, DistanceToADiscRimAndFace) {
    srefl::Object disc;
    disc.center = {0, 2, 0}, disc.radius = 1.0, disc.normal = {0, -1, 0};
    EXPECT_DOUBLE_EQ(srefl::light_object_distance({0.5, 1.0, 0.0}, disc), 1.0);     // over the face
    EXPECT_DOUBLE_EQ(srefl::light_object_distance({4.0, 6.0, 0.0}, disc), 5.0);     // to the rim (3, 4)
    EXPECT_DOUBLE_EQ(srefl::light_object_distance({0.0, 2.0, 1.5}, disc), 0.5);     // in the plane
}

}  // namespace
