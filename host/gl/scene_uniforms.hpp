// The scene's uniform blocks of the composed floor shader, shared by every pass that draws it
// (the floor map, the camera view): SreflLights (binding 0, glsl/floor/reflected.glsl),
// SreflCircles (1, glsl/floor/circles.glsl), SreflSpheres (2, glsl/floor/spheres.glsl) and
// SreflCirclePairs (5, glsl/floor/circle_patches.glsl: the paper's characteristic points).
// Needs a current OpenGL context.
#pragma once
#include <GL/gl.h>
#include <glm/vec3.hpp>

namespace srefl {

struct CulledScene;  // gl/floor_pass.hpp

class SceneUniforms {
public:
    // Positions relative to `origin` (y = 0, so the floor stays y = 0), subtracted in double
    // before the cast to float: float32 then keeps the scene's detail however far from the world
    // origin it sits. Throws GlError past the arrays' limits (512 objects of a kind, 1024 lights).
    SceneUniforms(const CulledScene& scene, glm::dvec3 origin);
    ~SceneUniforms();
    SceneUniforms(const SceneUniforms&) = delete;
    SceneUniforms& operator=(const SceneUniforms&) = delete;

    // Points the program's blocks, those it has, at bindings 0, 1, 2, 5 (GL 3.3 has no
    // layout(binding) in GLSL; vk450's prologue writes the same numbers).
    static void bind_blocks(GLuint program);
    // Binds the buffers to their binding points, before a draw.
    void bind() const;

private:
    GLuint ubos_[4] = {0, 0, 0, 0};  // lights, circles, spheres, light x circle pairs
    bool circles_ = false, spheres_ = false;
};

}  // namespace srefl
