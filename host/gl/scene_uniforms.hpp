// The scene's uniform blocks of the composed floor shader, shared by every pass that draws it
// (the floor map, the camera view): SreflLights (binding 0, glsl/floor/reflected.glsl),
// SreflCircles (1, glsl/floor/circles.glsl), SreflSpheres (2, glsl/floor/spheres.glsl) and
// SreflCirclePairs (5, glsl/floor/circle_patches.glsl: the paper's characteristic points).
// Needs a current OpenGL context.
#pragma once
#include <GL/gl.h>
#include <glm/vec3.hpp>
#include <cstddef>

namespace srefl {

// Largest arrays a variant takes: std140 vec4 arrays in the 16 KiB every GL 3.3 guarantees.
// The scene loader refuses more (host/scene.cpp), so a valid scene always fits.
constexpr size_t kMaxObjectsPerKind = 512;
constexpr size_t kMaxLights = 1024;

struct CulledScene;  // gl/floor_pass.hpp

class SceneUniforms {
public:
    // Positions relative to `origin` (y = 0, so the floor stays y = 0), subtracted in double
    // before the cast to float: float32 then keeps the scene's detail however far from the world
    // origin it sits. Throws GlError past the arrays' limits (512 objects of a kind, 1024 lights).
    // sphere_cutoff: epsilon of ref::sphere_cutoff_radius for the spheres' per-fragment
    // early-out (SreflSpherePairs, binding 6); 0: none.
    SceneUniforms(const CulledScene& scene, glm::dvec3 origin, double sphere_cutoff = 0.0);
    ~SceneUniforms();
    SceneUniforms(const SceneUniforms&) = delete;
    SceneUniforms& operator=(const SceneUniforms&) = delete;

    // Points the program's blocks, those it has, at bindings 0, 1, 2, 5, 6 (GL 3.3 has no
    // layout(binding) in GLSL; vk450's prologue writes the same numbers).
    static void bind_blocks(GLuint program);
    // Binds the buffers to their binding points, before a draw.
    void bind() const;

private:
    GLuint ubos_[5] = {0, 0, 0, 0, 0};  // lights, circles, spheres, light x circle pairs, light x sphere pairs
    bool circles_ = false, spheres_ = false;
};

}  // namespace srefl
