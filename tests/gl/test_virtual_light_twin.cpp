// srefl_mirror_virtual_light against its twin ref::mirror_virtual_light: the light mirrored in the
// plane through P with unit normal n, on random planes and lights (either side). Bound: float32
// of the inputs' scale (|L'| <= 5 here): 4 ulp of 8, 4e-6 absolute; measured 1.0e-6.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "reference/circle.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <random>

namespace {

TEST(VirtualLightTwin_GL, MirroredLightFloat32) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937_64 g(31);
    std::uniform_real_distribution<double> u(-1, 1);
    const auto f = [](glm::dvec3 v) { return glm::dvec3(glm::vec3(v)); };  // what float32 holds
    std::vector<srefl::test::GlslInput> in;
    std::vector<glm::dvec3> ref;
    for (int i = 0; i < 4000; ++i) {
        const glm::dvec3 L = f({u(g), 1.2 + u(g), u(g)}), P = f({u(g), 2.0 + 0.5 * u(g), u(g)});
        const glm::dvec3 n = f(glm::normalize(glm::dvec3(0.5 * u(g), -1.0, 0.5 * u(g)) * (i % 2 ? 1.0 : -1.0)));
        in.push_back({glm::vec4(glm::vec3(L), 0.0f), glm::vec4(glm::vec3(P), 0.0f), glm::vec4(glm::vec3(n), 0.0f),
                      glm::vec4(0.0f)});
        ref.push_back(srefl::ref::mirror_virtual_light(L, P, n));
    }
    const std::vector<glm::vec4> gpu = srefl::test::eval_glsl_at_points(
        "srefl_mirror_virtual_light(in0.xyz, in1.xyz, in2.xyz)", {"lib/mirror_virtual_light.glsl"}, in);
    double worst = 0.0;
    for (size_t i = 0; i < ref.size(); ++i) worst = std::max(worst, glm::length(glm::dvec3(glm::vec3(gpu[i])) - ref[i]));
    std::printf("4000 planes: worst |L'_gpu - L'_ref| %.2e\n", worst);
    EXPECT_LE(worst, 4e-6);
}

}  // namespace
