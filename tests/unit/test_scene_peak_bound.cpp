// The load-time peak bound of convex mirrors (host/scene.cpp, peak_irradiance; docs/usage.md
// "Limits"): a sphere or a cylinder gives the floor at most R I / p^2, p the path's length
// |L - S| + |S - F|, because a convex mirror spreads a beam more than a flat one; and
// p >= max(yl, gap + low). Checked here on the double reference at random floor points and
// lights, against the path of each point's own reflection point, so the bound the loader uses is
// the one the reference obeys. Then the loader: the scenes just past it are refused naming the
// object, those inside it load.
#include "reference/cylinder.hpp"
#include "reference/sphere.hpp"
#include "scene_file.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <random>

namespace {

using glm::dvec3;

TEST(ScenePeakBound, ConvexMirrorsStayUnderTheFlatMirrorsBound) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int lit_sphere = 0, lit_cylinder = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const dvec3 C{0.0, 1.5 + 0.5 * u(rng), 0.0};
        const double r = 0.3 + 0.2 * u(rng);
        dvec3 L;
        do L = dvec3{u(rng), C.y + 1.2 * u(rng), u(rng)};
        while (!(L.y > 0.01) || glm::length(L - C) < r * 1.01 || std::hypot(L.y - C.y, L.z) < r * 1.01);
        const dvec3 axis = glm::normalize(dvec3{1.0, 0.3 * u(rng), 0.2 * u(rng)});
        for (int k = 0; k < 50; ++k) {
            const dvec3 F{3.0 * u(rng), 0.0, 3.0 * u(rng)};
            const double Es = srefl::ref::sphere_irradiance_exact(F, L, 1.0, C, r, 1.0);
            if (Es > 0.0) {
                const auto S = srefl::ref::sphere_reflection_point(F, L, C, r);
                ASSERT_TRUE(S.found);
                const double p = glm::length(L - S.S) + glm::length(S.S - F);
                EXPECT_LE(Es * p * p, 1.0 + 1e-9);  // R I = 1
                EXPECT_GE(p, std::max(L.y, glm::length(L - C) - r + (C.y - r)) - 1e-12);
                ++lit_sphere;
            }
            const double Ec = srefl::ref::cylinder_irradiance_exact(F, L, 1.0, C, axis, r, 2.0, 1.0);
            if (Ec > 0.0) {
                const auto S = srefl::ref::cylinder_reflection_point(F, L, C, axis, r, 2.0);
                ASSERT_TRUE(S.found);
                const double p = glm::length(L - S.S) + glm::length(S.S - F);
                EXPECT_LE(Ec * p * p, 1.0 + 1e-9);
                EXPECT_GE(p, L.y - 1e-12);
                ++lit_cylinder;
            }
        }
    }
    EXPECT_GT(lit_sphere, 500);  // the check must have seen reflections
    EXPECT_GT(lit_cylinder, 500);
}

std::string sphere_scene(const char* light) {
    return std::string(R"({"light": )") + light + R"(, "objects": [{"type": "sphere", "center": [0, 1, 0], "radius": 1}]})";
}

TEST(ScenePeakBound, LoaderRefusesPastTheBoundNamingTheObject) {
    // The sphere touches the floor at the origin; the light 5e-13 from its surface, at floor level.
    try {
        srefl::parse_scene(sphere_scene(R"({"position": [1e-6, 1e-20, 0], "intensity": 1e12})"));
        FAIL() << "a peak of 4e36 W/m2 must be refused";
    } catch (const srefl::SceneError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("objects[0]: the reflection of light peaks at 3.99929e+36 W/m2", 0), 0u)
            << e.what();
    }
    EXPECT_NO_THROW(srefl::parse_scene(sphere_scene(R"({"position": [1e-6, 1e-20, 0]})")));  // 4e24: loads
    // A light with a size is bounded from its nearest surface point: the point light loads, the
    // sized one is refused.
    EXPECT_NO_THROW(srefl::parse_scene(sphere_scene(R"({"position": [2e-6, 1e-12, 0], "intensity": 1e5})")));
    EXPECT_THROW(srefl::parse_scene(sphere_scene(R"({"position": [2e-6, 1e-12, 0], "radius": 9e-13, "intensity": 1e5})")),
                 srefl::SceneError);
    // Cylinders and polygons.
    EXPECT_THROW(srefl::parse_scene(R"({"light": {"position": [0, 1e-20, 1e-6], "intensity": 1e12}, "objects":
        [{"type": "cylinder", "center": [0, 1, 0], "axis": [1, 0, 0], "radius": 1, "height": 2}]})"),
                 srefl::SceneError);
    EXPECT_THROW(srefl::parse_scene(R"({"light": {"position": [0.1, 5e-16, 0.1], "intensity": 10}, "objects":
        [{"type": "polygon", "vertices": [[-0.5, 1e-15, -0.5], [0.5, 1e-15, -0.5], [0.5, 1e-15, 0.5], [-0.5, 1e-15, 0.5]]}]})"),
                 srefl::SceneError);
    EXPECT_NO_THROW(srefl::parse_scene(R"({"light": {"position": [0.1, 5e-16, 0.1]}, "objects":
        [{"type": "polygon", "vertices": [[-0.5, 1e-15, -0.5], [0.5, 1e-15, -0.5], [0.5, 1e-15, 0.5], [-0.5, 1e-15, 0.5]]}]})"));
}

}  // namespace
