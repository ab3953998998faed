// Runs GLSL itself at chosen points, on the GPU: a test compares the shader's own float32 result
// with the double reference, so it cannot drift from the shader (no hand port to keep in step).
//
//   std::vector<glm::vec4> eval_glsl_at_points(call, includes, points, defines = "", definitions = "")
//
// `call`: a GLSL expression of the per-point inputs in0, in1, in2, in3 (vec4 each), of type
// float, vec2, vec3 or vec4 (widened to vec4 with zeros), e.g.
//   "srefl_sphere_irradiance_exact(in0.xyz, in1.xyz, in0.w, in2.xyz, in1.w, in2.w)".
// `includes`: files of glsl/ (e.g. "lib/sphere_irradiance_exact.glsl"), resolved by the host's
// include resolver, after `defines` (e.g. "#define SREFL_SPHERE_IRRADIANCE_EXACT_STEPS 1\n").
// `points`: the inputs, one GlslInput (4 vec4) a point. Returns one vec4 a point, same order.
// `definitions`: GLSL after the includes and the inputs' declarations, before main: the bodies of
// functions that an included file declares and leaves to its pass (they may read in0 .. in3).
//
// How: GLSL 3.30 core; each point is one GL_POINTS vertex whose inputs are vertex attributes
// passed to the fragment stage as flat varyings (bit-exact), drawn at its own pixel of an
// RGBA32F target 1024 wide, read back as float. The call runs in the fragment shader, as the
// library's functions do in the floor pass. Needs a current context (SREFL_REQUIRE_CONTEXT()).
// Throws srefl::GlError if the shader does not compile (its message names glsl/FILE:LINE).
#pragma once
#include "gl/gl_object.hpp"
#include "gl/gl_program.hpp"
#include "compose/shader_compose.hpp"

#include <glm/vec4.hpp>
#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace srefl::test {

using GlslInput = std::array<glm::vec4, 4>;  // in0 .. in3

inline std::vector<glm::vec4> eval_glsl_at_points(const std::string& call, const std::vector<std::string>& includes,
                                                  const std::vector<GlslInput>& points,
                                                  const std::string& defines = "",
                                                  const std::string& definitions = "") {
    constexpr int kWidth = 1024;
    if (points.empty()) return {};
    const int height = int((points.size() + kWidth - 1) / kWidth);
    const std::string vertex =
        "#version 330 core\n"
        "layout(location = 0) in vec4 a0;\nlayout(location = 1) in vec4 a1;\n"
        "layout(location = 2) in vec4 a2;\nlayout(location = 3) in vec4 a3;\n"
        "flat out vec4 in0, in1, in2, in3;\n"
        "void main() {\n"
        "    in0 = a0; in1 = a1; in2 = a2; in3 = a3;\n"
        "    int x = gl_VertexID % " + std::to_string(kWidth) + ", y = gl_VertexID / " + std::to_string(kWidth) + ";\n"
        "    gl_Position = vec4((vec2(x, y) + 0.5) / vec2(" + std::to_string(kWidth) + ", " + std::to_string(height) +
        ") * 2.0 - 1.0, 0.0, 1.0);\n"
        "    gl_PointSize = 1.0;\n"
        "}\n";
    std::string fragment = "#version 330 core\n" + defines;
    for (const std::string& file : includes) fragment += resolve_includes(file);
    fragment +=
        "#line 1 0\n"
        "flat in vec4 in0, in1, in2, in3;\n"
        "layout(location = 0) out vec4 srefl_eval_out;\n" +
        definitions +
        "vec4 srefl_eval_vec4(float x) { return vec4(x, 0.0, 0.0, 0.0); }\n"
        "vec4 srefl_eval_vec4(vec2 x) { return vec4(x, 0.0, 0.0); }\n"
        "vec4 srefl_eval_vec4(vec3 x) { return vec4(x, 0.0); }\n"
        "vec4 srefl_eval_vec4(vec4 x) { return x; }\n"
        "void main() { srefl_eval_out = srefl_eval_vec4(" + call + "); }\n";
    const GlProgram program = link_program(vertex, fragment);

    const GlTexture target = GlTexture::create();
    glBindTexture(GL_TEXTURE_2D, target.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kWidth, height, 0, GL_RGBA, GL_FLOAT, nullptr);
    const GlFramebuffer fbo = GlFramebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target.get(), 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GlError("eval_glsl_at_points: the RGBA32F target is not complete");

    const GlVertexArray vao = GlVertexArray::create();
    glBindVertexArray(vao.get());
    const GlBuffer vbo = GlBuffer::create();
    glBindBuffer(GL_ARRAY_BUFFER, vbo.get());
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(points.size() * sizeof(GlslInput)), points.data(), GL_STATIC_DRAW);
    for (GLuint k = 0; k < 4; ++k) {
        glEnableVertexAttribArray(k);
        glVertexAttribPointer(k, 4, GL_FLOAT, GL_FALSE, GLsizei(sizeof(GlslInput)),
                              reinterpret_cast<const void*>(k * sizeof(glm::vec4)));
    }
    glViewport(0, 0, kWidth, height);
    const float nan_fill[4] = {NAN, NAN, NAN, NAN};  // a point not drawn reads NaN, not a plausible 0
    glClearBufferfv(GL_COLOR, 0, nan_fill);
    glDisable(GL_BLEND);
    glUseProgram(program.get());
    glDrawArrays(GL_POINTS, 0, GLsizei(points.size()));

    std::vector<glm::vec4> all(size_t(kWidth) * height);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, kWidth, height, GL_RGBA, GL_FLOAT, all.data());
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    check_gl("eval_glsl_at_points");
    all.resize(points.size());
    return all;
}

}  // namespace srefl::test
