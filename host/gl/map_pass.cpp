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
    d.occlusion_pairs = options.occlusion_pairs;
    return make_draw_list(scene, d);
}

MapPass::MapPass(const Scene& scene, Method method, const FloorGrid& grid, MapPassOptions options)
    : grid_(grid) {
    const DrawList drawn = map_draw_list(scene, method, grid, options);
    // Everything relative to the map's center (SceneUniforms says why).
    const glm::dvec3 origin{(grid.x0 + grid.x1) / 2, 0.0, (grid.z0 + grid.z1) / 2};
    uniforms_ = std::make_unique<SceneUniforms>(drawn, origin, options.sphere_cutoff);
    variant_ = variant_of(drawn, method, options.subsamples, options.direct_light, options.sphere_steps);
    if (method == Method::exact && !drawn.spheres.empty()) variant_.sphere_table = options.sphere_table;
    variant_.filtered_edges = options.filtered_edges && options.subsamples <= 1;
    program_ = link_program(compose_floor_shader(variant_, FloorStage::fullscreen_vertex, Target::gl330),
                            compose_floor_shader(variant_, FloorStage::map_fragment, Target::gl330));
    SceneUniforms::bind_blocks(program_.get());
    bind_uniform_block(program_.get(), kBlockGrid, kBindingGrid);
    if (variant_.sphere_table > 0) {
        sphere_tables_ = std::make_unique<SphereTables>(variant_);
        SphereTables::bind_sampler(program_.get());
        sphere_tables_->fill(*uniforms_);
    }

    const PackedBlock grid_block = pack_grid_block(grid, origin);
    grid_ubo_ = GlBuffer::create();
    glBindBuffer(GL_UNIFORM_BUFFER, grid_ubo_.get());
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(grid_block.bytes.size()), grid_block.bytes.data(), GL_STATIC_DRAW);

    vao_ = GlVertexArray::create();
    texture_ = GlTexture::create();
    glBindTexture(GL_TEXTURE_2D, texture_.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, grid.width, grid.height, 0, GL_RED, GL_FLOAT, nullptr);
    fbo_ = GlFramebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_.get(), 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GlError("the float framebuffer (GL_R32F " + std::to_string(grid.width) + "x" +
                      std::to_string(grid.height) + ") is not complete");
    check_gl("map pass set-up");
}

void MapPass::draw() {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glViewport(0, 0, grid_.width, grid_.height);
    glUseProgram(program_.get());
    uniforms_->bind();
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingGrid, grid_ubo_.get());
    if (sphere_tables_) sphere_tables_->bind();
    glBindVertexArray(vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

void MapPass::fill_sphere_tables() {
    if (sphere_tables_) sphere_tables_->fill(*uniforms_);
}

Image MapPass::read() {
    Image image(grid_.width, grid_.height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, grid_.width, grid_.height, GL_RED, GL_FLOAT, image.pixels.data());
    check_gl("map pass read-back");
    return image;  // framebuffer row y is the map's row j = y (map.frag.glsl)
}

}  // namespace srefl
