#include "gl/probe_pass.hpp"

#include "draw/pack_blocks.hpp"
#include "gl/gl_program.hpp"
#include "shader_interface.hpp"

#include <algorithm>
#include <string>

namespace srefl {

DrawList probe_draw_list(const Scene& scene, Method method) {
    DrawListOptions d;
    d.method = method;
    d.cull = false;
    return make_draw_list(scene, d);
}

glm::dvec3 probe_origin(const std::vector<Receiver>& receivers) {
    double x = 0.0, z = 0.0;
    for (const Receiver& r : receivers) x += r.point.x, z += r.point.z;
    const double n = double(std::max<std::size_t>(receivers.size(), 1));
    return {x / n, 0.0, z / n};
}

ProbePass::ProbePass(const Scene& scene, Method method, const std::vector<Receiver>& receivers)
    : count_(receivers.size()) {
    const DrawList drawn = probe_draw_list(scene, method);
    const glm::dvec3 origin = probe_origin(receivers);
    uniforms_ = std::make_unique<SceneUniforms>(drawn, origin);
    variant_ = variant_of(drawn, method, 1);
    program_ = link_program(compose_floor_shader(variant_, FloorStage::fullscreen_vertex, Target::gl330),
                            compose_probe_shader(variant_, Target::gl330, kProbeReceiversUnit));
    SceneUniforms::bind_blocks(program_.get());
    glUseProgram(program_.get());
    glUniform1i(glGetUniformLocation(program_.get(), "srefl_probe_receivers"), kProbeReceiversUnit);

    width_ = int(std::clamp<std::size_t>(count_, 1, kProbeRowReceivers));
    height_ = int(std::max<std::size_t>(1, (count_ + kProbeRowReceivers - 1) / kProbeRowReceivers));
    // Texel (2 x, y): F - origin, (2 x + 1, y): N; differences in double, then float.
    std::vector<float> texels(std::size_t(width_) * height_ * 8, 0.0f);
    for (std::size_t i = 0; i < count_; ++i) {
        const glm::dvec3 F = receivers[i].point - origin, N = receivers[i].normal;
        float* t = &texels[i * 8];
        t[0] = float(F.x), t[1] = float(F.y), t[2] = float(F.z), t[3] = 1.0f;
        t[4] = float(N.x), t[5] = float(N.y), t[6] = float(N.z), t[7] = 0.0f;
    }
    receivers_ = GlTexture::create();
    glActiveTexture(GL_TEXTURE0 + kProbeReceiversUnit);
    glBindTexture(GL_TEXTURE_2D, receivers_.get());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 2 * width_, height_, 0, GL_RGBA, GL_FLOAT, texels.data());

    vao_ = GlVertexArray::create();
    target_ = GlTexture::create();
    glBindTexture(GL_TEXTURE_2D, target_.get());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, width_, height_, 0, GL_RED, GL_FLOAT, nullptr);
    fbo_ = GlFramebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, target_.get(), 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw GlError("the probe's float framebuffer (GL_R32F " + std::to_string(width_) + "x" +
                      std::to_string(height_) + ") is not complete");
    check_gl("probe pass set-up");
}

std::vector<float> ProbePass::render() {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glViewport(0, 0, width_, height_);
    glUseProgram(program_.get());
    uniforms_->bind();
    glActiveTexture(GL_TEXTURE0 + kProbeReceiversUnit);
    glBindTexture(GL_TEXTURE_2D, receivers_.get());
    glBindVertexArray(vao_.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<float> all(std::size_t(width_) * height_);
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width_, height_, GL_RED, GL_FLOAT, all.data());
    check_gl("probe pass read-back");
    all.resize(count_);  // receiver i is pixel i of the row-major target
    return all;
}

}  // namespace srefl
