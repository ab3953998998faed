// The camera view's shadows of the direct light, host side: the composed view shader holds the
// shadow code only where asked and only the kinds drawn (checked on the text), and the host's
// decision (draw/shadow_pairs.hpp) is conservative: where it says no object can shadow the
// rectangle, no floor point of it has its segment to the light (any point of a sized light's
// sphere) blocked, over random scenes (ref::segment_meets_object, the reference's exact tests).
#include "draw/shadow_pairs.hpp"
#include "compose/shader_compose.hpp"
#include "reference/occlusion.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cctype>
#include <random>

namespace {

using namespace srefl;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

TEST(DirectShadows, ComposedOnlyWhereAskedAndOnlyTheKindsDrawn) {
    for (Method m : {Method::exact, Method::paper}) {
        FloorVariant v{m, 2, 1, 1, 0};
        v.polygons = 1, v.cylinders = 1, v.subsamples = 1;
        const std::string none = lower(compose_floor_shader(v, FloorStage::view_fragment, Target::gl330));
        for (const char* word : {"segment_meets", "light_visibility", "visibility(vec3 f", "#define srefl_host_direct_visibility"})
            EXPECT_EQ(none.find(word), std::string::npos) << word;
        v.direct_shadows = true;
        const std::string all = compose_floor_shader(v, FloorStage::view_fragment, Target::gl330);
        for (const char* f : {"bool srefl_segment_meets_disc(", "bool srefl_segment_meets_sphere(",
                              "bool srefl_segment_meets_polygon(", "bool srefl_segment_meets_cylinder(",
                              "#define SREFL_HOST_DIRECT_VISIBILITY(F, L, light)"})
            EXPECT_NE(all.find(f), std::string::npos) << f;
        EXPECT_EQ(all.find("light_visibility("), std::string::npos);  // point lights: hard shadows only
        // The map pass never takes them.
        EXPECT_EQ(compose_floor_shader(v, FloorStage::map_fragment, Target::gl330).find("segment_meets"), std::string::npos);
        v.sized_lights = true;
        const std::string soft = compose_floor_shader(v, FloorStage::view_fragment, Target::gl330);
        for (const char* f : {"float srefl_disc_light_visibility(", "float srefl_sphere_light_visibility(",
                              "float srefl_polygon_light_visibility(", "srefl_light_size[SREFL_HOST_LIGHT_COUNT]"})
            EXPECT_NE(soft.find(f), std::string::npos) << f;
        // Spheres alone: no other kind's code (the lens fraction's comment speaks of circles in
        // general, so the word is not tested here).
        FloorVariant s{m, 1, 0, 2, 0};
        s.subsamples = 1, s.direct_shadows = true, s.sized_lights = true;
        const std::string spheres = lower(compose_floor_shader(s, FloorStage::view_fragment, Target::gl330));
        for (const char* word : {"srefl_circle", "polygon", "cylinder", "disc_light"})
            EXPECT_EQ(spheres.find(word), std::string::npos) << word;
        EXPECT_NE(spheres.find("float srefl_sphere_light_visibility("), std::string::npos);
        FloorVariant y{m, 1};
        y.cylinders = 1, y.subsamples = 1, y.direct_shadows = true;
        const std::string cyl = lower(compose_floor_shader(y, FloorStage::view_fragment, Target::gl330));
        for (const char* word : {"circle", "polygon", "light_visibility"}) EXPECT_EQ(cyl.find(word), std::string::npos) << word;
    }
}

Scene one(const char* json) { return parse_scene(json); }

TEST(DirectShadows, HostDecision) {
    // A disc above the light (its bounding ball clear of the light): nothing between the light
    // and the floor.
    EXPECT_FALSE(scene_may_shadow_floor(
        one(R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2.5, 0], "radius": 1}]})"), -5, -5, 5, 5));
    // A sphere beside a low light: its shadow falls on the floor.
    EXPECT_TRUE(scene_may_shadow_floor(
        one(R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "sphere", "center": [1, 0.5, 0], "radius": 0.3}]})"), -5, -5, 5, 5));
    // ... but not on a rectangle on the far side of the light.
    EXPECT_FALSE(scene_may_shadow_floor(
        one(R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "sphere", "center": [1, 0.5, 0], "radius": 0.3}]})"), -5, -5, -1, 5));
}

// Conservative: random scenes of one object and a light (sized or not); where the host says no
// shadow on the rectangle, 2000 random floor points of it see every sampled point of the light.
TEST(DirectShadows, NoIsConservative) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0), up(0.2, 3.0), size(0.1, 0.8);
    int no = 0, yes = 0;
    for (int scene_k = 0; scene_k < 300; ++scene_k) {
        Scene s;
        s.lights = {{{2 * u(rng), up(rng), 2 * u(rng)}, 1.0, scene_k % 2 ? 0.1 * size(rng) : 0.0}};
        Object o;
        o.type = scene_k % 3 == 0 ? ObjectType::sphere : ObjectType::circle;
        o.center = {2 * u(rng), up(rng), 2 * u(rng)};
        o.radius = 0.3 * size(rng);
        o.normal = glm::normalize(glm::dvec3(u(rng), 1.0, u(rng)));
        if (glm::length(o.center - s.lights[0].position) < o.radius + s.lights[0].radius + 0.05 || o.center.y < o.radius) continue;
        s.objects = {o};
        const double x0 = 3 * u(rng), z0 = 3 * u(rng), x1 = x0 + 5 * size(rng), z1 = z0 + 5 * size(rng);
        if (scene_may_shadow_floor(s, x0, z0, x1, z1)) {
            ++yes;
            continue;
        }
        ++no;
        std::uniform_real_distribution<double> fx(x0, x1), fz(z0, z1);
        for (int i = 0; i < 2000; ++i) {
            const glm::dvec3 F(fx(rng), 0.0, fz(rng));
            const glm::dvec3 offset = s.lights[0].radius * glm::dvec3(u(rng), u(rng), u(rng)) / std::sqrt(3.0);
            ASSERT_FALSE(ref::segment_meets_object(F, s.lights[0].position + offset, o))
                << "scene " << scene_k << " point " << i;
        }
    }
    EXPECT_GT(no, 30);
    EXPECT_GT(yes, 10);
}

}  // namespace
