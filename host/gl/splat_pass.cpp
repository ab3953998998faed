#include "gl/splat_pass.hpp"
#include "constants.hpp"

#include "gl/gl_program.hpp"
#include "compose/shader_compose.hpp"
#include "shader_interface.hpp"
#include "reference/reach.hpp"

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>

namespace srefl {
namespace {

constexpr int kLocalSize = 64;
constexpr GLuint kMaxGroups = 65535;  // the least GL_MAX_COMPUTE_WORK_GROUP_COUNT any GL 4.3 has


std::string compute_source(const char* file, bool sized_light = false) {
    // Compute shaders need GLSL 4.30; the floor's gl330 prologue is not for them.
    return compose_compute_shader(file, kLocalSize, ComputeTarget::gl430, sized_light);
}

GLuint groups_for(long long n) {
    return GLuint(std::clamp<long long>((n + kLocalSize - 1) / kLocalSize, 1, kMaxGroups));
}

// The pairs the pass draws: some light reaches the floor through the object (ref::reflection_reach,
// the one decision every path follows), with power.
bool splat_draws(const Light& light, const Object& o) {
    return o.reflectance > 0.0 && light.intensity > 0.0 && ref::reflection_reach(light, o).reflects;
}

}  // namespace

std::string splat_photon_source(bool sized_light) {
    return compute_source("splat/photons.comp.glsl", sized_light);
}

std::vector<std::string> splat_photon_sources(const Scene& scene) {
    bool point = false, sized = false;
    for (const Light& light : scene.lights)
        for (const Object& o : scene.objects)
            if (splat_draws(light, o)) (light.radius > 0.0 ? sized : point) = true;
    std::vector<std::string> out;
    if (point) out.push_back(splat_photon_source(false));
    if (sized) out.push_back(splat_photon_source(true));
    return out;
}

SplatPass::SplatPass(const Scene& scene, const FloorGrid& grid, long long photons_per_pair, std::uint32_t seed)
    : grid_(grid), photons_(photons_per_pair) {
    if (photons_per_pair < 1 || photons_per_pair > 0xFFFFFFFFll)
        throw GlError("the splat takes 1 to 2^32 - 1 photons per pair");
    resolve_program_ = link_compute_program(compute_source("splat/resolve.comp.glsl"));

    // Relative to the map's center in double before the cast to float (as MapPass does).
    const glm::dvec3 origin{(grid.x0 + grid.x1) / 2, 0.0, (grid.z0 + grid.z1) / 2};
    const double area = grid.dx() * grid.dz();
    for (const Light& light : scene.lights)
        for (size_t k = 0; k < scene.objects.size(); ++k) {
            const Object& o = scene.objects[k];
            if (!splat_draws(light, o)) continue;
            const bool sized_light = light.radius > 0.0;
            if (sized_light && !sized_program_.get())
                sized_program_ = link_compute_program(splat_photon_source(true));
            if (!sized_light && !photons_program_.get())
                photons_program_ = link_compute_program(splat_photon_source(false));
            // The cone around the object's (bounding) sphere, as ref::trace_photons: sin = r/D. A
            // light with a size: the sphere grown by its radius rho, sin = (r + rho)/D, which holds
            // every ray from the light's surface that meets the object (splat_pass.hpp).
            const glm::dvec3 V = o.center - light.position;
            const double D = glm::length(V);
            const glm::dvec3 axis = D > 0.0 ? V / D : glm::dvec3(0, -1, 0);
            const glm::dvec3 helper = std::abs(axis.x) < 0.5 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
            const glm::dvec3 e1 = glm::normalize(glm::cross(axis, helper)), e2 = glm::cross(axis, e1);
            const double reach = o.radius + (sized_light ? light.radius : 0.0);
            double one_minus_cos = 2.0;  // every direction: the light within that radius of the center
            if (D > reach) {
                const double q = reach * reach / (D * D);
                one_minus_cos = q / (1.0 + std::sqrt(1.0 - q));  // 1 - sqrt(1 - q), no cancellation
            }
            SplatPairStd140 b{};
            auto put = [](float* out, glm::vec4 v) { std::memcpy(out, &v, sizeof v); };
            auto put_u = [](unsigned* out, glm::uvec4 v) { std::memcpy(out, &v, sizeof v); };
            put(b.light, glm::vec4(glm::vec3(light.position - origin), sized_light ? float(light.radius) : 0.0f));
            put(b.object, glm::vec4(glm::vec3(o.center - origin), float(o.radius)));
            put(b.normal, glm::vec4(glm::vec3(o.normal), o.type == ObjectType::sphere ? 1.0f : 0.0f));
            put(b.axis, glm::vec4(glm::vec3(axis), float(one_minus_cos)));
            put(b.e1, glm::vec4(glm::vec3(e1), 0.0f));
            put(b.e2, glm::vec4(glm::vec3(e2), 0.0f));
            put(b.grid, glm::vec4(float(grid.x0 - origin.x), float(grid.z0 - origin.z), float(1.0 / grid.dx()),
                                  float(1.0 / grid.dz())));
            put_u(b.info, glm::uvec4(std::uint32_t(photons_per_pair), std::uint32_t(pairs_.size()), seed,
                                     std::uint32_t(grid.width)));
            put_u(b.info2, glm::uvec4(std::uint32_t(grid.height), 0u, 0u, 0u));
            SplatResolveStd140 r{};
            r.weight = float(o.reflectance * light.intensity * 2.0 * kPi * one_minus_cos /
                             (double(photons_per_pair) * area));
            r.pixels = std::uint32_t(std::int64_t(grid.width) * grid.height);
            Pair p{sized_light, GlBuffer::create(), GlBuffer::create()};
            glBindBuffer(GL_UNIFORM_BUFFER, p.ubo.get());
            glBufferData(GL_UNIFORM_BUFFER, sizeof b, &b, GL_STATIC_DRAW);
            glBindBuffer(GL_UNIFORM_BUFFER, p.resolve_ubo.get());
            glBufferData(GL_UNIFORM_BUFFER, sizeof r, &r, GL_STATIC_DRAW);
            pairs_.push_back(std::move(p));
        }

    const GLsizeiptr pixels = GLsizeiptr(grid.width) * grid.height;
    counts_ = GlBuffer::create();
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, counts_.get());
    glBufferData(GL_SHADER_STORAGE_BUFFER, pixels * sizeof(std::uint32_t), nullptr, GL_DYNAMIC_COPY);
    map_ = GlBuffer::create();
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, map_.get());
    glBufferData(GL_SHADER_STORAGE_BUFFER, pixels * sizeof(float), nullptr, GL_DYNAMIC_READ);
    check_gl("splat pass set-up");
}

void SplatPass::draw() {
    const GLuint zero = 0;
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, counts_.get());
    glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, map_.get());
    glClearBufferData(GL_SHADER_STORAGE_BUFFER, GL_R32F, GL_RED, GL_FLOAT, nullptr);  // nullptr: zeros
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBindingSplatCounts, counts_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kBindingSplatMap, map_.get());
    const long long pixels = (long long)grid_.width * grid_.height;
    for (const Pair& p : pairs_) {
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        glUseProgram(p.sized_light ? sized_program_.get() : photons_program_.get());
        glBindBufferBase(GL_UNIFORM_BUFFER, kBindingSplatPair, p.ubo.get());
        glDispatchCompute(groups_for(photons_), 1, 1);
        glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT);
        glUseProgram(resolve_program_.get());
        glBindBufferBase(GL_UNIFORM_BUFFER, kBindingSplatResolve, p.resolve_ubo.get());
        glDispatchCompute(groups_for(pixels), 1, 1);
    }
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
}

Image SplatPass::read() {
    Image image(grid_.width, grid_.height);
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, map_.get());
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(image.pixels.size() * sizeof(float)),
                       image.pixels.data());
    check_gl("splat pass read-back");
    return image;  // index j * width + i: pixel (i, j), row j covering z0 + j dz, as Image
}

}  // namespace srefl
