// The floor map pass on the GPU (`srefl floor`): the composed floor shader drawn over a float
// framebuffer of the grid's size, read back. Needs a current OpenGL context (EglContext).
#pragma once
#include "gl/gl_object.hpp"
#include "gl/program_cache.hpp"
#include "draw/draw_list.hpp"
#include "floor_grid.hpp"
#include "gl/scene_uniforms.hpp"
#include "compose/shader_compose.hpp"
#include "gl/sphere_tables.hpp"
#include "scene.hpp"

#include <GL/gl.h>
#include <glm/vec3.hpp>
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
    // Draw each bounded object's terms over its footprint only (issue 15, draw/footprint_terms.hpp),
    // added by blending after the full-map pass of the rest (the direct light, unbounded terms).
    // The real-time pass only (subsamples 1): the floor command's edge refinement looks at every
    // term of a pixel at once, so it keeps the full pass.
    bool footprints = false;
    // The footprints' margin beyond the lit region, in pixels (the map's larger pixel side each).
    double footprint_margin_pixels = 1.0;
    // Where the driver caps a fragment's loops, draw the pixel means in runs that fit
    // (loop_budget.hpp); false: map.frag.glsl's single draw whatever the cap (the test that the
    // runs equal it where it fits).
    bool loop_runs = true;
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
    // The full-map pass's variant (with footprints: the terms left to the full map).
    const FloorVariant& variant() const { return variant_; }
    // The terms drawn over their footprints, and the share of the map's pixels they cover
    // together (each footprint's area clipped to the map, summed, over the map's).
    int footprint_terms() const { return int(footprints_.size()); }
    // Where the driver caps a fragment's loops, the samples each of the pixel means' draws takes
    // (loop_budget.hpp); 0 where the means are one draw.
    int samples_per_draw() const { return per_draw_; }
    double footprint_share() const { return footprint_share_; }

private:
    // One bounded object over its footprint (FootprintTerm): its program (of programs_)
    // and blocks, the object alone, every light.
    struct FootprintDraw {
        GLuint program;
        std::unique_ptr<SceneUniforms> uniforms;
        GlBuffer block;  // SreflFootprint
        int corners;
    };
    // Compiles and uploads the footprint terms; returns what the full-map pass keeps.
    DrawList setup_footprints(const DrawList& drawn, Method method, const glm::dvec3& origin, const MapPassOptions& options);
    void draw_footprints();

    FloorGrid grid_;
    FloorVariant variant_;
    std::unique_ptr<SceneUniforms> uniforms_;  // the scene's blocks
    std::unique_ptr<SphereTables> sphere_tables_;  // null unless variant_.sphere_table
    ProgramCache programs_;
    GLuint program_ = 0;  // of programs_: the map's, map_fragment or map_chunk_fragment
    GlBuffer grid_ubo_;  // SreflGrid
    GlVertexArray vao_;
    GlTexture texture_;
    GlFramebuffer fbo_;
    // Where the driver caps a fragment's loops (loop_budget.hpp): the samples a run draws (0: the
    // single draw of map.frag.glsl), and the two states the runs pass between them.
    int per_draw_ = 0;
    struct RunState {
        GlTexture state, which;  // map_chunk.frag.glsl's two outputs
        GlFramebuffer fbo;
    };
    RunState run_states_[2];
    void draw_runs();
    std::vector<FootprintDraw> footprints_;
    double footprint_share_ = 0.0;
};

}  // namespace srefl
