// Move-only owners of OpenGL objects: each deletes its object when it goes, so a constructor that
// throws half-way (a shader that does not compile, a framebuffer that is not complete) gives back
// what it made before. Needs the context that made the object current when it is destroyed.
#pragma once
#include <GL/gl.h>
#include <GL/glext.h>
#include <utility>

namespace srefl {

template <class Kind>
class GlObject {
public:
    GlObject() = default;
    explicit GlObject(GLuint id) : id_(id) {}  // takes ownership of id (0: none)
    ~GlObject() { reset(); }
    GlObject(GlObject&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
    GlObject& operator=(GlObject&& o) noexcept {
        if (this != &o) reset(std::exchange(o.id_, 0));
        return *this;
    }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;

    // A new object (glGen* / glCreate*) of the kinds that take no argument.
    static GlObject create() { return GlObject(Kind::create()); }

    GLuint get() const { return id_; }
    explicit operator bool() const { return id_ != 0; }
    void reset(GLuint id = 0) {
        if (id_ != 0) Kind::destroy(id_);
        id_ = id;
    }
    GLuint release() { return std::exchange(id_, 0); }

private:
    GLuint id_ = 0;
};

namespace gl_kind {
struct Program {
    static GLuint create() { return glCreateProgram(); }
    static void destroy(GLuint id) { glDeleteProgram(id); }
};
struct Shader {  // no create(): GlShader(glCreateShader(stage))
    static void destroy(GLuint id) { glDeleteShader(id); }
};
#define SREFL_GL_GEN_DELETE(Name, gen, del)                 \
    struct Name {                                           \
        static GLuint create() {                            \
            GLuint id = 0;                                  \
            gen(1, &id);                                    \
            return id;                                      \
        }                                                   \
        static void destroy(GLuint id) { del(1, &id); }     \
    };
SREFL_GL_GEN_DELETE(Buffer, glGenBuffers, glDeleteBuffers)
SREFL_GL_GEN_DELETE(Texture, glGenTextures, glDeleteTextures)
SREFL_GL_GEN_DELETE(Framebuffer, glGenFramebuffers, glDeleteFramebuffers)
SREFL_GL_GEN_DELETE(Renderbuffer, glGenRenderbuffers, glDeleteRenderbuffers)
SREFL_GL_GEN_DELETE(VertexArray, glGenVertexArrays, glDeleteVertexArrays)
SREFL_GL_GEN_DELETE(Query, glGenQueries, glDeleteQueries)
#undef SREFL_GL_GEN_DELETE
}  // namespace gl_kind

using GlProgram = GlObject<gl_kind::Program>;
using GlShader = GlObject<gl_kind::Shader>;
using GlBuffer = GlObject<gl_kind::Buffer>;
using GlTexture = GlObject<gl_kind::Texture>;
using GlFramebuffer = GlObject<gl_kind::Framebuffer>;
using GlRenderbuffer = GlObject<gl_kind::Renderbuffer>;
using GlVertexArray = GlObject<gl_kind::VertexArray>;
using GlQuery = GlObject<gl_kind::Query>;

}  // namespace srefl
