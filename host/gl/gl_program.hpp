// Shader programs, with every compile or link failure turned into an exception with the log.
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>
#include <stdexcept>
#include <string>

namespace srefl {

struct GlError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

GLuint link_program(const std::string& vertex_source, const std::string& fragment_source);
GLuint link_compute_program(const std::string& compute_source);

// Binds the uniform block `name` of the program to a binding point, if the program uses it.
void bind_uniform_block(GLuint program, const char* name, GLuint binding);

// Throws GlError naming `where` if glGetError reports anything.
void check_gl(const char* where);

}  // namespace srefl
