// Scene loading and validation (contract: "Scene file"): every invalid case names its field.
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

const char* kValid = R"({
  "light":   {"position": [0.5, 1.0, 0.0], "intensity": 1.0},
  "objects": [
    {"type": "circle", "center": [0, 2, 0], "radius": 0.5, "reflectance": 1.0},
    {"type": "sphere", "center": [0, 2, 0], "radius": 0.5, "reflectance": 0.9}
  ],
  "floor":   {"albedo": 0.8},
  "camera":  {"position": [0, 4, 8], "target": [0, 0, 0], "fov_deg": 45}
})";

TEST(Scene, ContractExampleLoads) {
    const srefl::Scene s = srefl::parse_scene(kValid);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].position, glm::dvec3(0.5, 1.0, 0.0));
    ASSERT_EQ(s.objects.size(), 2u);
    EXPECT_EQ(s.objects[0].type, srefl::ObjectType::circle);
    EXPECT_EQ(s.objects[0].normal, glm::dvec3(0, -1, 0));
    EXPECT_EQ(s.objects[1].type, srefl::ObjectType::sphere);
    EXPECT_DOUBLE_EQ(s.objects[1].reflectance, 0.9);
    EXPECT_DOUBLE_EQ(s.floor_albedo, 0.8);
    EXPECT_DOUBLE_EQ(s.camera.fov_deg, 45.0);
}

TEST(Scene, DefaultsAndLightsList) {
    const srefl::Scene s = srefl::parse_scene(R"({"lights": [{"position": [0, 1, 0]}, {"position": [1, 1, 0],
        "intensity": 2}], "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1,
        "normal": [0, 2, 0]}]})");
    ASSERT_EQ(s.lights.size(), 2u);
    EXPECT_DOUBLE_EQ(s.lights[0].intensity, 1.0);
    EXPECT_DOUBLE_EQ(s.lights[1].intensity, 2.0);
    EXPECT_DOUBLE_EQ(s.objects[0].reflectance, 1.0);
    EXPECT_EQ(s.objects[0].normal, glm::dvec3(0, 1, 0));  // normalized
}

struct Bad {
    const char* json;
    const char* field;  // the error must start with it
};

class SceneInvalid : public ::testing::TestWithParam<Bad> {};

TEST_P(SceneInvalid, NamesTheField) {
    const std::string e = error_of(GetParam().json);
    ASSERT_FALSE(e.empty()) << "accepted: " << GetParam().json;
    EXPECT_EQ(e.rfind(std::string(GetParam().field) + ":", 0), 0u) << e;
}

#define OBJ(o) R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1}, )" o "]}"

INSTANTIATE_TEST_SUITE_P(
    Contract, SceneInvalid,
    ::testing::Values(
        Bad{"{", "not valid JSON"}, Bad{"[]", ""}, Bad{R"({"objects": []})", "light"},
        Bad{R"({"light": {"position": [0, 1, 0]}, "objects": [], "extra": 1})", "extra"},
        Bad{R"({"light": {"position": [0, 1, 0], "color": 1}, "objects": []})", "light.color"},
        Bad{R"({"light": {"position": [0, 1]}, "objects": []})", "light.position"},
        Bad{R"({"light": {"position": [0, "1", 0]}, "objects": []})", "light.position[1]"},
        Bad{R"({"light": {"position": [0, 1e999, 0]}, "objects": []})", "light.position[1]"},
        Bad{R"({"light": {"position": [0, 1, 0], "intensity": -1}, "objects": []})", "light.intensity"},
        Bad{R"({"light": {"position": [0, 1, 0]}})", "objects"},
        Bad{R"({"lights": [], "objects": []})", "lights"},
        Bad{R"({"lights": [{"position": [0, 1, 0]}, {"position": true}], "objects": []})", "lights[1].position"},
        Bad{OBJ(R"({"type": "circle", "center": [0, 2, 0], "radius": 0})"), "objects[1].radius"},
        Bad{OBJ(R"({"type": "circle", "center": [0, 2, 0], "radius": -2})"), "objects[1].radius"},
        Bad{OBJ(R"({"type": "circle", "center": [0, 2, 0], "radius": "1"})"), "objects[1].radius"},
        Bad{OBJ(R"({"type": "circle", "center": [0, 2, 0]})"), "objects[1].radius"},
        Bad{OBJ(R"({"type": "cube", "center": [0, 2, 0], "radius": 1})"), "objects[1].type"},
        Bad{OBJ(R"({"center": [0, 2, 0], "radius": 1})"), "objects[1].type"},
        Bad{OBJ(R"({"type": "circle", "center": [0, 2, 0], "radius": 1, "reflectance": 1.5})"), "objects[1].reflectance"},
        Bad{OBJ(R"({"type": "circle", "center": [0, 2, 0], "radius": 1, "reflectance": -0.1})"), "objects[1].reflectance"},
        Bad{OBJ(R"({"type": "circle", "center": [0, 2, 0], "radius": 1, "normal": [0, 0, 0]})"), "objects[1].normal"},
        Bad{OBJ(R"({"type": "sphere", "center": [0, 2, 0], "radius": 1, "normal": [0, 1, 0]})"), "objects[1].normal"},
        Bad{OBJ(R"({"type": "sphere", "center": [0, 1.5, 0], "radius": 1})"), "objects[1]"},  // light inside
        Bad{OBJ(R"({"type": "sphere", "center": [0, 2, 0], "radius": 1})"), "objects[1]"},    // light on it
        Bad{OBJ(R"({"type": "circle", "center": [0, 2, 0], "radius": 1, "size": 1})"), "objects[1].size"},
        Bad{R"({"light": {"position": [0, 1, 0]}, "objects": [], "floor": {"albedo": 2}})", "floor.albedo"},
        Bad{R"({"light": {"position": [0, 1, 0]}, "objects": [], "camera": {"fov_deg": 0}})", "camera.fov_deg"}));

}  // namespace
