// Host-side culling (issue 6) must never drop light: whenever patch_may_touch says a patch misses
// a floor rectangle, the reference map over that rectangle is all zero; and it does cull patches
// that are clearly elsewhere.
#include "reference/floor_map.hpp"
#include "reference/reach.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <random>

namespace {

using namespace srefl;

TEST(Culling, NeverDropsAContributingPatch) {
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> u(-1, 1);
    int culled = 0, kept = 0;
    for (int trial = 0; trial < 300; ++trial) {
        Scene scene;
        const glm::dvec3 P{u(rng), 2 + 0.5 * u(rng), u(rng)};
        scene.lights.push_back({{P.x + u(rng), 0.3 + 0.6 * (u(rng) + 1), P.z + u(rng)}, 1.0});
        Object o;
        o.type = trial % 3 == 2 ? ObjectType::sphere : ObjectType::circle;
        o.center = P;
        o.radius = 0.3 + 0.2 * u(rng);
        if (trial % 3 == 1) o.normal = glm::normalize(glm::dvec3(0.4 * u(rng), -1, 0.4 * u(rng)));
        scene.objects.push_back(o);
        const double cx = 4 * u(rng), cz = 4 * u(rng), half = 0.2 + 0.5 * (u(rng) + 1);
        const FloorGrid grid{cx - half, cz - half, cx + half, cz + half, 16, 16};
        for (bool paper : {false, true}) {
            if (ref::patch_may_touch(scene.lights[0], o, paper, grid.x0, grid.z0, grid.x1, grid.z1, 0.0)) {
                ++kept;
                continue;
            }
            ++culled;
            const Image m = ref::floor_map(scene, paper ? Method::paper : Method::exact, grid);
            EXPECT_EQ(*std::max_element(m.pixels.begin(), m.pixels.end()), 0.0f) << "trial " << trial;
        }
    }
    EXPECT_GT(culled, 100);  // the test means something only if culling happens
    EXPECT_GT(kept, 100);
}

TEST(Culling, ExactSphereIsNeverCulledByExtent) {
    const Light light{{0, 0.8, 0}, 1.0};
    const Object sphere{ObjectType::sphere, {0, 2, 0}, 0.5, 1.0, {0, -1, 0}};
    EXPECT_TRUE(ref::patch_may_touch(light, sphere, false, 100, 100, 101, 101, 0.0));  // no edge: 1/rho^3 tail
    EXPECT_FALSE(ref::patch_may_touch(light, sphere, true, 100, 100, 101, 101, 0.0));  // the paper's conic
}

}  // namespace
