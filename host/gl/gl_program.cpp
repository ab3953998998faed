#include "gl/gl_program.hpp"

#include <vector>

namespace srefl {
namespace {

GLuint compile(GLenum stage, const std::string& source) {
    GLuint shader = glCreateShader(stage);
    const char* text = source.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE, length = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (ok == GL_TRUE) return shader;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(length) + 1, '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    glDeleteShader(shader);
    throw GlError(std::string("shader compilation failed: ") + log.data());
}

GLuint link(std::initializer_list<GLuint> shaders) {
    GLuint program = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(program, s);
    glLinkProgram(program);
    for (GLuint s : shaders) glDeleteShader(s);
    GLint ok = GL_FALSE, length = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (ok == GL_TRUE) return program;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::vector<char> log(static_cast<size_t>(length) + 1, '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    glDeleteProgram(program);
    throw GlError(std::string("program link failed: ") + log.data());
}

}  // namespace

GLuint link_program(const std::string& vertex_source, const std::string& fragment_source) {
    GLuint vs = compile(GL_VERTEX_SHADER, vertex_source);
    GLuint fs;
    try {
        fs = compile(GL_FRAGMENT_SHADER, fragment_source);
    } catch (...) {
        glDeleteShader(vs);
        throw;
    }
    return link({vs, fs});
}

GLuint link_compute_program(const std::string& compute_source) {
    return link({compile(GL_COMPUTE_SHADER, compute_source)});
}

void bind_uniform_block(GLuint program, const char* name, GLuint binding) {
    const GLuint index = glGetUniformBlockIndex(program, name);
    if (index != GL_INVALID_INDEX) glUniformBlockBinding(program, index, binding);
}

void check_gl(const char* where) {
    const GLenum e = glGetError();
    if (e != GL_NO_ERROR) throw GlError(std::string(where) + ": OpenGL error " + std::to_string(e));
}

}  // namespace srefl
