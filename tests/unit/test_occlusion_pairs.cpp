// The host's conservative decision which objects can block which terms (draw/occlusion_pairs.hpp)
// against the double reference's exact test (reference/occlusion.hpp): wherever the reference
// finds a lit term blocked by an object, the host must have kept that (term, blocker) pair; and
// it must drop pairs often enough to be worth having (objects far apart).
#include "draw/occlusion_pairs.hpp"
#include "reference/floor_map.hpp"
#include "reference/occlusion.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <random>

namespace {

using glm::dvec3;
using srefl::Object;
using srefl::ObjectType;

Object random_object(std::mt19937_64& g) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Object o;
    const int kind = int(g() % 3);
    o.center = {2.0 * u(g), 1.6 + 0.8 * u(g), 2.0 * u(g)};
    o.radius = 0.25 + 0.2 * u(g);
    if (kind == 0) {
        o.type = ObjectType::sphere;
    } else if (kind == 1) {
        o.type = ObjectType::circle;
        o.normal = glm::normalize(dvec3(0.5 * u(g), -1.0, 0.5 * u(g)));
    } else {
        o.type = ObjectType::cylinder;
        o.axis = glm::normalize(dvec3(u(g), 0.5 * u(g), u(g)));
        o.normal = o.axis;
        o.height = 0.8 + 0.4 * u(g);
    }
    return o;
}

TEST(OcclusionPairs, NeverDropsAPairThatBlocks) {
    std::mt19937_64 g(2026);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const double x0 = -3, z0 = -3, x1 = 3, z1 = 3;
    int kept = 0, dropped = 0, blocking = 0;
    for (int trial = 0; trial < 300; ++trial) {
        srefl::Scene sc;
        sc.objects = {random_object(g), random_object(g)};
        sc.lights = {srefl::Light{{2.0 * u(g), 0.7 + 0.3 * u(g), 2.0 * u(g)}, 1.0}};
        // Skip invalid scenes (a light inside an object's bounding sphere, overlapping objects).
        bool valid = true;
        for (const Object& o : sc.objects) valid = valid && glm::length(sc.lights[0].position - o.center) > srefl::bounding_radius(o);
        valid = valid && glm::length(sc.objects[0].center - sc.objects[1].center) >
                             srefl::bounding_radius(sc.objects[0]) + srefl::bounding_radius(sc.objects[1]);
        if (!valid) continue;
        srefl::Scene mirror_only = sc;
        mirror_only.objects = {sc.objects[0]};
        const bool may = srefl::blocker_may_meet_term(sc.lights[0], sc.objects[0], sc.objects[1], x0, z0, x1, z1);
        (may ? kept : dropped)++;
        std::uniform_real_distribution<double> ux(x0, x1), uz(z0, z1);
        for (int k = 0; k < 3000; ++k) {
            const dvec3 F{ux(g), 0.0, uz(g)};
            if (!(srefl::ref::floor_irradiance(mirror_only, srefl::Method::exact, F) > 0.0)) continue;
            if (!srefl::ref::term_blocked(sc, 0, sc.lights[0].position, F)) continue;
            ++blocking;
            ASSERT_TRUE(may) << "trial " << trial << ": a blocked term at (" << F.x << ", " << F.z << ") was dropped";
            break;
        }
    }
    std::printf("    pairs kept %d, dropped %d, kept pairs seen blocking %d\n", kept, dropped, blocking);
    EXPECT_GT(blocking, 10);  // the check saw real blocking
    EXPECT_GT(dropped, 10);   // and the host drops pairs
}

TEST(OcclusionPairs, SceneLevel) {
    srefl::Scene apart = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/occlusion/apart.json");
    EXPECT_FALSE(srefl::scene_may_occlude(apart, -4, -4, 4, 4));
    for (const char* s : {"sphere_under_disc_beam", "two_spheres_lit_from_between", "disc_partly_behind_sphere",
                          "polygon_over_cylinder"}) {
        srefl::Scene sc = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/occlusion/" + s + ".json");
        EXPECT_TRUE(srefl::scene_may_occlude(sc, -4, -4, 4, 4)) << s;
        sc.occlusion = false;
        EXPECT_FALSE(srefl::scene_may_occlude(sc, -4, -4, 4, 4)) << s;
    }
}

}  // namespace
