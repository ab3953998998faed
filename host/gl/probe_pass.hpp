// The probe pass on the GPU (`srefl probe`): E at receivers of any orientation, one fragment per
// receiver into an R32F target (glsl/floor/probe.frag.glsl), their points and normals from an
// RGBA32F texture. One evaluation a receiver, no sub-sampling. Needs a current OpenGL context.
#pragma once
#include "draw/draw_list.hpp"
#include "gl/scene_uniforms.hpp"
#include "compose/shader_compose.hpp"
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

// The origins the receivers and the scene are taken relative to (y = 0, as the map pass's): the
// x, z of the scene's lights and objects rounded to a power of two on the objects' scale, each
// once. A receiver takes the one nearest to it
// (probe_origin), a choice of its own and the scene's only: its value does not depend on the
// other receivers (a far one does not move the origin of the near ones), and float32 keeps the
// detail between the receiver and the scene near it wherever they sit.
std::vector<glm::dvec3> probe_origins(const Scene& scene);
glm::dvec3 probe_origin(const std::vector<glm::dvec3>& origins, glm::dvec3 point);

class ProbePass {
public:
    ProbePass(const Scene& scene, Method method, const std::vector<Receiver>& receivers);
    ProbePass(const ProbePass&) = delete;
    ProbePass& operator=(const ProbePass&) = delete;

    // One draw per origin that some receiver takes, read back: E per receiver, in their order.
    std::vector<float> render();
    const FloorVariant& variant() const { return variant_; }

private:
    struct Group {  // the receivers that take one origin
        glm::dvec3 origin;
        std::vector<std::size_t> members;  // indices into receivers_
    };
    std::vector<float> render(const Group& group);

    std::vector<Receiver> receivers_;
    DrawList drawn_;
    std::vector<Group> groups_;
    FloorVariant variant_;
    GlProgram program_;
    GlVertexArray vao_;
};

}  // namespace srefl
