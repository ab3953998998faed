#include "gl/floor_pass.hpp"

#include "gl/gl_program.hpp"
#include "gl/scene_uniforms.hpp"
#include "reference/reach.hpp"

#include <glm/vec4.hpp>
#include <algorithm>
#include <cmath>
#include <string>

namespace srefl {
namespace {

bool is_horizontal(const Object& o) { return std::abs(o.normal.y) == 1.0; }

// The paper's closed form holds for horizontal discs: the floor shader takes them first.
CulledScene horizontal_first(CulledScene c) {
    std::stable_partition(c.circles.begin(), c.circles.end(), is_horizontal);
    return c;
}

}  // namespace

CulledScene cull(const Scene& scene, Method method, const FloorGrid* g) {
    CulledScene c;
    std::vector<bool> light_used(scene.lights.size(), false);
    for (const Object& o : scene.objects) {
        bool used = false;
        for (size_t k = 0; k < scene.lights.size(); ++k) {
            const bool contributes =
                o.reflectance > 0.0 && scene.lights[k].intensity > 0.0 &&
                ref::reflection_reach(scene.lights[k], o).reflects &&
                (!g || ref::patch_may_touch(scene.lights[k], o, method == Method::paper, g->x0, g->z0, g->x1, g->z1,
                                            std::max(g->dx(), g->dz())));
            used = used || contributes;
            light_used[k] = light_used[k] || contributes;
        }
        if (used) (o.type == ObjectType::circle ? c.circles : c.spheres).push_back(o);
    }
    for (size_t k = 0; k < scene.lights.size(); ++k)
        if (light_used[k]) c.lights.push_back(scene.lights[k]);
    return horizontal_first(c);
}

CulledScene all_of(const Scene& scene) {
    CulledScene c;
    c.lights = scene.lights;
    for (const Object& o : scene.objects) (o.type == ObjectType::circle ? c.circles : c.spheres).push_back(o);
    return horizontal_first(c);
}

FloorVariant variant_of(const CulledScene& c, Method method, int subsamples, bool direct_light) {
    FloorVariant v;
    v.method = method == Method::paper ? Method::paper : Method::exact;
    v.lights = std::max<int>(1, int(c.lights.size()));
    v.circles = int(c.circles.size());
    v.spheres = int(c.spheres.size());
    v.flat_circles = int(std::count_if(c.circles.begin(), c.circles.end(), is_horizontal));
    v.subsamples = subsamples;
    v.direct_light = direct_light;
    return v;
}

FloorPass::FloorPass(const Scene& scene, Method method, const FloorGrid& grid, FloorPassOptions options)
    : grid_(grid) {
    CulledScene c = options.cull ? cull(scene, method, &grid) : all_of(scene);
    if (options.direct_light) c.lights = scene.lights;  // every light shines on the floor directly
    // Everything relative to the map's center (SceneUniforms says why).
    const glm::dvec3 origin{(grid.x0 + grid.x1) / 2, 0.0, (grid.z0 + grid.z1) / 2};
    uniforms_ = std::make_unique<SceneUniforms>(c, origin, options.sphere_cutoff);
    variant_ = variant_of(c, method, options.subsamples, options.direct_light);
    variant_.sphere_steps = options.sphere_steps;
    program_ = link_program(compose_floor_shader(variant_, FloorStage::fullscreen_vertex, Target::gl330),
                            compose_floor_shader(variant_, FloorStage::map_fragment, Target::gl330));
    SceneUniforms::bind_blocks(program_);
    bind_uniform_block(program_, "SreflGrid", 3);

    const glm::vec4 grid_block(float(grid.x0 - origin.x), float(grid.z0 - origin.z), float(grid.dx()),
                               float(grid.dz()));
    glGenBuffers(1, &grid_ubo_);
    glBindBuffer(GL_UNIFORM_BUFFER, grid_ubo_);
    glBufferData(GL_UNIFORM_BUFFER, sizeof grid_block, &grid_block, GL_STATIC_DRAW);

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
    check_gl("floor pass set-up");
}

FloorPass::~FloorPass() {
    glDeleteFramebuffers(1, &fbo_);
    glDeleteTextures(1, &texture_);
    glDeleteVertexArrays(1, &vao_);
    glDeleteBuffers(1, &grid_ubo_);
    glDeleteProgram(program_);
}

void FloorPass::draw() {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, grid_.width, grid_.height);
    glUseProgram(program_);
    uniforms_->bind();
    glBindBufferBase(GL_UNIFORM_BUFFER, 3, grid_ubo_);
    glBindVertexArray(vao_);
    glDrawArrays(GL_TRIANGLES, 0, 3);
}

Image FloorPass::read() {
    Image image(grid_.width, grid_.height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, grid_.width, grid_.height, GL_RED, GL_FLOAT, image.pixels.data());
    check_gl("floor pass read-back");
    return image;  // framebuffer row y is the map's row j = y (map.frag.glsl)
}

}  // namespace srefl
