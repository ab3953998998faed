// An existing OpenGL program that drops srefl's GLSL into its own floor shader: it reads the
// library from SREFL_GLSL_DIR, resolves its #include lines, and sets its own uniforms. It draws
// the disc's reflection onto a 64x64 floor map, seen from above, and checks two pixels against
// docs/physics.md's closed form. Exit 0: right, 1: wrong, 77: no OpenGL context here.
#include <srefl/gl/egl_context.hpp>  // stands in for your app's own context (GLFW, SDL, Qt, ...)

#include <GL/gl.h>
#include <GL/glext.h>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <set>
#include <string>

// Your shader: your uniforms; srefl's function does the optics (glsl/lib/, one function a file).
const char* kFragment = R"(
uniform vec3 u_light;        // the light, intensity 1
uniform vec4 u_disc;         // xyz: the mirror disc's center, w: its radius (horizontal, R = 1)
uniform vec4 u_floor;        // x0, z0 of the map and its size in x and z
out vec4 colour;
void main() {
    vec2 xz = u_floor.xy + gl_FragCoord.xy / 64.0 * u_floor.zw;
    colour = vec4(srefl_circle_irradiance_exact(vec3(xz.x, 0.0, xz.y), u_light, 1.0, u_disc.xyz,
                                                vec3(0.0, -1.0, 0.0), u_disc.w, 1.0), 0.0, 0.0, 1.0);
})";
const char* kVertex = "#version 330 core\nvoid main() { vec2 p = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);"
                      " gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0); }\n";

std::string glsl(const std::string& file, std::set<std::string>& seen) {  // #include resolved, each file once
    if (!seen.insert(file).second) return "";
    std::ifstream in(std::string(SREFL_GLSL_DIR) + "/" + file);
    std::string line, text;
    while (std::getline(in, line))
        text += line.rfind("#include \"", 0) ? line + "\n" : glsl(line.substr(10, line.find('"', 10) - 10), seen);
    return text;
}

GLuint compile(GLenum stage, const std::string& source) {
    GLuint s = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(s, 1, &text, nullptr);
    glCompileShader(s);
    GLint ok = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    char log[1024] = "";
    if (!ok) glGetShaderInfoLog(s, sizeof log, nullptr, log), std::fprintf(stderr, "%s\n", log);
    return s;
}

int main() {
    std::unique_ptr<srefl::EglContext> context;
    try { context = srefl::EglContext::create(); } catch (const std::exception& e) { return std::puts(e.what()), 77; }
    std::set<std::string> seen;
    const std::string fragment = "#version 330 core\n" + glsl("lib/circle_irradiance_exact.glsl", seen) + kFragment;
    GLuint program = glCreateProgram(), vao, fbo, texture;
    glAttachShader(program, compile(GL_VERTEX_SHADER, kVertex));
    glAttachShader(program, compile(GL_FRAGMENT_SHADER, fragment));
    glLinkProgram(program);
    glUseProgram(program);
    glUniform3f(glGetUniformLocation(program, "u_light"), 0.3f, 1.0f, 0.0f);
    glUniform4f(glGetUniformLocation(program, "u_disc"), 0.0f, 2.0f, 0.0f, 0.5f);
    glUniform4f(glGetUniformLocation(program, "u_floor"), -4.0f, -4.0f, 8.0f, 8.0f);
    glGenTextures(1, &texture), glBindTexture(GL_TEXTURE_2D, texture);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, 64, 64, 0, GL_RED, GL_FLOAT, nullptr);
    glGenFramebuffers(1, &fbo), glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture, 0);
    glGenVertexArrays(1, &vao), glBindVertexArray(vao);
    glViewport(0, 0, 64, 64), glDrawArrays(GL_TRIANGLES, 0, 3);
    float map[64 * 64];
    glReadPixels(0, 0, 64, 64, GL_RED, GL_FLOAT, map);
    // docs/physics.md: h = d - yl = 1, patch center xs = -d xl/h = -0.6, radius r1 = r (2d - yl)/h = 1.5;
    // inside, E = yv/|F - L'|^3 with L' = (0.3, 3, 0). Pixel column 28 covers x in [-0.5, -0.375].
    const double z = 0.0625, expected = 3.0 / std::pow(0.7375 * 0.7375 + 9.0 + z * z, 1.5);
    const float inside = map[32 * 64 + 28], outside = map[32 * 64 + 48];  // x = 2.06: beyond -0.6 + 1.5
    std::printf("E inside %.6f (closed form %.6f), outside %.6f\n", inside, expected, outside);
    return std::abs(inside - expected) < 1e-5 * expected && outside == 0.0f && glGetError() == GL_NO_ERROR ? 0 : 1;
}
