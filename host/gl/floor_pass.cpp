#include "gl/floor_pass.hpp"

#include "gl/gl_program.hpp"
#include "reference/reach.hpp"

#include <glm/vec4.hpp>
#include <string>

namespace srefl {
namespace {

// Largest arrays a variant takes: std140 vec4 arrays in the 16 KiB every GL 3.3 guarantees.
constexpr size_t kMaxPerKind = 512;
constexpr size_t kMaxLights = 1024;

void upload(GLuint ubo, const std::vector<glm::vec4>& data) {
    glBindBuffer(GL_UNIFORM_BUFFER, ubo);
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(glm::vec4)), data.data(),
                 GL_STATIC_DRAW);
}

}  // namespace

CulledScene cull(const Scene& scene) {
    CulledScene c;
    std::vector<bool> light_used(scene.lights.size(), false);
    for (const Object& o : scene.objects) {
        bool used = false;
        for (size_t k = 0; k < scene.lights.size(); ++k) {
            const bool contributes = o.reflectance > 0.0 && scene.lights[k].intensity > 0.0 &&
                                     ref::reflection_reach(scene.lights[k], o).reflects;
            used = used || contributes;
            light_used[k] = light_used[k] || contributes;
        }
        if (used) (o.type == ObjectType::circle ? c.circles : c.spheres).push_back(o);
    }
    for (size_t k = 0; k < scene.lights.size(); ++k)
        if (light_used[k]) c.lights.push_back(scene.lights[k]);
    return c;
}

CulledScene all_of(const Scene& scene) {
    CulledScene c;
    c.lights = scene.lights;
    for (const Object& o : scene.objects) (o.type == ObjectType::circle ? c.circles : c.spheres).push_back(o);
    return c;
}

FloorPass::FloorPass(const Scene& scene, Method method, const FloorGrid& grid, FloorPassOptions options)
    : grid_(grid) {
    const CulledScene c = options.cull ? cull(scene) : all_of(scene);
    if (c.circles.size() > kMaxPerKind || c.spheres.size() > kMaxPerKind || c.lights.size() > kMaxLights)
        throw GlError("the floor pass takes at most 512 objects of a kind and 1024 lights");
    variant_ = {method == Method::paper ? Method::paper : Method::exact, std::max<int>(1, int(c.lights.size())),
                int(c.circles.size()), int(c.spheres.size()), options.subsamples};
    program_ = link_program(compose_floor_shader(variant_, FloorStage::fullscreen_vertex, Target::gl330),
                            compose_floor_shader(variant_, FloorStage::map_fragment, Target::gl330));
    const char* blocks[4] = {"SreflLights", "SreflCircles", "SreflSpheres", "SreflGrid"};
    for (GLuint b = 0; b < 4; ++b) bind_uniform_block(program_, blocks[b], b);

    // Everything relative to the map's center, in double, before the cast to float: float32
    // then holds the scene's detail however far from the world origin it sits.
    const glm::dvec3 origin{(grid.x0 + grid.x1) / 2, 0.0, (grid.z0 + grid.z1) / 2};
    auto rel = [&](glm::dvec3 p, double w) { return glm::vec4(glm::vec3(p - origin), float(w)); };
    std::vector<glm::vec4> lights, circles, spheres;
    for (const Light& l : c.lights) lights.push_back(rel(l.position, l.intensity));
    if (lights.empty()) lights.push_back(glm::vec4(0.0f));
    for (const Object& o : c.circles) circles.push_back(rel(o.center, o.radius));
    for (const Object& o : c.circles) circles.push_back(glm::vec4(glm::vec3(o.normal), float(o.reflectance)));
    for (const Object& o : c.spheres) spheres.push_back(rel(o.center, o.radius));
    for (const Object& o : c.spheres) spheres.push_back(glm::vec4(float(o.reflectance), 0.0f, 0.0f, 0.0f));
    const std::vector<glm::vec4> grid_block = {
        glm::vec4(float(grid.x0 - origin.x), float(grid.z0 - origin.z), float(grid.dx()), float(grid.dz()))};

    glGenBuffers(4, ubos_);
    upload(ubos_[0], lights);
    if (!circles.empty()) upload(ubos_[1], circles);
    if (!spheres.empty()) upload(ubos_[2], spheres);
    upload(ubos_[3], grid_block);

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
    glDeleteBuffers(4, ubos_);
    glDeleteProgram(program_);
}

void FloorPass::draw() {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, grid_.width, grid_.height);
    glUseProgram(program_);
    for (GLuint b = 0; b < 4; ++b)
        if (b == 0 || b == 3 || (b == 1 && variant_.circles) || (b == 2 && variant_.spheres))
            glBindBufferBase(GL_UNIFORM_BUFFER, b, ubos_[b]);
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
