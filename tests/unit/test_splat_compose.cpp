// The photon splat's programs (host/gl/splat_pass.hpp): a scene of point lights links only the
// point pass, whose composed text holds no size code (the words test_shader_compose.cpp looks for
// in the floor shaders); a light with a size links its own pass, from the light's surface; a
// scene of both links both.
#include "gl/splat_pass.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cctype>

namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

const char* kSizeWords[] = {"sized", "light_size", "penumbra", "radius rho", "light_origin"};

TEST(SplatCompose, PointLightsLinkNoSizeCode) {
    // radius 0 (the field given) is a point light, as an absent one.
    for (const char* json :
         {R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})",
          R"({"light": {"position": [0, 1, 0], "radius": 0}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})"}) {
        const std::vector<std::string> sources = srefl::splat_photon_sources(srefl::parse_scene(json));
        ASSERT_EQ(sources.size(), 1u) << json;
        EXPECT_EQ(sources[0], srefl::splat_photon_source(false));
        const std::string text = lower(sources[0]);
        for (const char* word : kSizeWords) EXPECT_EQ(text.find(word), std::string::npos) << word;
        EXPECT_NE(text.find("void srefl_photon_bin("), std::string::npos);
    }
}

TEST(SplatCompose, SizedLightsLinkTheSurfacePass) {
    const srefl::Scene sized = srefl::parse_scene(
        R"({"light": {"position": [0, 1, 0], "radius": 0.1}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})");
    const std::vector<std::string> sources = srefl::splat_photon_sources(sized);
    ASSERT_EQ(sources.size(), 1u);
    EXPECT_NE(sources[0].find("vec3 srefl_sized_light_origin("), std::string::npos);
    EXPECT_NE(sources[0].find("#define SREFL_HOST_PHOTON_ORIGIN(h, d) srefl_sized_light_origin("), std::string::npos);
    EXPECT_NE(sources[0].find("srefl_photon_bin(SREFL_HOST_PHOTON_ORIGIN(h, d), d)"), std::string::npos);

    const srefl::Scene both = srefl::parse_scene(
        R"({"lights": [{"position": [0, 1, 0], "radius": 0.1}, {"position": [0.5, 1, 0]}],
            "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})");
    const std::vector<std::string> two = srefl::splat_photon_sources(both);
    ASSERT_EQ(two.size(), 2u);
    EXPECT_EQ(two[0], srefl::splat_photon_source(false));
    EXPECT_EQ(two[1], srefl::splat_photon_source(true));
    // A pair that cannot reach the floor links nothing (the light under the floor is invalid, so:
    // reflectance 0).
    const srefl::Scene dark = srefl::parse_scene(
        R"({"light": {"position": [0, 1, 0], "radius": 0.1}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5, "reflectance": 0}]})");
    EXPECT_TRUE(srefl::splat_photon_sources(dark).empty());
}

}  // namespace
