// Shader programs, with every compile or link failure turned into an exception with the log.
#pragma once
#include "gl/gl_object.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <stdexcept>
#include <string>

namespace srefl {

// An OpenGL failure. For a shader that does not compile: `stage` ("vertex", "fragment",
// "compute"; "link" for a program that does not link) and `file`, "glsl/FILE:LINE" of the first
// error the log names (the #line directives of resolve_includes, mapped back by
// name_glsl_lines); the message holds both and the whole log with every location so named.
struct GlError : std::runtime_error {
    explicit GlError(const std::string& what) : std::runtime_error(what) {}
    GlError(const std::string& what, std::string stage_, std::string file_)
        : std::runtime_error(what), stage(std::move(stage_)), file(std::move(file_)) {}
    std::string stage;  // empty: not a compile or link failure
    std::string file;   // empty: the log names no file of glsl/
};

GlProgram link_program(const std::string& vertex_source, const std::string& fragment_source);
GlProgram link_compute_program(const std::string& compute_source);

// Binds the uniform block `name` of the program to a binding point, if the program uses it.
void bind_uniform_block(GLuint program, const char* name, GLuint binding);

// Throws GlError naming `where` if glGetError reports anything.
void check_gl(const char* where);

// A float texture (GL_R32F, GL_RG32F or GL_RGBA32F; nearest filtering, so that it is complete
// without mipmaps and texelFetch reads it) of width x height.
GlTexture make_float_texture(GLenum internal_format, int width, int height, const float* texels = nullptr);

// A framebuffer drawing into `texture` (colour attachment 0, the pass's target), or GlError
// naming `what` where the driver cannot draw into it.
GlFramebuffer make_float_framebuffer(const GlTexture& texture, const std::string& what);

}  // namespace srefl
