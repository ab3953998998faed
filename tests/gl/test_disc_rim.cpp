// srefl_disc_rim_fraction and srefl_disc_rim_gnomonic (float32 on the GL device) against their
// double twins (sized_light.hpp). The fraction over 3e4 random lenses, circles from 1e-6 to 1 of
// the disc's radius down to 1e-4 (a small light's cap on a large rim: the chord's offset is formed
// from t, never as d - rc, so float keeps its digits there). Bound 2e-6 absolute in the fraction:
// the lens's float32 error, as srefl_disc_overlap_fraction's (<= 1e-6 in
// ProbeKinds_GL.OverlapFractionsFloat32), doubled for the weight's two moment terms. Measured on
// llvmpipe: 9.1e-7; the chart: xi 6.4e-7, nu 6.3e-7, kappa 2.2e-6 relative.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "reference/sized_light.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

TEST(DiscRim_GL, FractionFloat32MatchesTheDoubleTwin) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), lg(-4.0f, 0.5f);
    std::vector<srefl::test::GlslInput> in;
    while (in.size() < 30000) {
        const float rc = 1.0f, h = std::pow(10.0f, lg(rng)) * rc;
        const float t = 1.1f * h * u(rng);
        in.push_back({glm::vec4(t, h, rc, 0.5f / h * u(rng)), glm::vec4(0.3f / (h * h) * std::abs(u(rng))),
                      glm::vec4(0.0f), glm::vec4(0.0f)});
    }
    const auto g = srefl::test::eval_glsl_at_points("srefl_disc_rim_fraction(in0.x, in0.y, in0.z, in0.w, in1.x)",
                                                    {"lib/disc_rim_fraction.glsl"}, in);
    double worst = 0.0;
    for (size_t k = 0; k < in.size(); ++k) {
        const double want = srefl::ref::disc_rim_fraction(in[k][0].x, in[k][0].y, in[k][0].z, in[k][0].w, in[k][1].x);
        worst = std::max(worst, std::abs(double(g[k].x) - want));
    }
    std::printf("disc_rim_fraction float32 vs double: max |error| %.1e\n", worst);
    EXPECT_LT(worst, 2e-6);
}

// The chart: xi, nu and kappa against the twin for random rims seen from random receivers.
// Bound: xi and nu 1e-5 (a dozen float operations on lengths ~1, the rim point's direction
// relative to the axis rounded to ~1e-7 and divided by k >= 0.3 |Y|), kappa 1e-4 relative
// (a second derivative over a first's square).
TEST(DiscRim_GL, GnomonicFloat32MatchesTheDoubleTwin) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    std::vector<srefl::test::GlslInput> in;
    while (in.size() < 3000) {
        const glm::vec3 n = glm::normalize(glm::vec3(0.5f * u(rng), -1.0f, 0.5f * u(rng)));
        const glm::vec3 a1 = glm::normalize(glm::cross(n, glm::vec3(1, 0, 0))), a2 = glm::cross(n, a1);
        const float phi = 3.14159265f * u(rng), r = 0.3f + 0.7f * std::abs(u(rng));
        const glm::vec3 uu = std::cos(phi) * a1 + std::sin(phi) * a2;
        const glm::vec3 F(2.0f * u(rng), -2.0f, 2.0f * u(rng));  // relative to P
        const glm::vec3 w = glm::normalize(glm::vec3(0.5f * u(rng), 1.0f, 0.5f * u(rng)));
        const glm::vec3 Y = -r * uu - F;
        if (glm::dot(w, Y) < 0.3f * glm::length(Y)) continue;
        in.push_back({glm::vec4(F, r), glm::vec4(w, 0.0f), glm::vec4(n, 0.0f), glm::vec4(uu, 0.0f)});
    }
    std::vector<std::vector<glm::vec4>> g(3);
    const char* cols[3] = {"[0]", "[1]", "[2]"};
    for (int j = 0; j < 3; ++j)
        g[j] = srefl::test::eval_glsl_at_points(
            std::string("srefl_disc_rim_gnomonic(in0.xyz, in1.xyz, vec3(0.0), in2.xyz, in0.w, in3.xyz)") + cols[j],
            {"lib/disc_rim_gnomonic.glsl"}, in);
    double worst[3] = {0, 0, 0};
    for (size_t k = 0; k < in.size(); ++k) {
        const srefl::ref::DiscRimGnomonic d = srefl::ref::disc_rim_gnomonic(
            glm::dvec3(in[k][0]), glm::dvec3(in[k][1]), glm::dvec3(0.0), glm::dvec3(in[k][2]), in[k][0].w, glm::dvec3(in[k][3]));
        worst[0] = std::max(worst[0], glm::length(glm::dvec3(g[0][k]) - d.xi));
        worst[1] = std::max(worst[1], glm::length(glm::dvec3(g[1][k]) - d.nu));
        worst[2] = std::max(worst[2], std::abs(g[2][k].x - d.kappa) / d.kappa);
    }
    std::printf("disc_rim_gnomonic float32 vs double: xi %.1e, nu %.1e, kappa %.1e (relative)\n", worst[0], worst[1],
                worst[2]);
    EXPECT_LT(worst[0], 1e-5);
    EXPECT_LT(worst[1], 1e-5);
    EXPECT_LT(worst[2], 1e-4);
}

}  // namespace
