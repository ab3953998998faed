// The GLSL library's segment tests (glsl/lib/segment_meets_*.glsl) against their double C++ twins
// (reference/occlusion.hpp), in float32 by a compute shader (Mesa llvmpipe here), on random
// segments near each kind of object. The inputs are rounded to float first, so the two see the
// same geometry; they may differ only where float32 rounding decides, within ~1e-6 of a boundary:
// the share of differing answers must stay under 1e-3, and both answers must occur. Likewise the
// reflection points the occlusion hook tests from (glsl/lib/*_reflection_point.glsl).
#include "gl/gl_program.hpp"
#include "compose/shader_compose.hpp"
#include "../support/gl_fixture.hpp"
#include "reference/circle.hpp"
#include "reference/cylinder.hpp"
#include "reference/occlusion.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <gtest/gtest.h>
#include <cstdio>
#include <random>
#include <vector>

namespace {

using glm::dvec3;

struct Params {  // std430, binding 2
    glm::vec4 C, axis, V[16];
    glm::ivec4 counts;
};

const char* kMain = R"(
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Segments { vec4 ab[]; };
layout(std430, binding = 1) writeonly buffer Out { int met[]; };
layout(std430, binding = 2) readonly buffer Params { vec4 C; vec4 axis; vec4 V[16]; ivec4 counts; };
uniform int u_kind;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (2u * i + 1u >= uint(ab.length())) return;
    vec3 a = ab[2u * i].xyz, b = ab[2u * i + 1u].xyz;
    vec4 v[16] = V;
    bool m = false;
    if (u_kind == 0) m = srefl_segment_meets_sphere(a, b, C.xyz, C.w);
    else if (u_kind == 1) m = srefl_segment_meets_disc(a, b, C.xyz, axis.xyz, C.w);
    else if (u_kind == 2) m = srefl_segment_meets_polygon(a, b, C.xyz, axis.xyz, v, counts.x);
    else m = srefl_segment_meets_cylinder(a, b, C.xyz, axis.xyz, C.w, axis.w);
    met[i] = m ? 1 : 0;
}
)";

std::vector<int> run(int kind, const Params& params, const std::vector<glm::vec4>& ab) {
    static GLuint program = 0;
    if (!program) {
        std::string src = "#version 430 core\n";
        for (const char* f : {"lib/segment_meets_sphere.glsl", "lib/segment_meets_disc.glsl", "lib/segment_meets_polygon.glsl",
                              "lib/segment_meets_cylinder.glsl"})
            src += srefl::resolve_includes(f);
        program = srefl::link_compute_program(src + kMain).release();  // kept for the process: one context
    }
    const size_t n = ab.size() / 2;
    GLuint buf[3];
    glGenBuffers(3, buf);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[0]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, ab.size() * sizeof(glm::vec4), ab.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[1]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, n * sizeof(int), nullptr, GL_DYNAMIC_READ);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[2]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(Params), &params, GL_STATIC_DRAW);
    for (GLuint k = 0; k < 3; ++k) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, k, buf[k]);
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "u_kind"), kind);
    glDispatchCompute(GLuint((n + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<int> out(n);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[1]);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, out.size() * sizeof(int), out.data());
    glDeleteBuffers(3, buf);
    srefl::check_gl("occlusion twins");
    return out;
}

dvec3 as_float(dvec3 v) { return dvec3(glm::vec3(v)); }
glm::vec4 v4(dvec3 v, double w = 0.0) { return glm::vec4(float(v.x), float(v.y), float(v.z), float(w)); }

TEST(OcclusionTwins_GL, SegmentTestsFloat32) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937_64 g(17);
    std::uniform_real_distribution<double> u(-1, 1);
    const char* names[4] = {"sphere", "disc", "polygon", "cylinder"};
    for (int kind = 0; kind < 4; ++kind) {
        Params p{};
        const dvec3 C = as_float({0.1, 1.0, -0.1});
        const dvec3 axis = as_float(glm::normalize(kind == 3 ? dvec3(1, 0.3, 0.2) : dvec3(0.3, -1, 0.2)));
        const double r = double(float(kind == 3 ? 0.3 : 0.55)), h = 1.2;
        p.C = v4(C, r), p.axis = v4(axis, h);
        srefl::ref::PolygonVertices V{};
        const int count = 6;
        const dvec3 e1 = glm::normalize(glm::cross(axis, dvec3(1, 0, 0))), e2 = glm::cross(axis, e1);
        for (int k = 0; k < count; ++k) {  // counter-clockwise about axis (the polygon's normal)
            const double t = 2 * M_PI * k / count + 0.2;
            V[k] = as_float(C + 0.6 * (std::cos(t) * e1 + std::sin(t) * e2));
            p.V[k] = v4(V[k]);
        }
        p.counts = glm::ivec4(count, 0, 0, 0);
        std::vector<glm::vec4> ab;
        std::vector<int> ref;
        for (int i = 0; i < 20000; ++i) {
            const dvec3 a = as_float({u(g), 1.0 + u(g), u(g)}), b = as_float({u(g), 1.0 + u(g), u(g)});
            ab.push_back(v4(a)), ab.push_back(v4(b));
            bool m = false;
            if (kind == 0) m = srefl::ref::segment_meets_sphere(a, b, C, r);
            else if (kind == 1) m = srefl::ref::segment_meets_disc(a, b, C, axis, r);
            else if (kind == 2) m = srefl::ref::segment_meets_polygon(a, b, C, axis, V, count);
            else m = srefl::ref::segment_meets_cylinder(a, b, C, axis, r, h);
            ref.push_back(m);
        }
        const std::vector<int> gpu = run(kind, p, ab);
        int differ = 0, met = 0;
        for (size_t i = 0; i < ref.size(); ++i) differ += gpu[i] != ref[i], met += ref[i];
        std::printf("    %-8s 20000 segments: %d met, %d answers differ in float32\n", names[kind], met, differ);
        EXPECT_LT(differ, 20) << names[kind];
        EXPECT_GT(met, 1000) << names[kind];
        EXPECT_LT(met, 19000) << names[kind];
    }
}

// The polygon's test takes either side's normal, as every other polygon function: with -n the
// side tests turn with the winding (srefl_polygon_orientation), so GPU and twin give the very same
// answers as with n. Before, the normal had to be the one the vertices turn counter-clockwise
// about, and with the other nothing was ever blocked.
TEST(OcclusionTwins_GL, SegmentMeetsPolygonEitherNormal) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937_64 g(23);
    std::uniform_real_distribution<double> u(-1, 1);
    const dvec3 C = as_float({0.1, 1.0, -0.1}), axis = as_float(glm::normalize(dvec3(0.3, -1, 0.2)));
    const dvec3 e1 = glm::normalize(glm::cross(axis, dvec3(1, 0, 0))), e2 = glm::cross(axis, e1);
    Params p{}, flipped{};
    srefl::ref::PolygonVertices V{};
    const int count = 5;
    for (int k = 0; k < count; ++k) {  // counter-clockwise about axis
        const double t = 2 * M_PI * k / count + 0.4;
        V[k] = as_float(C + 0.6 * (std::cos(t) * e1 + std::sin(t) * e2));
        p.V[k] = flipped.V[k] = v4(V[k]);
    }
    p.C = flipped.C = v4(C);
    p.axis = v4(axis), flipped.axis = v4(-axis);
    p.counts = flipped.counts = glm::ivec4(count, 0, 0, 0);
    std::vector<glm::vec4> ab;
    int met = 0, ref_differ = 0;
    for (int i = 0; i < 20000; ++i) {
        const dvec3 a = as_float({u(g), 1.0 + u(g), u(g)}), b = as_float({u(g), 1.0 + u(g), u(g)});
        ab.push_back(v4(a)), ab.push_back(v4(b));
        const bool m = srefl::ref::segment_meets_polygon(a, b, C, axis, V, count);
        met += m;
        ref_differ += m != srefl::ref::segment_meets_polygon(a, b, C, -axis, V, count);
    }
    const std::vector<int> gpu = run(2, p, ab), gpu_flipped = run(2, flipped, ab);
    int gpu_differ = 0;
    for (size_t i = 0; i < gpu.size(); ++i) gpu_differ += gpu[i] != gpu_flipped[i];
    std::printf("    20000 segments: %d met; n against -n: %d differ in the twin, %d on the GPU\n", met, ref_differ,
                gpu_differ);
    EXPECT_GT(met, 1000);
    EXPECT_EQ(ref_differ, 0);
    EXPECT_EQ(gpu_differ, 0);
}

const char* kPointMain = R"(
layout(local_size_x = 64) in;
layout(std430, binding = 0) readonly buffer Points { vec4 fl[]; };
layout(std430, binding = 1) writeonly buffer Out { vec4 S[]; };
layout(std430, binding = 2) readonly buffer Params { vec4 C; vec4 axis; vec4 V[16]; ivec4 counts; };
uniform int u_kind;
void main() {
    uint i = gl_GlobalInvocationID.x;
    if (2u * i + 1u >= uint(fl.length())) return;
    vec3 F = fl[2u * i].xyz, L = fl[2u * i + 1u].xyz;
    if (u_kind == 0) S[i] = srefl_sphere_reflection_point(F, L, C.xyz, C.w);
    else if (u_kind == 1) S[i] = srefl_mirror_reflection_point(F, L, C.xyz, axis.xyz);
    else S[i] = srefl_cylinder_reflection_point(F, L, C.xyz, axis.xyz, C.w, axis.w);
}
)";

std::vector<glm::vec4> run_points(int kind, const Params& params, const std::vector<glm::vec4>& fl) {
    static GLuint program = 0;
    if (!program) {
        std::string src = "#version 430 core\n";
        for (const char* f : {"lib/sphere_reflection_point.glsl", "lib/mirror_reflection_point.glsl",
                              "lib/cylinder_reflection_point.glsl"})
            src += srefl::resolve_includes(f);
        program = srefl::link_compute_program(src + kPointMain).release();
    }
    const size_t n = fl.size() / 2;
    GLuint buf[3];
    glGenBuffers(3, buf);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[0]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, fl.size() * sizeof(glm::vec4), fl.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[1]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, n * sizeof(glm::vec4), nullptr, GL_DYNAMIC_READ);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[2]);
    glBufferData(GL_SHADER_STORAGE_BUFFER, sizeof(Params), &params, GL_STATIC_DRAW);
    for (GLuint k = 0; k < 3; ++k) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, k, buf[k]);
    glUseProgram(program);
    glUniform1i(glGetUniformLocation(program, "u_kind"), kind);
    glDispatchCompute(GLuint((n + 63) / 64), 1, 1);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<glm::vec4> out(n);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, buf[1]);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, out.size() * sizeof(glm::vec4), out.data());
    glDeleteBuffers(3, buf);
    srefl::check_gl("reflection point twins");
    return out;
}

// The reflection points against their twins (ref::sphere_reflection_point,
// ref::mirror_reflection_point, ref::cylinder_reflection_point) on random floor points and lights
// around a mirror of size ~0.5: found the same but within float32 rounding of the boundary (a
// share under 1e-3), and S within 2e-5 of the double point (the solver's 2 Halley steps reach
// ~1e-6 relative in alpha: tests/gl/test_mirror_twins.cpp; 2e-5 is 20x that at the scene's scale).
TEST(OcclusionTwins_GL, ReflectionPointsFloat32) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937_64 g(29);
    std::uniform_real_distribution<double> u(-1, 1);
    const char* names[3] = {"sphere", "flat mirror", "cylinder"};
    for (int kind = 0; kind < 3; ++kind) {
        Params p{};
        const dvec3 C = as_float({0.1, 1.6, -0.1});
        const dvec3 axis = as_float(glm::normalize(kind == 2 ? dvec3(1, 0.3, 0.2) : dvec3(0.3, -1, 0.2)));
        const double r = double(float(0.45)), h = 1.2;
        p.C = v4(C, r), p.axis = v4(axis, h);
        std::vector<glm::vec4> fl;
        std::vector<srefl::ref::ReflectionPoint> ref;
        for (int i = 0; i < 20000; ++i) {
            const dvec3 F = as_float({3 * u(g), 0.0, 3 * u(g)}), L = as_float({0.8 * u(g), 1.6 + 1.3 * u(g), 0.8 * u(g)});
            fl.push_back(v4(F)), fl.push_back(v4(L));
            if (kind == 0) {
                const srefl::ref::SphereReflection s = srefl::ref::sphere_reflection_point(F, L, C, r);
                ref.push_back({s.found, s.S});
            } else if (kind == 1) {
                ref.push_back(srefl::ref::mirror_reflection_point(F, L, C, axis));
            } else {
                const srefl::ref::CylinderReflection c = srefl::ref::cylinder_reflection_point(F, L, C, axis, r, h);
                ref.push_back({c.found, c.S});
            }
        }
        const std::vector<glm::vec4> gpu = run_points(kind, p, fl);
        int differ = 0, found = 0;
        double worst = 0.0;
        for (size_t i = 0; i < ref.size(); ++i) {
            const bool f = gpu[i].w != 0.0f;
            if (f != ref[i].found) {
                ++differ;
                continue;
            }
            if (!f) continue;
            ++found;
            worst = std::max(worst, glm::length(dvec3(glm::vec3(gpu[i])) - ref[i].S));
        }
        std::printf("    %-11s 20000 points: %d found, %d differ in float32, worst |S - S_ref| %.2e\n", names[kind], found,
                    differ, worst);
        EXPECT_LT(differ, 20) << names[kind];
        EXPECT_GT(found, 2000) << names[kind];
        EXPECT_LT(found, 19000) << names[kind];  // and points with none
        EXPECT_LT(worst, 2e-5) << names[kind];
    }
}

}  // namespace
