// The floor map pass on the GPU (`srefl floor`): the composed floor shader drawn over a float
// framebuffer of the grid's size, read back. Needs a current OpenGL context (EglContext).
#pragma once
#include "floor_grid.hpp"
#include "gl/scene_uniforms.hpp"
#include "gl/shader_compose.hpp"
#include "scene.hpp"

#include <GL/gl.h>
#include <memory>
#include <vector>

namespace srefl {

// The objects and lights a floor pass draws: those whose reflection can reach the floor with
// nonzero reflectance and intensity (host-side culling, issue 6). Order kept.
struct CulledScene {
    std::vector<Light> lights;
    std::vector<Object> circles, spheres;
};
// With an extent (a floor map's grid) also those whose patch misses it (ref::patch_may_touch).
CulledScene cull(const Scene& scene, Method method = Method::exact, const FloorGrid* extent = nullptr);

// Sorts the objects by kind, all of them, culling none (for measuring what culling saves).
CulledScene all_of(const Scene& scene);

// The floor shader's variant for what is drawn: every pass builds its key here, so the key and
// the uniform blocks (SceneUniforms) agree. cull and all_of put the horizontal discs first.
FloorVariant variant_of(const CulledScene& drawn, Method method, int subsamples = 4, bool direct_light = false);

struct FloorPassOptions {
    int subsamples = 4;  // FloorVariant::subsamples: 4 = the floor command's pixel means, 1 = real time
    bool cull = true;    // false: every object and light compiled in and drawn
    bool direct_light = false;  // FloorVariant::direct_light (srefl bench); every light then drawn
    double sphere_cutoff = 0.0;  // the spheres' early-out, ref::sphere_cutoff_radius's epsilon; 0: none
    int sphere_steps = 0;        // FloorVariant::sphere_steps: the exact sphere's Halley steps; 0: default
};

class FloorPass {
public:
    FloorPass(const Scene& scene, Method method, const FloorGrid& grid, FloorPassOptions options = {});
    ~FloorPass();
    FloorPass(const FloorPass&) = delete;
    FloorPass& operator=(const FloorPass&) = delete;

    void draw();     // one frame into the framebuffer
    Image read();    // the framebuffer's map
    Image render() { draw(); return read(); }
    const FloorVariant& variant() const { return variant_; }

private:
    FloorGrid grid_;
    FloorVariant variant_;
    GLuint program_ = 0, vao_ = 0, fbo_ = 0, texture_ = 0;
    std::unique_ptr<SceneUniforms> uniforms_;  // blocks 0-2
    GLuint grid_ubo_ = 0;                       // block 3, SreflGrid
};

}  // namespace srefl
