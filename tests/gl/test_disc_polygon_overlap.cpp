// srefl_disc_polygon_overlap in float32 against its double twin, on the polygons the closed forms
// hand it: ones that cut the unit disc with two edges or more (corners in or near it, slivers
// across it), made of float vertices so both see the same polygon. Eight vertices a polygon (the
// four vec4 inputs), repeated ones for triangles to hexagons (a repeated vertex is no edge).
// Bound: 5e-7 absolute in the fraction and the moment (llvmpipe: 2.2e-7 and 5.9e-8; sqrt and
// division only, no trigonometry; each edge's distance rounded at its nearer end, else a corner
// of a polygon 1e3 radii across lost 4.6e-5), 4000x under the closed forms' 2e-3.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "reference/disc_polygon_overlap.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

TEST(DiscPolygonOverlap_GL, Float32) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<srefl::test::GlslInput> in;
    std::vector<glm::dvec3> want;
    int corners = 0;
    while (in.size() < 50000) {
        const int count = 3 + int(in.size() % 6);
        // Polygons from 0.5 to 1e3 disc radii across, the disc near one of their corners.
        const double radius = std::pow(10.0, std::log10(0.5) + (3.0 - std::log10(0.5)) * u(rng));
        const double turn = 2 * M_PI * u(rng), squeeze = 0.2 + 0.8 * u(rng), phi = M_PI * u(rng);
        std::array<glm::dvec2, 8> P{};
        for (int i = 0; i < count; ++i) {
            const double t = turn + 2 * M_PI * i / count * (in.size() % 2 ? -1.0 : 1.0);
            P[i] = radius * glm::dvec2(std::cos(t), std::sin(t));
            const glm::dvec2 e(std::cos(phi), std::sin(phi));
            P[i] -= (1.0 - squeeze) * glm::dot(P[i], e) * e;
        }
        const glm::dvec2 shift = -P[0] + 1.5 * glm::dvec2(u(rng) - 0.5, u(rng) - 0.5) * 2.0;
        std::array<glm::dvec2, 16> W{};
        srefl::test::GlslInput g{};
        for (int i = 0; i < 8; ++i) {
            const glm::vec2 f(P[std::min(i, count - 1)] + shift);  // float vertices, the last repeated
            W[i] = glm::dvec2(f);
            g[i / 2][2 * (i % 2)] = f.x, g[i / 2][2 * (i % 2) + 1] = f.y;
        }
        const glm::dvec3 w = srefl::ref::disc_polygon_overlap(W, 8);
        corners += w.x > 1e-3 && w.x < 1.0 - 1e-3;
        in.push_back(g);
        want.push_back(w);
    }
    const auto got = srefl::test::eval_glsl_at_points(
        "srefl_disc_polygon_overlap(vec2[16](in0.xy, in0.zw, in1.xy, in1.zw, in2.xy, in2.zw, in3.xy, in3.zw, "
        "vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0)), 8)",
        {"lib/disc_polygon_overlap.glsl"}, in);
    double worst_f = 0.0, worst_m = 0.0;
    for (size_t i = 0; i < in.size(); ++i) {
        worst_f = std::max(worst_f, std::abs(got[i].x - want[i].x));
        worst_m = std::max({worst_m, std::abs(got[i].y - want[i].y), std::abs(got[i].z - want[i].z)});
    }
    std::printf("float32 disc-polygon overlap: worst |error| fraction %.2e, moment %.2e (%d partial)\n", worst_f,
                worst_m, corners);
    EXPECT_GT(corners, 20000);
    EXPECT_LE(worst_f, 5e-7);
    EXPECT_LE(worst_m, 5e-7);
}

}  // namespace
