#include "gl/map_pass.hpp"

#include "gl/gl_program.hpp"
#include "gl/loop_budget.hpp"
#include "reference/floor_map.hpp"
#include "shader_interface.hpp"
#include "gl/scene_uniforms.hpp"
#include "draw/footprint_terms.hpp"
#include "draw/pack_blocks.hpp"

#include <glm/vec4.hpp>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

namespace srefl {

DrawList map_draw_list(const Scene& scene, Method method, const FloorGrid& grid, const MapPassOptions& options) {
    DrawListOptions d;
    d.method = method;
    d.cull = options.cull;
    d.extent = &grid;
    d.every_light = options.direct_light;  // every light shines on the floor directly
    d.occlusion_pairs = options.occlusion_pairs;
    return make_draw_list(scene, d);
}

MapPass::MapPass(const Scene& scene, Method method, const FloorGrid& grid, MapPassOptions options)
    : grid_(grid) {
    DrawList drawn = map_draw_list(scene, method, grid, options);
    // Everything relative to the map's center (SceneUniforms says why).
    const glm::dvec3 origin{(grid.x0 + grid.x1) / 2, 0.0, (grid.z0 + grid.z1) / 2};
    const auto variant_for = [&](const DrawList& d) {
        FloorVariant v = variant_of(d, method, options.subsamples, options.direct_light, options.sphere_steps);
        if (method == Method::exact && !d.spheres.empty()) v.sphere_table = options.sphere_table;
        v.filtered_edges = options.filtered_edges && options.subsamples <= 1;
        return v;
    };
    // Footprints add each bounded term alone, where footprints_apply; else the full-map pass.
    if (options.footprints && footprints_apply(variant_for(drawn))) drawn = setup_footprints(drawn, method, origin, options);
    uniforms_ = std::make_unique<SceneUniforms>(drawn, origin, options.sphere_cutoff);
    variant_ = variant_for(drawn);
    const auto link = [&](FloorStage stage) { return programs_.get(variant_, FloorStage::fullscreen_vertex, stage); };
    // The pixel means first as runs (loop_budget.hpp): where the census finds no cap on the
    // driver's loops, map.frag.glsl's single draw instead.
    std::optional<int> passes;
    if (variant_.subsamples > 1 && options.loop_runs) {
        program_ = link(FloorStage::map_chunk_fragment);
        uniforms_->bind();
        passes = measure_loop_passes(program_, grid, origin);
        if (passes) {
            per_draw_ = srefl::samples_per_draw(*passes);
            if (per_draw_ == 0)
                throw LoopBudgetError(loop_budget_message(
                    "one evaluation of this scene's light x object terms (with their occlusion tests) takes " +
                    std::string(*passes >= kLoopCap ? "at least " : "") + std::to_string(*passes) + " loop passes"));
        } else {
            program_ = link(FloorStage::map_fragment);
        }
    } else {
        program_ = link(FloorStage::map_fragment);
    }
    if (variant_.sphere_table > 0) {
        sphere_tables_ = std::make_unique<SphereTables>(variant_);
        sphere_tables_->fill(*uniforms_);
    }

    const PackedBlock grid_block = pack_grid_block(grid, origin);
    grid_ubo_ = GlBuffer::create();
    glBindBuffer(GL_UNIFORM_BUFFER, grid_ubo_.get());
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(grid_block.bytes.size()), grid_block.bytes.data(), GL_STATIC_DRAW);

    vao_ = GlVertexArray::create();
    const std::string size = std::to_string(grid.width) + "x" + std::to_string(grid.height);
    texture_ = make_float_texture(GL_R32F, grid.width, grid.height);
    fbo_ = make_float_framebuffer(texture_, "the float framebuffer (GL_R32F " + size + ")");
    if (per_draw_ > 0) {
        for (RunState& r : run_states_) {
            r.state = make_float_texture(GL_RGBA32F, grid.width, grid.height);
            r.which = make_float_texture(GL_RG32F, grid.width, grid.height);
            r.fbo = make_float_framebuffer(r.state, "the map's run state (GL_RGBA32F " + size + ")");
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT1, GL_TEXTURE_2D, r.which.get(), 0);
            const GLenum buffers[2] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
            glDrawBuffers(2, buffers);
            if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
                throw GlError("the map's run state (GL_RGBA32F + GL_RG32F) is not complete");
        }
    }
    check_gl("map pass set-up");
}

namespace {

// Clip from origin-relative floor points (x, 0, z) of the grid: x to the framebuffer's columns,
// z to its rows (row y covers the map's row j = y, map.frag.glsl).
glm::dmat4 map_clip_matrix(const FloorGrid& grid, const glm::dvec3& origin) {
    glm::dmat4 m(0.0);
    m[0][0] = 2.0 / (grid.x1 - grid.x0);
    m[2][1] = 2.0 / (grid.z1 - grid.z0);
    m[3][0] = -2.0 * (grid.x0 - origin.x) / (grid.x1 - grid.x0) - 1.0;
    m[3][1] = -2.0 * (grid.z0 - origin.z) / (grid.z1 - grid.z0) - 1.0;
    m[3][3] = 1.0;
    return m;
}

}  // namespace

DrawList MapPass::setup_footprints(const DrawList& drawn, Method method, const glm::dvec3& origin,
                                   const MapPassOptions& options) {
    const double margin = options.footprint_margin_pixels * std::max(grid_.dx(), grid_.dz());
    const FootprintSplit split = split_footprints(drawn, method, [margin](const std::vector<glm::dvec2>&) { return margin; });
    const glm::dmat4 clip = map_clip_matrix(grid_, origin);
    double area = 0.0;
    for (const FootprintTerm& t : split.terms) {
        const FloorVariant alone = variant_of(t.drawn, method, 1, false, options.sphere_steps);
        FootprintDraw d{programs_.get(alone, FloorStage::footprint_vertex, FloorStage::map_fragment),
                        std::make_unique<SceneUniforms>(t.drawn, origin, options.sphere_cutoff), GlBuffer::create(),
                        int(t.corners.size())};
        const PackedBlock block = pack_footprint_block(t.corners, clip, origin);
        glBindBuffer(GL_UNIFORM_BUFFER, d.block.get());
        glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(block.bytes.size()), block.bytes.data(), GL_STATIC_DRAW);
        footprints_.push_back(std::move(d));
        area += clipped_area(t.corners, grid_.x0, grid_.z0, grid_.x1, grid_.z1);
    }
    footprint_share_ = area / ((grid_.x1 - grid_.x0) * (grid_.z1 - grid_.z0));
    return split.full_floor;
}

void MapPass::draw_footprints() {
    // Each bounded object added over its footprint; alpha stays 1. (Shading each pixel once, a
    // stencil marking what a footprint drew and the footprint drawing the full floor's terms too,
    // measured slower on llvmpipe: footprint ratio 1.40x at 1 % of the floor, against 0.87x-1.13x
    // so, on the same loaded machine; a GPU's early stencil test may favour it.)
    glEnable(GL_BLEND);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);
    for (const FootprintDraw& d : footprints_) {
        glUseProgram(d.program);
        d.uniforms->bind();
        glBindBufferBase(GL_UNIFORM_BUFFER, kBindingFootprint, d.block.get());
        glDrawArrays(GL_TRIANGLE_FAN, 0, d.corners);
    }
    glDisable(GL_BLEND);
}

void MapPass::draw() {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glViewport(0, 0, grid_.width, grid_.height);
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingGrid, grid_ubo_.get());
    if (sphere_tables_) sphere_tables_->bind();
    glBindVertexArray(vao_.get());
    glUseProgram(program_);
    uniforms_->bind();
    if (per_draw_ > 0) {
        draw_runs();
    } else {
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    if (!footprints_.empty()) draw_footprints();
}

void MapPass::draw_runs() {
    // The lattice's min and max start where map.frag.glsl's do; the sums at 0.
    const int k = variant_.subsamples, m = ref::kEdgeSubsamples;
    const std::vector<MapRun> runs = plan_map_runs((k + 1) * (k + 1), m * m, per_draw_);
    const GLfloat start[4] = {0.0f, 1e30f, -1e30f, 0.0f}, which[4] = {1e30f, -1e30f, 0.0f, 0.0f};
    glBindFramebuffer(GL_FRAMEBUFFER, run_states_[0].fbo.get());
    glClearBufferfv(GL_COLOR, 0, start);
    glClearBufferfv(GL_COLOR, 1, which);
    const auto bind_state = [](const RunState* r) {
        glActiveTexture(GL_TEXTURE0 + kUnitMapState);
        glBindTexture(GL_TEXTURE_2D, r ? r->state.get() : 0);
        glActiveTexture(GL_TEXTURE0 + kUnitMapState + 1);
        glBindTexture(GL_TEXTURE_2D, r ? r->which.get() : 0);
        glActiveTexture(GL_TEXTURE0);
    };
    for (size_t i = 0; i < runs.size(); ++i) {
        const bool last = i + 1 == runs.size();  // into the map itself, whose one target takes E
        glBindFramebuffer(GL_FRAMEBUFFER, last ? fbo_.get() : run_states_[(i + 1) % 2].fbo.get());
        bind_state(&run_states_[i % 2]);
        set_map_run(program_, runs[i], last);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    bind_state(nullptr);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
}

void MapPass::fill_sphere_tables() {
    if (sphere_tables_) sphere_tables_->fill(*uniforms_);
}

Image MapPass::read() {
    Image image(grid_.width, grid_.height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, grid_.width, grid_.height, GL_RED, GL_FLOAT, image.pixels.data());
    check_gl("map pass read-back");
    // A run that ran out of the driver's loop budget wrote -1 (map_chunk.frag.glsl): the census
    // missed a costlier path. Shorter runs, down to one sample a draw, before giving up.
    if (per_draw_ > 0 && *std::min_element(image.pixels.begin(), image.pixels.end()) < 0.0f) {
        if (per_draw_ == 1)
            throw LoopBudgetError(loop_budget_message("a single sample of this scene's terms ran out of loop passes"));
        per_draw_ = std::max(1, per_draw_ / 2);
        draw();
        return read();
    }
    return image;  // framebuffer row y is the map's row j = y (map.frag.glsl)
}

}  // namespace srefl
