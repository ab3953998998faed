#include "gl/sphere_tables.hpp"

#include "gl/gl_program.hpp"
#include "shader_interface.hpp"

namespace srefl {

SphereTables::SphereTables(const FloorVariant& variant)
    : size_(variant.sphere_table), pairs_(variant.lights * variant.spheres) {
    program_ = link_program(compose_floor_shader(variant, FloorStage::fullscreen_vertex, Target::gl330),
                            compose_sphere_table_fill_shader(variant));
    SceneUniforms::bind_blocks(program_.get());
    pair_location_ = glGetUniformLocation(program_.get(), "srefl_sphere_table_pair");

    texture_ = GlTexture::create();
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.get());
    glTexImage3D(GL_TEXTURE_2D_ARRAY, 0, GL_R32F, size_, size_, pairs_, 0, GL_RED, GL_FLOAT, nullptr);
    // Bilinear in uv, the second-order interpolation the warp is built for; clamped: past the
    // outermost texel centers E w is at its limit.
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    fbo_ = GlFramebuffer::create();
    vao_ = GlVertexArray::create();
    check_gl("sphere tables set-up");
}

void SphereTables::fill(const SceneUniforms& uniforms) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glViewport(0, 0, size_, size_);
    glUseProgram(program_.get());
    uniforms.bind();
    glBindVertexArray(vao_.get());
    for (int p = 0; p < pairs_; ++p) {
        glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, texture_.get(), 0, p);
        if (p == 0 && glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
            throw GlError("the sphere table's framebuffer (GL_R32F layer) is not complete");
        glUniform1i(pair_location_, p);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    ++fills_;
    check_gl("sphere tables fill");
}

void SphereTables::bind() const {
    glActiveTexture(GL_TEXTURE0 + kUnitSphereTables);
    glBindTexture(GL_TEXTURE_2D_ARRAY, texture_.get());
    glActiveTexture(GL_TEXTURE0);
}

void SphereTables::bind_sampler(GLuint floor_program) {
    const GLint at = glGetUniformLocation(floor_program, "srefl_sphere_tables");
    if (at < 0) return;
    glUseProgram(floor_program);
    glUniform1i(at, kUnitSphereTables);
    glUseProgram(0);
}

}  // namespace srefl
