// The GLSL library's polygon and cylinder functions against their double C++ twins, evaluated in
// float32 at chosen floor points by a compute shader (Mesa llvmpipe here). A first check; the
// float32 study of the cylinder's solver over >= 1000 scenes is phase 2's (with the shared harness).
#include "gl/gl_program.hpp"
#include "gl/shader_compose.hpp"
#include "../support/gl_fixture.hpp"
#include "reference/cylinder.hpp"
#include "reference/polygon.hpp"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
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

std::vector<float> run(int kind, const Params& params, const std::vector<glm::vec4>& points) {
    static GLuint program = 0;
    if (!program) {
        std::string src = "#version 430 core\n";
        for (const char* f : {"lib/cylinder_irradiance_exact.glsl", "lib/polygon_irradiance_exact.glsl",
                              "lib/polygon_irradiance_patch.glsl"})
            src += srefl::resolve_includes(f);
        program = srefl::link_compute_program(src + kMain);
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
