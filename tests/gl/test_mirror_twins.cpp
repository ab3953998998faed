// The GLSL library's polygon and cylinder functions against their double C++ twins, evaluated in
// float32 at chosen floor points by a compute shader (Mesa llvmpipe here), and the cylinder
// solver's float32 error over 1200 random scenes per Halley step count.
#include "gl/gl_program.hpp"
#include "compose/shader_compose.hpp"
#include "../support/gl_fixture.hpp"
#include "reference/cylinder.hpp"
#include "reference/polygon.hpp"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <random>
#include <vector>

namespace {

using glm::dvec3;

struct Params {  // std430, binding 2
    glm::vec4 L, C, axis, P, n;
    glm::vec4 V[16], corners[16];
    glm::vec4 Lv;
    glm::ivec4 counts;
};

const char* kMain = R"(
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Points { vec4 F[]; };
layout(std430, binding = 1) writeonly buffer Out { float E[]; };
layout(std430, binding = 2) readonly buffer Params { vec4 L; vec4 C; vec4 axis; vec4 P; vec4 n; vec4 V[16]; vec4 corners[16]; vec4 Lv; ivec4 counts; };
uniform int u_kind;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= uint(F.length())) return;
    vec3 f = F[i].xyz;
    vec4 v[16] = V, c[16] = corners;
    float e = 0.0;
    if (u_kind == 0) e = srefl_cylinder_irradiance_exact(f, L.xyz, L.w, C.xyz, axis.xyz, C.w, axis.w, 1.0);
    else if (u_kind == 1) e = srefl_polygon_irradiance_exact(f, L.xyz, L.w, P.xyz, n.xyz, v, counts.x, 1.0);
    else e = srefl_polygon_irradiance_patch(f, c, counts.y, Lv.xyz, L.w);
    E[i] = e;
}
)";

// steps: the Alhazen solver's Halley steps (SREFL_ALHAZEN_REFLECTION_NORMAL_STEPS); 0: the default.
std::vector<float> run(int kind, const Params& params, const std::vector<glm::vec4>& points, int steps = 0) {
    static std::map<int, GLuint> programs;
    GLuint& program = programs[steps];
    if (!program) {
        std::string src = "#version 430 core\n";
        if (steps > 0) src += "#define SREFL_ALHAZEN_REFLECTION_NORMAL_STEPS " + std::to_string(steps) + "\n";
        for (const char* f : {"lib/cylinder_irradiance_exact.glsl", "lib/polygon_irradiance_exact.glsl",
                              "lib/polygon_irradiance_patch.glsl"})
            src += srefl::resolve_includes(f);
        program = srefl::link_compute_program(src + kMain).release();  // kept for the process: one context
    }
    GLuint buf[3];
    glGenBuffers(3, buf);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[0]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, points.size() * sizeof(glm::vec4), points.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[1]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, points.size() * sizeof(float), nullptr, GL_DYNAMIC_READ);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[2]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(Params), &params, GL_STATIC_DRAW);
    for (GLuint k = 0; k < 3; ++k) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, k, buf[k]);
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "u_kind"), kind);
    glDispatchCompute(GLuint((points.size() + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<float> out(points.size());
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[1]);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, out.size() * sizeof(float), out.data());
    glDeleteBuffers(3, buf);
    srefl::check_gl("mirror twins");
    return out;
}

glm::vec4 v4(dvec3 v, double w = 0.0) { return glm::vec4(float(v.x), float(v.y), float(v.z), float(w)); }

std::vector<glm::vec4> floor_points(std::mt19937_64& g, int n, double extent) {
    std::uniform_real_distribution<double> u(-extent, extent);
    std::vector<glm::vec4> p;
    for (int i = 0; i < n; ++i) p.push_back(glm::vec4(float(u(g)), 0.0f, float(u(g)), 0.0f));
    return p;
}

// Pooled rel-L1 of E and the share of points whose lit/unlit state differs (an edge within
// float32 rounding of the point).
struct Diff {
    double rel_l1, flips;
};
Diff compare(const std::vector<float>& gpu, const std::vector<double>& ref) {
    double d = 0.0, s = 0.0;
    int flips = 0;
    for (size_t i = 0; i < ref.size(); ++i) {
        EXPECT_TRUE(std::isfinite(gpu[i]));
        if ((gpu[i] > 0.0f) != (ref[i] > 0.0)) {
            ++flips;
            continue;
        }
        d += std::abs(gpu[i] - ref[i]), s += ref[i];
    }
    EXPECT_GT(s, 0.0);
    return {d / s, double(flips) / ref.size()};
}

TEST(MirrorTwins_GL, CylinderExactFloat32) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937_64 g(3);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst = 0.0, worst_flips = 0.0;
    for (int scene = 0; scene < 24; ++scene) {
        const dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, glm::normalize(dvec3(u(g), u(g), u(g)))};
        const dvec3 a = glm::normalize(axes[scene % 3] + 0.1 * dvec3(u(g), u(g), u(g)));
        const dvec3 C{0.3 * u(g), 2 + 0.5 * u(g), 0.3 * u(g)};
        const double r = 0.3 + 0.2 * u(g), h = 1.5 + 0.5 * u(g);
        dvec3 L;
        // Beside it, about its height: a vertical cylinder over the light would send it all up.
        do L = {C.x + 1.5 * u(g), C.y + 0.3 * u(g), C.z + 1.5 * u(g)};
        while (glm::length((L - C) - glm::dot(L - C, a) * a) <= 1.05 * r);
        Params p{};
        p.L = v4(L, 1.0), p.C = v4(C, r), p.axis = v4(a, h);
        const auto pts = floor_points(g, 4096, 6.0);
        std::vector<double> ref;
        for (const auto& f : pts) ref.push_back(srefl::ref::cylinder_irradiance_exact(dvec3(f), dvec3(p.L), 1.0, dvec3(p.C), dvec3(p.axis), double(p.C.w), double(p.axis.w), 1.0));
        const Diff d = compare(run(0, p, pts), ref);
        worst = std::max(worst, d.rel_l1), worst_flips = std::max(worst_flips, d.flips);
    }
    std::printf("    cylinder, 24 scenes x 4096 points: worst rel-L1 %.2e, worst share of lit/unlit flips %.2e\n", worst,
                worst_flips);
    EXPECT_LT(worst, 1e-4);
    EXPECT_LT(worst_flips, 2e-3);
}

// The cylinder's solver in float32 over 1200 random scenes (issue 12, as SphereExactFloat32 does
// for the sphere): axes horizontal, vertical and oblique (400 each); in a third of them the light
// within 0.1 % to 10 % of r of the surface; floor points out to 6 units and, a quarter of them,
// out to 60 (F far out: grazing reflections). Per Halley step count: the pooled and the worst
// scene's rel-L1 over points lit in both, the share of lit/unlit flips (an edge within float32
// rounding of the point), and non-finite values (none allowed).
//   SREFL_REQUIRE_GL=1 srefl_gl_tests --gtest_filter='*CylinderSolverFloat32*'
TEST(MirrorTwins_GL, CylinderSolverFloat32Steps) {
    SREFL_REQUIRE_CONTEXT();
    struct Scene {
        Params p;
        std::vector<glm::vec4> pts;
        std::vector<double> ref;
    };
    std::vector<Scene> scenes;
    std::mt19937_64 g(12);
    std::uniform_real_distribution<double> u(-1, 1), u01(0, 1);
    for (int k = 0; k < 1200; ++k) {
        const dvec3 axes[3] = {glm::normalize(dvec3(u(g), 0, u(g))), {0, 1, 0},
                               glm::normalize(dvec3(u(g), 0.3 + 0.7 * u01(g), u(g)))};
        const dvec3 a = axes[k % 3];
        const dvec3 C{0.3 * u(g), 1.5 + u01(g), 0.3 * u(g)};
        const double r = 0.2 + 0.3 * u01(g), h = 1.0 + 2.0 * u01(g);
        dvec3 L;
        if (k % 3 == 1) {  // near the surface: r (1 + 1e-3 .. 1e-1) from the axis, within its height
            dvec3 e = glm::normalize(glm::cross(a, dvec3(u(g), u(g), u(g))));
            const double d = r * (1.0 + std::pow(10.0, -3.0 + 2.0 * u01(g)));
            L = C + d * e + 0.4 * h * u(g) * a;
            if (L.y <= 0.05) L.y = 0.05 + 0.1 * u01(g);
        } else {
            do L = {C.x + 1.5 * u(g), std::max(0.1, C.y + 0.8 * u(g)), C.z + 1.5 * u(g)};
            while (glm::length((L - C) - glm::dot(L - C, a) * a) <= 1.05 * r);
        }
        Scene sc;
        sc.p.L = v4(L, 1.0), sc.p.C = v4(C, r), sc.p.axis = v4(a, h);
        sc.pts = floor_points(g, 768, 6.0);
        const auto far = floor_points(g, 256, 60.0);
        sc.pts.insert(sc.pts.end(), far.begin(), far.end());
        const dvec3 Lf = dvec3(sc.p.L), Cf = dvec3(sc.p.C), af = dvec3(sc.p.axis);  // the values float holds
        for (const auto& f : sc.pts)
            sc.ref.push_back(srefl::ref::cylinder_irradiance_exact(dvec3(f), Lf, 1.0, Cf, af, double(sc.p.C.w),
                                                                   double(sc.p.axis.w), 1.0));
        scenes.push_back(std::move(sc));
    }
    for (int steps = 1; steps <= 3; ++steps) {
        double d_all = 0, s_all = 0, worst = 0;
        long flips = 0, points = 0, non_finite = 0;
        int lit_scenes = 0;
        for (const Scene& sc : scenes) {
            const std::vector<float> e = run(0, sc.p, sc.pts, steps);
            double d = 0, s = 0;
            for (size_t i = 0; i < e.size(); ++i) {
                ++points;
                if (!std::isfinite(e[i])) {
                    ++non_finite;
                    continue;
                }
                if ((e[i] > 0.0f) != (sc.ref[i] > 0.0)) {
                    ++flips;
                    continue;
                }
                d += std::abs(e[i] - sc.ref[i]), s += sc.ref[i];
            }
            d_all += d, s_all += s;
            if (s > 0) worst = std::max(worst, d / s), ++lit_scenes;
        }
        std::printf("    cylinder, %d Halley steps, %zu scenes (%d lit) x 1024 points: rel-L1 pooled %.2e, worst "
                    "scene %.2e, lit/unlit flips %.2e, non-finite %ld\n",
                    steps, scenes.size(), lit_scenes, d_all / s_all, worst, double(flips) / double(points), non_finite);
        EXPECT_EQ(non_finite, 0);
        EXPECT_GT(lit_scenes, 1000);
        // Measured on llvmpipe: 1 step pooled 2.1e-3 (worst scene 9.2e-3); 2 steps 8.9e-7 (3.4e-6),
        // no flip; 3 steps 8.1e-7 (3.9e-6): 2 steps (the default) reach the float32 floor. Bounds:
        // about 5x the measurement, room for GPUs with 2.5-ULP division; 1 step must be visibly worse.
        if (steps >= 2) {
            EXPECT_LT(d_all / s_all, 5e-6) << steps;
            EXPECT_LT(worst, 2e-5) << steps;
            EXPECT_LT(double(flips) / double(points), 1e-4) << steps;
        } else {
            EXPECT_GT(d_all / s_all, 1e-4);  // the test can tell the steps apart
        }
    }
}

TEST(MirrorTwins_GL, PolygonExactAndPatchFloat32) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937_64 g(9);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst[2] = {0, 0}, flips[2] = {0, 0};
    int bounded = 0;
    for (int scene = 0; scene < 24; ++scene) {
        const int count = 3 + scene % 14;
        const dvec3 c{0.3 * u(g), 2 + 0.3 * u(g), 0.3 * u(g)};
        const dvec3 nn = glm::normalize(dvec3(0.4 * u(g), -1, 0.4 * u(g)));
        const dvec3 e1 = glm::normalize(glm::cross(nn, dvec3(1, 0, 0))), e2 = glm::cross(nn, e1);
        srefl::ref::PolygonVertices V{};
        Params p{};
        for (int k = 0; k < count; ++k) {
            const double t = 2 * M_PI * k / count + 0.3;
            V[k] = dvec3(glm::vec3(c + 0.5 * (std::cos(t) * e1 + std::sin(t) * e2)));  // as float sees them
            p.V[k] = v4(V[k]);
        }
        const dvec3 P = dvec3(glm::vec3(c)), n = dvec3(glm::vec3(nn));
        const dvec3 L = dvec3(glm::vec3(dvec3(c.x + 0.6 * u(g), 0.8 + 0.3 * u(g), c.z + 0.6 * u(g))));
        p.L = v4(L, 1.0), p.P = v4(P), p.n = v4(n);
        const auto patch = srefl::ref::polygon_patch_paper(L, P, n, V, count);
        for (int k = 0; k < patch.count; ++k) p.corners[k] = v4(patch.points[k]);
        p.Lv = v4(patch.virtual_light);
        p.counts = glm::ivec4(count, patch.count, 0, 0);
        bounded += patch.bounded;
        const auto pts = floor_points(g, 4096, 4.0);
        std::vector<double> exact, paper;
        for (const auto& f : pts) {
            exact.push_back(srefl::ref::polygon_irradiance_exact(dvec3(f), L, 1.0, P, n, V, count, 1.0));
            paper.push_back(srefl::ref::polygon_irradiance_patch(dvec3(f), patch.points, patch.count, patch.virtual_light, 1.0));
        }
        const Diff de = compare(run(1, p, pts), exact);
        worst[0] = std::max(worst[0], de.rel_l1), flips[0] = std::max(flips[0], de.flips);
        if (patch.bounded) {
            const Diff dp = compare(run(2, p, pts), paper);
            worst[1] = std::max(worst[1], dp.rel_l1), flips[1] = std::max(flips[1], dp.flips);
        }
    }
    std::printf("    polygon exact: worst rel-L1 %.2e, flips %.2e; patch form (%d bounded): %.2e, flips %.2e\n", worst[0],
                flips[0], bounded, worst[1], flips[1]);
    EXPECT_GT(bounded, 12);
    EXPECT_LT(worst[0], 1e-5);
    EXPECT_LT(worst[1], 1e-5);
    EXPECT_LT(flips[0], 2e-3);
    EXPECT_LT(flips[1], 2e-3);
}

}  // namespace
