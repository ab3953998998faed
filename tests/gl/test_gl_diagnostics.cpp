// What a failure tells: a compile log names the glsl/ file and line (the include resolver's
// #line table), GlError carries the stage and that file; and the GL owners give their objects back.
#include "../support/gl_fixture.hpp"
#include "gl/gl_object.hpp"
#include "gl/gl_program.hpp"
#include "compose/shader_compose.hpp"

#include <gtest/gtest.h>
#include <string>

namespace {

// lib/point_irradiance_at.glsl's line 15 is its only line with `inversesqrt(`; defined away, that
// line (and only it) no longer parses.
const char* kBrokenLine = "glsl/lib/point_irradiance_at.glsl:15";

std::string broken_fragment() {
    return srefl::compose_shader("#define inversesqrt )\n", "lib/point_irradiance_at.glsl", srefl::Target::gl330) +
           "out vec4 srefl_check;\nvoid main() { srefl_check = vec4(srefl_point_irradiance_at(vec3(0.0), vec3(0.0, 1.0, 0.0), vec3(1.0), 1.0)); }\n";
}

TEST(GlDiagnostics_GL, ACompileLogNamesTheFileAndLine) {
    SREFL_REQUIRE_CONTEXT();
    const std::string vertex = srefl::compose_shader("", "floor/fullscreen.vert.glsl", srefl::Target::gl330);
    try {
        srefl::link_program(vertex, broken_fragment());
        FAIL() << "the broken shader compiled";
    } catch (const srefl::GlError& e) {
        EXPECT_EQ(e.stage, "fragment");
        EXPECT_EQ(e.file, kBrokenLine) << e.what();
        EXPECT_NE(std::string(e.what()).find(kBrokenLine), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("fragment"), std::string::npos) << e.what();
    }
    // The same file and a line in the including file: the resolver resumes the numbering.
    const std::string included = srefl::resolve_includes("view/trace.frag.glsl");
    EXPECT_NE(included.find("#line 1 " + std::to_string(srefl::glsl_file_number("view/trace_hit.glsl"))),
              std::string::npos);
}

TEST(GlDiagnostics, NamesEachCompilersLocations) {
    const int k = srefl::glsl_file_number("lib/point_irradiance_at.glsl");
    const std::string K = std::to_string(k);
    EXPECT_EQ(srefl::name_glsl_lines(K + ":15(23): error: syntax error"),
              std::string(kBrokenLine) + "(23): error: syntax error\n");                        // Mesa
    EXPECT_EQ(srefl::name_glsl_lines("ERROR: " + K + ":15: '' : syntax error"),
              std::string("ERROR: ") + kBrokenLine + ": '' : syntax error\n");                 // glslang
    EXPECT_EQ(srefl::name_glsl_lines(K + "(15) : error C0000"), std::string(kBrokenLine) + " : error C0000\n");  // NVIDIA
    EXPECT_EQ(srefl::name_glsl_lines("0:3(1): error: x"), "0:3(1): error: x\n");  // 0: the host's text stays
    EXPECT_EQ(srefl::glsl_file_of_number(k), std::optional<std::string>("lib/point_irradiance_at.glsl"));
    EXPECT_FALSE(srefl::glsl_file_of_number(0));
}

TEST(GlDiagnostics_GL, OwnersDeleteTheirObjects) {
    SREFL_REQUIRE_CONTEXT();
    GLuint id = 0;
    {
        srefl::GlBuffer a = srefl::GlBuffer::create();
        glBindBuffer(GL_UNIFORM_BUFFER, a.get());  // a name becomes a buffer when first bound
        id = a.get();
        ASSERT_TRUE(glIsBuffer(id));
        srefl::GlBuffer b = std::move(a);
        EXPECT_EQ(a.get(), 0u);
        EXPECT_EQ(b.get(), id);
        glBindBuffer(GL_UNIFORM_BUFFER, 0);
    }
    EXPECT_FALSE(glIsBuffer(id));
    // A program whose fragment stage fails leaves no shader or program behind: every name GL
    // handed out between two probes (the vertex and fragment shaders) is free again.
    const GLuint before = glCreateProgram();
    glDeleteProgram(before);
    EXPECT_THROW(srefl::link_program(srefl::compose_shader("", "floor/fullscreen.vert.glsl", srefl::Target::gl330),
                                     broken_fragment()),
                 srefl::GlError);
    const GLuint after = glCreateProgram();
    glDeleteProgram(after);
    EXPECT_GT(after, before + 1);  // the two shaders were made in between
    for (GLuint name = before + 1; name < after; ++name) {
        EXPECT_FALSE(glIsShader(name)) << name;
        EXPECT_FALSE(glIsProgram(name)) << name;
    }
}

}  // namespace
