// The GLSL srefl_circle_irradiance_paper against its C++ twin, run on the GPU at chosen floor
// points; and the misuse it used to allow: passing a (tilted) disc's normal must not compile. The
// function takes no normal, as the paper's form holds for horizontal discs only.
#include "../support/gl_fixture.hpp"
#include "gl/gl_program.hpp"
#include "compose/shader_compose.hpp"
#include "reference/circle.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <string>
#include <vector>

namespace {

constexpr int kSide = 64;

const char* kVertex = "#version 330 core\n"
                      "void main() { vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);"
                      " gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";

std::string fragment(const std::string& call) {
    return "#version 330 core\n" + srefl::resolve_includes("lib/circle_irradiance_paper.glsl") +
           "uniform vec3 u_light;\nuniform vec4 u_disc;\nuniform vec4 u_floor;\nout vec4 colour;\n"
           "void main() {\n"
           "    vec2 xz = u_floor.xy + gl_FragCoord.xy / float(" + std::to_string(kSide) + ") * u_floor.zw;\n"
           "    vec3 F = vec3(xz.x, 0.0, xz.y);\n"
           "    colour = vec4(" + call + ", 0.0, 0.0, 1.0);\n}\n";
}

// E at the centers of a kSide x kSide grid over [x0, x0 + w] x [z0, z0 + w], row-major, z up.
std::vector<float> gpu_map(glm::dvec3 L, glm::dvec3 P, double r, double x0, double z0, double w) {
    const srefl::GlProgram owned =
        srefl::link_program(kVertex, fragment("srefl_circle_irradiance_paper(F, u_light, 1.5, u_disc.xyz, u_disc.w, 0.8)"));
    const GLuint program = owned.get();
    GLuint vao = 0, fbo = 0, texture = 0;
    glUseProgram(program);
    glUniform3f(glGetUniformLocation(program, "u_light"), float(L.x), float(L.y), float(L.z));
    glUniform4f(glGetUniformLocation(program, "u_disc"), float(P.x), float(P.y), float(P.z), float(r));
    glUniform4f(glGetUniformLocation(program, "u_floor"), float(x0), float(z0), float(w), float(w));
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, kSide, kSide, 0, GL_RED, GL_FLOAT, nullptr);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glViewport(0, 0, kSide, kSide);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<float> map(kSide * kSide);
    glReadPixels(0, 0, kSide, kSide, GL_RED, GL_FLOAT, map.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &texture);
    glDeleteVertexArrays(1, &vao);
    srefl::check_gl("circle_irradiance_paper map");
    return map;
}

TEST(CirclePaperGlsl_GL, MatchesTheDoubleTwin) {
    SREFL_REQUIRE_CONTEXT();
    struct Case { glm::dvec3 L, P; double r; };
    for (const Case& c : {Case{{0, 1, 0}, {0, 2, 0}, 0.5}, Case{{0.3, 1, -0.2}, {0.2, 2, 0.1}, 0.5},
                          Case{{1.0, 0.5, 0.4}, {0.5, 1.5, 0}, 0.3}}) {
        const glm::dvec3 spot = srefl::ref::circle_patch_paper(c.L, c.P, c.r);
        const double x0 = spot.x - 1.5 * spot.z, z0 = spot.y - 1.5 * spot.z, w = 3 * spot.z;
        const std::vector<float> map = gpu_map(c.L, c.P, c.r, x0, z0, w);
        int lit = 0;
        for (int j = 0; j < kSide; ++j)
            for (int i = 0; i < kSide; ++i) {
                const glm::dvec3 F{x0 + (i + 0.5) * w / kSide, 0, z0 + (j + 0.5) * w / kSide};
                // Skip centers within 1e-4 r1 of the rim: float32 may put them on either side.
                if (std::abs(std::hypot(F.x - spot.x, F.z - spot.y) - spot.z) < 1e-4 * spot.z) continue;
                const double E = srefl::ref::circle_irradiance_paper(F, c.L, 1.5, c.P, c.r, 0.8);
                // float32: a few ULP in each of ~20 operations; 1e-5 relative leaves room for GPUs
                // whose division is 2.5 ULP.
                EXPECT_NEAR(map[j * kSide + i], E, 1e-5 * E) << i << " " << j;
                lit += E > 0.0;
            }
        EXPECT_GT(lit, kSide * kSide / 4);  // pi/9 of the square is inside the patch
    }
}

TEST(CirclePaperGlsl_GL, ANormalDoesNotCompile) {
    // The misuse that was silently wrong (a tilted disc's normal, rel-L1 0.93) is a compile error.
    SREFL_REQUIRE_CONTEXT();
    EXPECT_THROW(srefl::link_program(kVertex, fragment("srefl_circle_irradiance_paper(F, u_light, 1.0, u_disc.xyz,"
                                                       " normalize(vec3(0.3, -1.0, 0.2)), u_disc.w, 1.0)")),
                 srefl::GlError);
}

}  // namespace
