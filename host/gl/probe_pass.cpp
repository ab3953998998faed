#include "gl/probe_pass.hpp"

#include "draw/pack_blocks.hpp"
#include "gl/gl_program.hpp"
#include "gl/loop_budget.hpp"
#include "shader_interface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace srefl {

DrawList probe_draw_list(const Scene& scene, Method method) {
    DrawListOptions d;
    d.method = method;
    d.cull = false;
    return make_draw_list(scene, d);
}

std::vector<glm::dvec3> probe_origins(const Scene& scene) {
    // Rounded to multiples of a power of two Q of 4 to 8 times the largest object (its radius, a
    // cylinder's half height too), so that a compact scene has one origin (one draw) and
    // coordinates that float32 holds exactly (0.5, 1.25) stay exact relative to it.
    double size = 0.0;
    for (const Object& o : scene.objects)
        size = std::max({size, o.radius, o.type == ObjectType::cylinder ? 0.5 * o.height : 0.0});
    const double Q = std::ldexp(1.0, std::ilogb(size > 0.0 ? size : 1.0) + 3);
    std::vector<glm::dvec3> origins;
    const auto add = [&](glm::dvec3 p) { origins.push_back({Q * std::round(p.x / Q), 0.0, Q * std::round(p.z / Q)}); };
    for (const Light& l : scene.lights) add(l.position);
    for (const Object& o : scene.objects) add(o.center);
    const auto less = [](const glm::dvec3& a, const glm::dvec3& b) { return a.x < b.x || (a.x == b.x && a.z < b.z); };
    std::sort(origins.begin(), origins.end(), less);
    origins.erase(std::unique(origins.begin(), origins.end()), origins.end());
    return origins;
}

glm::dvec3 probe_origin(const std::vector<glm::dvec3>& origins, glm::dvec3 point) {
    glm::dvec3 best = origins.front();
    double best_d = INFINITY;
    for (const glm::dvec3& o : origins) {
        const double dx = point.x - o.x, dz = point.z - o.z, d = dx * dx + dz * dz;
        if (d < best_d) best_d = d, best = o;
    }
    return best;
}

ProbePass::ProbePass(const Scene& scene, Method method, const std::vector<Receiver>& receivers)
    : receivers_(receivers), drawn_(probe_draw_list(scene, method)) {
    const std::vector<glm::dvec3> origins = probe_origins(scene);
    std::vector<std::size_t> group_of(origins.size(), SIZE_MAX);
    for (std::size_t i = 0; i < receivers_.size(); ++i) {
        const glm::dvec3 o = probe_origin(origins, receivers_[i].point);
        const std::size_t k = std::size_t(std::find(origins.begin(), origins.end(), o) - origins.begin());
        if (group_of[k] == SIZE_MAX) group_of[k] = groups_.size(), groups_.push_back({o, {}});
        groups_[group_of[k]].members.push_back(i);
    }
    variant_ = variant_of(drawn_, method, 1);
    program_ = link_program(compose_floor_shader(variant_, FloorStage::fullscreen_vertex, Target::gl330),
                            compose_probe_shader(variant_, Target::gl330, kProbeReceiversUnit));
    SceneUniforms::bind_blocks(program_.get());
    glUseProgram(program_.get());
    glUniform1i(glGetUniformLocation(program_.get(), "srefl_probe_receivers"), kProbeReceiversUnit);
    vao_ = GlVertexArray::create();
    check_gl("probe pass set-up");
}

std::vector<float> ProbePass::render() {
    std::vector<float> E(receivers_.size(), 0.0f);
    for (const Group& g : groups_) {
        const std::vector<float> e = render(g);
        for (std::size_t k = 0; k < g.members.size(); ++k) E[g.members[k]] = e[k];
    }
    return E;
}

std::vector<float> ProbePass::render(const Group& group) {
    const std::size_t count = group.members.size();
    const SceneUniforms uniforms(drawn_, group.origin);
    const int width = int(std::clamp<std::size_t>(count, 1, kProbeRowReceivers));
    const int height = int(std::max<std::size_t>(1, (count + kProbeRowReceivers - 1) / kProbeRowReceivers));
    // Texel (2 x, y): F - origin, (2 x + 1, y): N; differences in double, then float.
    std::vector<float> texels(std::size_t(width) * height * 8, 0.0f);
    for (std::size_t i = 0; i < count; ++i) {
        const Receiver& r = receivers_[group.members[i]];
        const glm::dvec3 F = r.point - group.origin, N = r.normal;
        float* t = &texels[i * 8];
        t[0] = float(F.x), t[1] = float(F.y), t[2] = float(F.z), t[3] = 1.0f;
        t[4] = float(N.x), t[5] = float(N.y), t[6] = float(N.z), t[7] = 2.0f;  // the witness's trips (probe.frag.glsl)
    }
    const GlTexture receivers = GlTexture::create();
    glActiveTexture(GL_TEXTURE0 + kProbeReceiversUnit);
    glBindTexture(GL_TEXTURE_2D, receivers.get());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 2 * width, height, 0, GL_RGBA, GL_FLOAT, texels.data());

    const GlTexture target = make_float_texture(GL_R32F, width, height);
    const GlFramebuffer fbo = make_float_framebuffer(
        target, "the probe's float framebuffer (GL_R32F " + std::to_string(width) + "x" + std::to_string(height) + ")");
    glViewport(0, 0, width, height);
    glUseProgram(program_.get());
    uniforms.bind();
    glActiveTexture(GL_TEXTURE0 + kProbeReceiversUnit);
    glBindTexture(GL_TEXTURE_2D, receivers.get());
    glBindVertexArray(vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<float> all(std::size_t(width) * height);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_RED, GL_FLOAT, all.data());
    check_gl("probe pass read-back");
    all.resize(count);  // member i is pixel i of the row-major target
    for (float e : all)
        if (e < 0.0f)
            throw LoopBudgetError(loop_budget_message("a receiver's terms ran out of loop passes"));
    return all;
}

}  // namespace srefl
