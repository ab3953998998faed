// The scene's uniform blocks of the composed floor shader on GL, shared by every pass that draws
// it (the map pass, the camera view): the bytes of draw/pack_blocks.hpp in one buffer a block,
// bound at the bindings of shader_interface.hpp. Needs a current OpenGL context.
#pragma once
#include "gl/gl_object.hpp"
#include "draw/draw_list.hpp"

#include <GL/gl.h>
#include <glm/vec3.hpp>
#include <vector>

namespace srefl {

class SceneUniforms {
public:
    // The blocks of pack_floor_blocks(drawn, origin, sphere_cutoff), uploaded. Throws GlError past
    // the arrays' limits (512 objects of a kind, 1024 lights) or GL_MAX_UNIFORM_BLOCK_SIZE.
    SceneUniforms(const DrawList& drawn, glm::dvec3 origin, double sphere_cutoff = 0.0);
    SceneUniforms(const SceneUniforms&) = delete;
    SceneUniforms& operator=(const SceneUniforms&) = delete;

    // Points the program's blocks, those it has, at their bindings (GL 3.3 has no
    // layout(binding) in GLSL; vk450's prologue writes the same numbers).
    static void bind_blocks(GLuint program);
    // Binds the buffers to their binding points, before a draw.
    void bind() const;

private:
    struct Buffer {
        int binding;
        GlBuffer ubo;
    };
    std::vector<Buffer> buffers_;
};

}  // namespace srefl
