// The cylinder's concave face on the GPU (docs/physics.md "Concave faces"): the float32 root finder
// of srefl_cylinder_inner_irradiance against its double twin ref::cylinder_inner_irradiance
// receiver by receiver (the share whose path count differs, outside a band one lattice step wide
// around the caustic's folds), and the floor map pass against the double reference's map.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "gl/map_pass.hpp"
#include "gl/probe_pass.hpp"
#include "reference/cylinder_faces.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

struct RingCase {
    glm::dvec3 L, C, axis;
    double r, h;
};

// A ring on the floor lit from outside above its rim; a tilted cup with the light inside.
const RingCase kCases[] = {
    {{1.6, 1.1, 0.3}, {0.0, 0.25, 0.0}, {0.0, 1.0, 0.0}, 1.0, 0.5},
    {{0.2, 1.6, -0.1}, {0.0, 1.5, 0.0}, {0.3, 0.95, 0.1}, 0.7, 1.2},
};

// The band around the folds on an n x n lattice of path counts: a neighbour (one lattice step)
// whose count differs from (i, j)'s, a fold or a rim between.
bool in_band(const std::vector<int>& paths, int n, int i, int j) {
    for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
            const int ii = i + di, jj = j + dj;
            if (ii >= 0 && jj >= 0 && ii < n && jj < n && paths[size_t(jj) * n + ii] != paths[size_t(j) * n + i]) return true;
        }
    return false;
}

TEST(CylinderInner_GL, FunctionMatchesItsTwinOutsideTheFolds) {
    SREFL_REQUIRE_CONTEXT();
    constexpr int n = 161;
    constexpr double x0 = -2.0, step = 4.0 / (n - 1);
    for (const RingCase& c : kCases) {
        const glm::dvec3 axis = glm::normalize(c.axis);
        std::vector<srefl::test::GlslInput> in;
        std::vector<double> twin;
        std::vector<int> twin_paths;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const glm::dvec3 F{x0 + step * i, 0.0, x0 + step * j};
                // The twin on the float32 inputs the GPU sees.
                const glm::dvec3 Ff = glm::dvec3(glm::vec3(F)), Lf = glm::dvec3(glm::vec3(c.L)),
                                 Cf = glm::dvec3(glm::vec3(c.C)), af = glm::dvec3(glm::vec3(axis));
                in.push_back({glm::vec4(glm::vec3(Ff), 0.0f), glm::vec4(glm::vec3(Lf), float(c.r)),
                              glm::vec4(glm::vec3(Cf), float(c.h)), glm::vec4(glm::vec3(af), 0.0f)});
                int paths = 0;
                twin.push_back(srefl::ref::cylinder_inner_irradiance(Ff, {0, 1, 0}, Lf, 1.0, Cf, af, double(float(c.r)),
                                                                     double(float(c.h)), 1.0, true, &paths));
                twin_paths.push_back(paths);
            }
        const std::vector<glm::vec4> gpu = srefl::test::eval_glsl_at_points(
            "srefl_test_inner(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in1.w, in2.w)", {"lib/cylinder_inner_irradiance.glsl"}, in,
            "",
            "vec2 srefl_test_inner(vec3 F, vec3 L, vec3 C, vec3 axis, float r, float h) {\n"
            "    int paths;\n"
            "    float e = srefl_cylinder_inner_irradiance(F, vec3(0.0, 1.0, 0.0), L, 1.0, C, axis, r, h, 1.0, true, paths);\n"
            "    return vec2(e, float(paths));\n"
            "}\n");
        int counted = 0, differ = 0, differ_in_band = 0, lit = 0, over = 0;
        double worst = 0.0, sum_diff = 0.0, sum_twin = 0.0;
        size_t worst_at = 0;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const size_t k = size_t(j) * n + i;
                const bool band = in_band(twin_paths, n, i, j);
                const bool same = int(gpu[k].y) == twin_paths[k];
                if (!same) (band ? differ_in_band : differ) += 1;
                ++counted;
                if (band || !same || !(twin[k] > 0.0)) continue;
                ++lit;
                const double rel = std::abs(double(gpu[k].x) - twin[k]) / twin[k];
                if (rel > worst) worst = rel, worst_at = k;
                over += rel > 1e-3;
                sum_diff += std::abs(double(gpu[k].x) - twin[k]), sum_twin += twin[k];
            }
        std::printf("L (%.2f %.2f %.2f): %d receivers, %d lit off the folds; path counts differ at %d off the band, "
                    "%d in it; off the band: rel-L1 %.2e, worst relative |E_gpu - E_twin| %.2e at (%.3f, %.3f) "
                    "E %.4g, %d points over 1e-3\n",
                    c.L.x, c.L.y, c.L.z, counted, lit, differ, differ_in_band, sum_diff / sum_twin, worst,
                    in[worst_at][0].x, in[worst_at][0].z, twin[worst_at], over);
        EXPECT_GT(lit, 500);
        EXPECT_EQ(differ, 0);
        // Off the folds E is smooth; float32 through the solve and a 1/|r c (s + t) - 2 s t| that
        // nears a fold at the band's edge: measured ~1e-4 at worst, held at 1e-3.
        EXPECT_LT(worst, 1e-3);
    }
}

srefl::Scene ring_scene(const char* side, bool occlusion) {
    return srefl::parse_scene(std::string(R"({"light": {"position": [1.6, 1.1, 0.3]}, "occlusion": )") +
                              (occlusion ? "true" : "false") +
                              R"(, "objects": [{"type": "cylinder", "center": [0, 0.25, 0], "axis": [0, 1, 0],
                                  "radius": 1, "height": 0.5, "side": ")" + side + R"("}]})");
}

// The map pass's pixels that a fold crosses take its 32 x 32 midpoint grid, which converges to
// the 1/sqrt singularity slowly; the reference integrates it row by row (floor_map.hpp): that,
// not float32, is the difference (measured on this 10 x 10 map: 3.8e-2 inner with occlusion,
// 1.8e-2 both faces without; on 32 x 32: 1.4e-2 and 7e-3): the 1e-3 the GPU should reach is missed
// there, float32 holds 3.5e-7 off the folds (FunctionMatchesItsTwinOutsideTheFolds).
TEST(CylinderInner_GL, MapMatchesTheReference) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::FloorGrid grid{-1.3, -1.3, 1.3, 1.3, 10, 10};
    for (const char* side : {"inner", "both"})
        for (bool occ : {side[0] == 'i'}) {
            const srefl::Scene scene = ring_scene(side, occ);
            const srefl::Image gpu = srefl::MapPass(scene, srefl::Method::exact, grid).render();
            const srefl::Image ref = srefl::ref::floor_map(scene, srefl::Method::exact, grid);
            const srefl::MapError e = srefl::compare_maps(gpu, ref);
            std::printf("side %s, occlusion %d: rel-L1 %.2e, max %.2e\n", side, int(occ), e.rel_l1, e.rel_max);
            ASSERT_TRUE(e.finite);
            EXPECT_LE(e.rel_l1, 5e-2) << side << " " << occ;
        }
}

// Fresnel on the inner face, each path at its own angle of incidence (floor/fresnel_cylinder.glsl's
// path factor, the reference's per-path factor): the probe's point evaluations on the floor of a
// glass ring lit from outside, GPU against the reference, off the band one lattice step wide around
// a path-count change (the folds, where float32 may find another count), at the function test's
// bound: 1e-3 of each receiver's own E (measured below). The factor shows: glass reflects a few
// percent, so the same receivers without it are far apart.
TEST(CylinderInner_GL, FresnelAtEachInnerPathMatchesTheReference) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::Scene scene = srefl::parse_scene(R"({"light": {"position": [1.6, 1.1, 0.3]},
        "objects": [{"type": "cylinder", "center": [0, 0.25, 0], "axis": [0, 1, 0], "radius": 1, "height": 0.5,
                     "side": "inner", "fresnel": {"ior": 1.5}}]})");
    constexpr int n = 41;
    std::vector<srefl::Receiver> receivers;
    std::vector<int> paths;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const glm::dvec3 F{-1.3 + 2.6 * i / (n - 1), 0.0, -1.3 + 2.6 * j / (n - 1)};
            receivers.push_back({F, {0, 1, 0}});
            int p = 0;
            const srefl::Object& o = scene.objects[0];
            srefl::ref::cylinder_inner_irradiance(F, {0, 1, 0}, scene.lights[0].position, 1.0, o.center, o.axis, o.radius,
                                                  o.height, 1.0, true, &p);
            paths.push_back(p);
        }
    const std::vector<float> gpu = srefl::ProbePass(scene, srefl::Method::exact, receivers).render();
    double worst = 0.0, apart = 0.0;
    int used = 0;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const size_t k = size_t(j) * n + i;
            const bool band = in_band(paths, n, i, j);
            const srefl::Receiver& r = receivers[k];
            const double ref = srefl::ref::receiver_irradiance(scene, srefl::Method::exact, r.point, r.normal);
            if (band || !(ref > 0.0)) continue;
            ++used;
            worst = std::max(worst, std::abs(double(gpu[k]) - ref) / ref);
            srefl::Scene plain = scene;
            plain.objects[0].fresnel = srefl::Fresnel{};
            apart = std::max(apart, srefl::ref::receiver_irradiance(plain, srefl::Method::exact, r.point, r.normal) / ref);
        }
    std::printf("glass ring's inner face: %d receivers off the folds, worst |GPU - reference| / E %.2e; "
                "without Fresnel up to %.1fx brighter\n", used, worst, apart);
    EXPECT_GT(used, 200);
    EXPECT_LT(worst, 1e-3);
    EXPECT_GT(apart, 5.0);
}

}  // namespace

