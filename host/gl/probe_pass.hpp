// The probe pass on the GPU (`srefl probe`): E at receivers of any orientation, one fragment per
// receiver into an R32F target (glsl/floor/probe.frag.glsl), their points and normals from an
// RGBA32F texture. One evaluation a receiver, no sub-sampling. Needs a current OpenGL context.
#pragma once
#include "draw/draw_list.hpp"
#include "gl/scene_uniforms.hpp"
#include "gl/shader_compose.hpp"
#include "receiver.hpp"
#include "scene.hpp"

#include "gl/gl_object.hpp"

#include <GL/gl.h>
#include <memory>
#include <vector>

namespace srefl {

// The texture unit of the receivers' texture (SREFL_HOST_UNIT_PROBE_RECEIVERS).
constexpr int kProbeReceiversUnit = 0;
// Receivers per row of the target (the receivers' texture is twice as wide): 2 x 2048 texels
// is within the 4096 every GL 3.3 guarantees (GL_MAX_TEXTURE_SIZE >= 1024 in 3.3; 4.5: 16384),
// and kMaxReceivers (1e6) fills 489 rows.
constexpr int kProbeRowReceivers = 2048;

// What the probe pass draws: every light and object (nothing culled: the floor's reach says
// nothing of a wall's or a ceiling's receivers).
DrawList probe_draw_list(const Scene& scene, Method method);

// The origin the receivers and the scene are taken relative to (y = 0, as the map pass's): the
// receivers' mean x and z, so float32 keeps their detail wherever they sit.
glm::dvec3 probe_origin(const std::vector<Receiver>& receivers);

class ProbePass {
public:
    ProbePass(const Scene& scene, Method method, const std::vector<Receiver>& receivers);
    ProbePass(const ProbePass&) = delete;
    ProbePass& operator=(const ProbePass&) = delete;

    std::vector<float> render();  // one draw, read back: E per receiver, in the receivers' order
    const FloorVariant& variant() const { return variant_; }

private:
    std::size_t count_ = 0;
    int width_ = 1, height_ = 1;  // the target's size in receivers
    FloorVariant variant_;
    GlProgram program_;
    GlVertexArray vao_;
    GlFramebuffer fbo_;
    GlTexture target_, receivers_;
    std::unique_ptr<SceneUniforms> uniforms_;
};

}  // namespace srefl
