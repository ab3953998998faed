#include "gl/gl_program.hpp"

#include "compose/shader_compose.hpp"

#include <cctype>
#include <vector>

namespace srefl {
namespace {

const char* stage_name(GLenum stage) {
    return stage == GL_VERTEX_SHADER ? "vertex" : stage == GL_FRAGMENT_SHADER ? "fragment" : "compute";
}

// "glsl/FILE:LINE" at the start of the first line of a named log that has one.
std::string first_file(const std::string& named_log) {
    for (size_t at = named_log.find("glsl/"); at != std::string::npos; at = named_log.find("glsl/", at + 1)) {
        size_t end = named_log.find(':', at);
        if (end == std::string::npos) break;
        size_t digits = end + 1;
        while (digits < named_log.size() && std::isdigit(static_cast<unsigned char>(named_log[digits]))) ++digits;
        if (digits > end + 1) return named_log.substr(at, digits - at);
    }
    return "";
}

GlShader compile(GLenum stage, const std::string& source) {
    GlShader shader(glCreateShader(stage));
    const char* text = source.c_str();
    glShaderSource(shader.get(), 1, &text, nullptr);
    glCompileShader(shader.get());
    GLint ok = GL_FALSE, length = 0;
    glGetShaderiv(shader.get(), GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;
    glGetShaderiv(shader.get(), GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(length) + 1, '\0');
    glGetShaderInfoLog(shader.get(), length, nullptr, log.data());
    const std::string named = name_glsl_lines(log.data());
    const std::string file = first_file(named);
    throw GlError(std::string(stage_name(stage)) + " shader compilation failed" +
                      (file.empty() ? "" : " at " + file) + ": " + named,
                  stage_name(stage), file);
}

GlProgram link(std::initializer_list<const GlShader*> shaders) {
    GlProgram program = GlProgram::create();
    for (const GlShader* s : shaders) glAttachShader(program.get(), s->get());
    glLinkProgram(program.get());
    for (const GlShader* s : shaders) glDetachShader(program.get(), s->get());
    GLint ok = GL_FALSE, length = 0;
    glGetProgramiv(program.get(), GL_LINK_STATUS, &ok);
    if (ok == GL_TRUE) return program;
    glGetProgramiv(program.get(), GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(length) + 1, '\0');
    glGetProgramInfoLog(program.get(), length, nullptr, log.data());
    const std::string named = name_glsl_lines(log.data());
    throw GlError("program link failed: " + named, "link", first_file(named));
}

}  // namespace

GlProgram link_program(const std::string& vertex_source, const std::string& fragment_source) {
    const GlShader vs = compile(GL_VERTEX_SHADER, vertex_source);
    const GlShader fs = compile(GL_FRAGMENT_SHADER, fragment_source);
    return link({&vs, &fs});
}

GlProgram link_compute_program(const std::string& compute_source) {
    const GlShader cs = compile(GL_COMPUTE_SHADER, compute_source);
    return link({&cs});
}

void bind_uniform_block(GLuint program, const char* name, GLuint binding) {
    const GLuint index = glGetUniformBlockIndex(program, name);
    if (index != GL_INVALID_INDEX) glUniformBlockBinding(program, index, binding);
}

void check_gl(const char* where) {
    const GLenum e = glGetError();
    if (e != GL_NO_ERROR) throw GlError(std::string(where) + ": OpenGL error " + std::to_string(e));
}

GlTexture make_float_texture(GLenum internal_format, int width, int height, const float* texels) {
    const GLenum format = internal_format == GL_R32F ? GL_RED : internal_format == GL_RG32F ? GL_RG : GL_RGBA;
    GlTexture t = GlTexture::create();
    glBindTexture(GL_TEXTURE_2D, t.get());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GLint(internal_format), width, height, 0, format, GL_FLOAT, texels);
    return t;
}

GlFramebuffer make_float_framebuffer(const GlTexture& texture, const std::string& what) {
    GlFramebuffer fbo = GlFramebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture.get(), 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw GlError(what + " is not complete");
    return fbo;
}

}  // namespace srefl
