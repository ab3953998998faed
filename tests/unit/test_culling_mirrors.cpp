// Culling of polygons and cylinders (reach.hpp's patch_may_touch) must never drop light: where it
// says a patch misses a floor rectangle, the reference map there is all zero; and it does cull
// (a polygon's patch polygon; a cylinder's patch bounded along its axis). Also reflection_reach.
#include "reference/floor_map.hpp"
#include "reference/reach.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <random>

namespace {

using namespace srefl;

Object random_polygon(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1, 1);
    const glm::dvec3 c{u(rng), 2 + 0.5 * u(rng), u(rng)};
    const glm::dvec3 n = glm::normalize(glm::dvec3(0.5 * u(rng), -1, 0.5 * u(rng)));
    const glm::dvec3 e1 = glm::normalize(glm::cross(n, glm::dvec3(1, 0, 0))), e2 = glm::cross(n, e1);
    Object o;
    o.type = ObjectType::polygon;
    const int count = 3 + static_cast<int>(rng() % 6);
    const double r = 0.3 + 0.2 * u(rng), turn = 3 * u(rng);
    for (int k = 0; k < count; ++k) {
        const double t = turn + 2 * M_PI * k / count;
        o.vertices.push_back(c + r * (std::cos(t) * e1 + std::sin(t) * e2));
    }
    o.center = c, o.normal = n, o.radius = r;
    return o;
}

Object random_cylinder(std::mt19937_64& rng, int kind) {
    std::uniform_real_distribution<double> u(-1, 1);
    Object o;
    o.type = ObjectType::cylinder;
    o.center = {u(rng), 2 + 0.5 * u(rng), u(rng)};
    const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, glm::normalize(glm::dvec3(u(rng), u(rng), u(rng)))};
    o.axis = glm::normalize(axes[kind % 3] + glm::dvec3(0.05 * u(rng), 0, 0.05 * u(rng)));
    o.radius = 0.2 + 0.1 * u(rng);
    o.height = 0.5 + 0.4 * u(rng);
    return o;
}

TEST(CullingMirrors, NeverDropsAContributingPatch) {
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> u(-1, 1);
    int culled[2] = {0, 0}, kept = 0;
    for (int trial = 0; trial < 300; ++trial) {
        Scene scene;
        const bool cylinder = trial % 2 == 1;
        const Object o = cylinder ? random_cylinder(rng, trial / 2) : random_polygon(rng);
        glm::dvec3 L;
        do L = {o.center.x + 1.5 * u(rng), 0.3 + 0.6 * (u(rng) + 1), o.center.z + 1.5 * u(rng)};
        while (cylinder && glm::length((L - o.center) - glm::dot(L - o.center, o.axis) * o.axis) <= o.radius * 1.05);
        scene.lights.push_back({L, 1.0});
        scene.objects.push_back(o);
        const double cx = 6 * u(rng), cz = 6 * u(rng), half = 0.2 + 0.5 * (u(rng) + 1);
        const FloorGrid grid{cx - half, cz - half, cx + half, cz + half, 16, 16};
        for (bool paper : {false, true}) {
            if (ref::patch_may_touch(scene.lights[0], o, paper, grid.x0, grid.z0, grid.x1, grid.z1, 0.0)) {
                ++kept;
                continue;
            }
            ++culled[cylinder];
            const Image m = ref::floor_map(scene, paper ? Method::paper : Method::exact, grid);
            EXPECT_EQ(*std::max_element(m.pixels.begin(), m.pixels.end()), 0.0f) << "trial " << trial;
        }
    }
    EXPECT_GT(culled[0], 50);  // the test means something only if culling happens
    EXPECT_GT(culled[1], 30);
    EXPECT_GT(kept, 100);
}

TEST(CullingMirrors, CylinderPatchIsBoundedAlongItsAxisOnly) {
    Object o;
    o.type = ObjectType::cylinder;
    o.center = {0, 2, 0}, o.axis = {1, 0, 0}, o.radius = 0.4, o.height = 1.0;
    const Light light{{0, 1, 0}, 1.0};
    EXPECT_FALSE(ref::patch_may_touch(light, o, false, 30, -1, 31, 1, 0.0));  // far along the axis
    EXPECT_TRUE(ref::patch_may_touch(light, o, false, -0.5, 30, 0.5, 31, 0.0));  // far across it: the fan
    const double across = ref::floor_irradiance({{light}, {o}, 0.8, {}}, Method::exact, {0, 0, 30.5});
    EXPECT_GT(across, 0.0);
}

TEST(CullingMirrors, Reach) {
    Object cyl;
    cyl.type = ObjectType::cylinder;
    cyl.center = {0, 2, 0}, cyl.axis = {0, 1, 0}, cyl.radius = 0.4, cyl.height = 1.0;
    EXPECT_TRUE(ref::reflection_reach({{1, 1, 0}, 1}, cyl).reflects);
    EXPECT_FALSE(ref::reflection_reach({{0.1, 1, 0}, 1}, cyl).reflects);  // under the open end
    EXPECT_FALSE(ref::reflection_reach({{1, -1, 0}, 1}, cyl).reflects);
    Object poly;
    poly.type = ObjectType::polygon;
    poly.vertices = {{-1, 2, -1}, {1, 2, -1}, {1, 2, 1}, {-1, 2, 1}};
    poly.center = {0, 2, 0}, poly.normal = {0, 1, 0}, poly.radius = std::sqrt(2.0);
    EXPECT_TRUE(ref::reflection_reach({{0, 1, 0}, 1}, poly).reflects);
    EXPECT_FALSE(ref::reflection_reach({{0, 3, 0}, 1}, poly).reflects);  // above: goes up
    EXPECT_FALSE(ref::reflection_reach({{0, 2, 3}, 1}, poly).reflects);  // in its plane
}

}  // namespace
