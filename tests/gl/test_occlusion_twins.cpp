// The GLSL library's segment tests (glsl/lib/segment_meets_*.glsl) against their double C++ twins
// (reference/occlusion.hpp), in float32 by a compute shader (Mesa llvmpipe here), on random
// segments near each kind of object. The inputs are rounded to float first, so the two see the
// same geometry; they may differ only where float32 rounding decides, within ~1e-6 of a boundary:
// the share of differing answers must stay under 1e-3, and both answers must occur.
#include "gl/gl_program.hpp"
#include "gl/shader_compose.hpp"
#include "../support/gl_fixture.hpp"
#include "reference/occlusion.hpp"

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

}  // namespace
