#include "gl/scene_uniforms.hpp"

#include "gl/floor_pass.hpp"
#include "gl/gl_program.hpp"
#include "reference/circle.hpp"
#include "reference/sphere_cutoff.hpp"
#include "stability/float_guard.hpp"

#include <glm/vec4.hpp>
#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace srefl {
namespace {

void upload(GLuint ubo, const std::vector<glm::vec4>& data) {
    glBindBuffer(GL_UNIFORM_BUFFER, ubo);
    glBufferData(GL_UNIFORM_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(glm::vec4)), data.data(),
                 GL_STATIC_DRAW);
}

// ref::sphere_cutoff_radius costs a few ms a pair; the viewer builds its uniforms every frame
// while the scene changes only on a key: remember the answers (the GL thread only).
double cached_cutoff_radius(const Light& l, const Object& o, double epsilon) {
    using Key = std::array<double, 10>;
    static std::map<Key, double> cache;
    const Key key{l.position.x, l.position.y, l.position.z, l.intensity, o.center.x, o.center.y, o.center.z,
                  o.radius, o.reflectance, epsilon};
    auto it = cache.find(key);
    if (it != cache.end()) return it->second;
    if (cache.size() > 4096) cache.clear();
    return cache[key] = ref::sphere_cutoff_radius(l.position, l.intensity, o.center, o.radius, o.reflectance, epsilon);
}

}  // namespace

SceneUniforms::SceneUniforms(const CulledScene& c, glm::dvec3 origin, double sphere_cutoff)
    : circles_(!c.circles.empty()), spheres_(!c.spheres.empty()) {
    if (c.circles.size() > kMaxObjectsPerKind || c.spheres.size() > kMaxObjectsPerKind || c.lights.size() > kMaxLights)
        throw GlError("the floor shader takes at most " + std::to_string(kMaxObjectsPerKind) + " objects of a kind and " +
                      std::to_string(kMaxLights) + " lights");
    auto rel = [&](glm::dvec3 p, double w) { return glm::vec4(glm::vec3(p - origin), float(w)); };
    std::vector<glm::vec4> lights, circles, spheres;
    for (const Light& l : c.lights) lights.push_back(rel(l.position, l.intensity));
    if (lights.empty()) lights.push_back(glm::vec4(0.0f));  // the block needs one element
    // Rounding must not move a light across a disc's plane or into a sphere (issue 5).
    std::vector<glm::dvec3> lights_rel;
    for (const Light& l : c.lights) lights_rel.push_back(l.position - origin);
    for (const Object& o : c.circles)
        circles.push_back(glm::vec4(stability::float_disc_center(o.center - origin, o.normal, lights_rel), float(o.radius)));
    for (const Object& o : c.circles) circles.push_back(glm::vec4(glm::vec3(o.normal), float(o.reflectance)));
    for (const Object& o : c.spheres)
        spheres.push_back(glm::vec4(glm::vec3(o.center - origin), stability::float_sphere_radius(o.center - origin, o.radius, lights_rel)));
    for (const Object& o : c.spheres) spheres.push_back(glm::vec4(float(o.reflectance), 0.0f, 0.0f, 0.0f));
    // The paper's characteristic points of every light x horizontal disc pair (glsl/floor/circle_patches.glsl),
    // once, in double, relative to the origin: the shader's per-fragment test is then one distance.
    std::vector<glm::vec4> pairs;
    const int flat = variant_of(c, Method::paper).flat_circles;  // the horizontal discs, first
    for (const Light& l : c.lights)
        for (int k = 0; k < flat; ++k) {
            const Object& o = c.circles[k];
            const glm::dvec3 L = l.position - origin, P = o.center - origin;
            pairs.push_back(glm::vec4(glm::vec3(ref::circle_patch_paper(L, P, o.radius)), 0.0f));
            pairs.push_back(glm::vec4(glm::vec3(ref::mirror_virtual_light(L, P, o.normal)),
                                      float(o.reflectance * l.intensity)));
        }
    // The spheres' cutoff circles, per light x sphere: past rho_c the solve is skipped.
    std::vector<glm::vec4> cutoffs;
    for (const Light& l : c.lights)
        for (const Object& o : c.spheres) {
            const double rho = sphere_cutoff > 0.0 ? cached_cutoff_radius(l, o, sphere_cutoff) : INFINITY;
            const float rho2 = std::isfinite(rho) && rho * rho < 1e38 ? float(rho * rho) : 3e38f;
            cutoffs.push_back(glm::vec4(float(o.center.x - origin.x), float(o.center.z - origin.z), rho2, 0.0f));
        }
    if (cutoffs.empty()) cutoffs.push_back(glm::vec4(0.0f));
    GLint max_block = 16384;
    glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &max_block);
    if (std::max(pairs.size(), cutoffs.size()) * sizeof(glm::vec4) > size_t(max_block))
        throw GlError("the floor shader takes at most " + std::to_string(max_block / 32) +
                      " light x disc pairs on this OpenGL (GL_MAX_UNIFORM_BLOCK_SIZE)");

    glGenBuffers(5, ubos_);
    upload(ubos_[0], lights);
    if (circles_) upload(ubos_[1], circles);
    if (spheres_) upload(ubos_[2], spheres);
    if (pairs.empty()) pairs.push_back(glm::vec4(0.0f));  // a buffer to bind, never read
    upload(ubos_[3], pairs);
    upload(ubos_[4], cutoffs);
    check_gl("scene uniform blocks");
}

SceneUniforms::~SceneUniforms() { glDeleteBuffers(5, ubos_); }

void SceneUniforms::bind_blocks(GLuint program) {
    bind_uniform_block(program, "SreflLights", 0);
    bind_uniform_block(program, "SreflCircles", 1);
    bind_uniform_block(program, "SreflSpheres", 2);
    bind_uniform_block(program, "SreflCirclePairs", 5);
    bind_uniform_block(program, "SreflSpherePairs", 6);  // 3, 4: the passes' own (SreflGrid, SreflView)
}

void SceneUniforms::bind() const {
    glBindBufferBase(GL_UNIFORM_BUFFER, 0, ubos_[0]);
    if (circles_) glBindBufferBase(GL_UNIFORM_BUFFER, 1, ubos_[1]);
    if (spheres_) glBindBufferBase(GL_UNIFORM_BUFFER, 2, ubos_[2]);
    if (circles_) glBindBufferBase(GL_UNIFORM_BUFFER, 5, ubos_[3]);
    if (spheres_) glBindBufferBase(GL_UNIFORM_BUFFER, 6, ubos_[4]);
}

}  // namespace srefl
