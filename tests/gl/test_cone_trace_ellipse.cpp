// srefl_cone_trace_ellipse (float32, on the GL device) against its double twin
// ref::cone_trace_ellipse over random cones: center, major and minor semi-axis vectors.
// Bound: the formula is a dozen float operations on lengths ~1 (positions relative to P), each
// off by <= 2.5 ULP (division, inversesqrt 2 ULP): ~1e-6 relative; 2e-5 of the scene's size
// (|F - P| + |S - P|) for the center and 2e-5 of A for the support and its point leave room for cones whose
// v_n^2 - rho^2 has lost a few bits, while a wrong shift (rho^2 s v_t/(v_n^2 - rho^2), ~1e-2
// here) or axis fails by orders of magnitude. Measured on llvmpipe: center 2.2e-7, support 7.8e-7,
// support point 9.0e-6 (a nearly vertical axis leaves e1 to rounding while A - B is not yet 0).
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "reference/cone_trace_ellipse.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace {

TEST(ConeTraceEllipse_GL, Float32MatchesTheDoubleTwin) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), far(0.05f, 3.0f), frac(0.0f, 0.95f);
    std::vector<srefl::test::GlslInput> in;
    while (in.size() < 3000) {
        const glm::vec3 n = glm::normalize(glm::vec3(0.6f * u(rng), -1.0f, 0.6f * u(rng)));
        // Relative to P; the apex 0.05 to 3 from the plane (b's rounding, ~1e-7 |F - P|, scales the
        // axes: an apex on the plane itself would measure its input's rounding, not the function).
        const glm::vec3 t1 = glm::normalize(glm::cross(n, glm::vec3(1.0f, 0.0f, 0.0f))), t2 = glm::cross(n, t1);
        const glm::vec3 F = 2.0f * u(rng) * t1 + 2.0f * u(rng) * t2 + far(rng) * n;
        const float above = far(rng);
        const glm::vec3 S = 1.5f * u(rng) * t1 + 1.5f * u(rng) * t2 - above * n;
        if (glm::dot(F, n) <= 0.0f || glm::dot(S, n) >= 0.0f) continue;
        const float rho = frac(rng) * -glm::dot(S, n);
        in.push_back({glm::vec4(F, rho), glm::vec4(S, 0.0f), glm::vec4(n, 0.0f), glm::vec4(0.0f)});
    }
    const char* cols[3] = {"[0]", "[1]", "[2]"};
    std::vector<std::vector<glm::vec4>> g(3);
    for (int j = 0; j < 3; ++j)
        g[j] = srefl::test::eval_glsl_at_points(
            std::string("srefl_cone_trace_ellipse(in0.xyz, in1.xyz, in0.w, vec3(0.0), in2.xyz)") + cols[j],
            {"lib/cone_trace_ellipse.glsl"}, in);
    // The axes through what the callers use of them: the support h(u) = sqrt((u.major)^2 +
    // (u.minor)^2) and the support point, in four in-plane directions, relative to A. (A nearly
    // vertical axis leaves e1's direction to rounding, but then A = B and h does not depend on it.)
    double worst[3] = {0, 0, 0};
    for (size_t k = 0; k < in.size(); ++k) {
        const glm::dvec3 F(in[k][0]), S(in[k][1]), n(in[k][2]);
        const double rho = in[k][0].w;
        const srefl::ref::ConeTraceEllipse e = srefl::ref::cone_trace_ellipse(F, S, rho, glm::dvec3(0.0), n);
        const glm::dvec3 gc(g[0][k]), gM(g[1][k]), gm(g[2][k]);
        worst[0] = std::max(worst[0], glm::length(gc - e.center) / (glm::length(F) + glm::length(S)));
        const double A = glm::length(e.major);
        if (A <= 0.0) continue;
        const glm::dvec3 t1 = glm::normalize(glm::cross(n, glm::dvec3(1, 0, 0))), t2 = glm::cross(n, t1);
        for (double phi : {0.0, 0.8, 1.9, 2.7}) {
            const glm::dvec3 d = std::cos(phi) * t1 + std::sin(phi) * t2;
            const double h = std::hypot(glm::dot(d, e.major), glm::dot(d, e.minor));
            const double hg = std::hypot(glm::dot(d, gM), glm::dot(d, gm));
            const glm::dvec3 p = (glm::dot(d, e.major) * e.major + glm::dot(d, e.minor) * e.minor) / h;
            const glm::dvec3 pg = (glm::dot(d, gM) * gM + glm::dot(d, gm) * gm) / hg;
            worst[1] = std::max(worst[1], std::abs(hg - h) / A);
            worst[2] = std::max(worst[2], glm::length(pg - p) / A);
        }
    }
    std::printf("cone trace float32 vs double: center %.1e (of |F-P|+|S-P|), support %.1e, support point %.1e (of A)\n",
                worst[0], worst[1], worst[2]);
    for (int j = 0; j < 3; ++j) EXPECT_LT(worst[j], 2e-5) << j;
}

}  // namespace
