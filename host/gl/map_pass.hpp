// The floor map pass on the GPU (`srefl floor`): the composed floor shader drawn over a float
// framebuffer of the grid's size, read back. Needs a current OpenGL context (EglContext).
#pragma once
#include "gl/gl_object.hpp"
#include "draw/draw_list.hpp"
#include "floor_grid.hpp"
#include "gl/scene_uniforms.hpp"
#include "gl/shader_compose.hpp"
#include "gl/sphere_tables.hpp"
#include "scene.hpp"

#include <GL/gl.h>
#include <memory>
#include <vector>

namespace srefl {

struct MapPassOptions {
    int subsamples = 4;  // FloorVariant::subsamples: 4 = the floor command's pixel means, 1 = real time
    bool cull = true;    // false: every object and light compiled in and drawn
    bool direct_light = false;  // FloorVariant::direct_light (srefl bench); every light then drawn
    double sphere_cutoff = 0.0;  // the spheres' early-out, ref::sphere_cutoff_radius's epsilon; 0: none
    int sphere_steps = 0;        // FloorVariant::sphere_steps: the exact sphere's Halley steps; 0: default
    int sphere_table = 0;        // FloorVariant::sphere_table: the exact spheres tabulated at n x n; 0: solved
    // FloorVariant::filtered_edges: with subsamples 1, the flat mirrors' edges filtered over the
    // grid cell (the real-time pass's form); ignored with subsamples > 1 (the refined means).
    bool filtered_edges = false;
    // Which blockers each term is tested against (DrawListOptions::occlusion_pairs): those the
    // host decides may meet it, or every one (srefl bench's "all tests compiled in").
    OcclusionPairs occlusion_pairs = OcclusionPairs::decided;
};

// The draw list a map pass of this grid draws (what `srefl shader` prints the variant of).
DrawList map_draw_list(const Scene& scene, Method method, const FloorGrid& grid, const MapPassOptions& options = {});

class MapPass {
public:
    MapPass(const Scene& scene, Method method, const FloorGrid& grid, MapPassOptions options = {});
    MapPass(const MapPass&) = delete;
    MapPass& operator=(const MapPass&) = delete;

    void draw();     // one frame into the framebuffer
    Image read();    // the framebuffer's map
    Image render() { draw(); return read(); }
    // Fills the sphere tables again (what a moved light or sphere costs); a no-op without tables.
    void fill_sphere_tables();
    const FloorVariant& variant() const { return variant_; }

private:
    FloorGrid grid_;
    FloorVariant variant_;
    std::unique_ptr<SceneUniforms> uniforms_;  // the scene's blocks
    std::unique_ptr<SphereTables> sphere_tables_;  // null unless variant_.sphere_table
    GlProgram program_;
    GlBuffer grid_ubo_;  // SreflGrid
    GlVertexArray vao_;
    GlTexture texture_;
    GlFramebuffer fbo_;
};

}  // namespace srefl
