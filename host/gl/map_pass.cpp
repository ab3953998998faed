#include "gl/map_pass.hpp"

#include "gl/gl_program.hpp"
#include "gl/scene_uniforms.hpp"
#include "draw/pack_blocks.hpp"

#include <glm/vec4.hpp>
#include <algorithm>
#include <cmath>
#include <string>

namespace srefl {

DrawList map_draw_list(const Scene& scene, Method method, const FloorGrid& grid, const MapPassOptions& options) {
    DrawListOptions d;
    d.method = method;
    d.cull = options.cull;
    d.extent = &grid;
    d.every_light = options.direct_light;  // every light shines on the floor directly
    return make_draw_list(scene, d);
}

MapPass::MapPass(const Scene& scene, Method method, const FloorGrid& grid, MapPassOptions options)
    : grid_(grid) {
    const DrawList drawn = map_draw_list(scene, method, grid, options);
    // Everything relative to the map's center (SceneUniforms says why).
    const glm::dvec3 origin{(grid.x0 + grid.x1) / 2, 0.0, (grid.z0 + grid.z1) / 2};
    uniforms_ = std::make_unique<SceneUniforms>(drawn, origin, options.sphere_cutoff);
    variant_ = variant_of(drawn, method, options.subsamples, options.direct_light, options.sphere_steps);
    program_ = link_program(compose_floor_shader(variant_, FloorStage::fullscreen_vertex, Target::gl330),
                            compose_floor_shader(variant_, FloorStage::map_fragment, Target::gl330));
    SceneUniforms::bind_blocks(program_);
    bind_uniform_block(program_, kBlockGrid, kBindingGrid);

    const PackedBlock grid_block = pack_grid_block(grid, origin);
    glGenBuffers(1, &grid_ubo_);
    glBindBuffer(GL_UNIFORM_BUFFER, grid_ubo_);
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(grid_block.bytes.size()), grid_block.bytes.data(), GL_STATIC_DRAW);

    glGenVertexArrays(1, &vao_);
    glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, grid.width, grid.height, 0, GL_RED, GL_FLOAT, nullptr);
    glGenFramebuffers(1, &fbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GlError("the float framebuffer (GL_R32F " + std::to_string(grid.width) + "x" +
                      std::to_string(grid.height) + ") is not complete");
    check_gl("map pass set-up");
}

MapPass::~MapPass() {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteTextures(1, &texture_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteBuffers(1, &grid_ubo_);
    glDeleteProgram(program_);
}

void MapPass::draw() {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, grid_.width, grid_.height);
    glUseProgram(program_);
    uniforms_->bind();
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingGrid, grid_ubo_);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

Image MapPass::read() {
    Image image(grid_.width, grid_.height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, grid_.width, grid_.height, GL_RED, GL_FLOAT, image.pixels.data());
    check_gl("map pass read-back");
    return image;  // framebuffer row y is the map's row j = y (map.frag.glsl)
}

}  // namespace srefl
