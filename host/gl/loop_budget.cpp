#include "gl/loop_budget.hpp"

#include "draw/pack_blocks.hpp"
#include "gl/gl_object.hpp"
#include "gl/gl_program.hpp"
#include "shader_interface.hpp"

#include <algorithm>

namespace srefl {

std::vector<MapRun> plan_map_runs(int lattice, int edge, int per_draw) {
    std::vector<MapRun> runs;
    const int total = lattice + edge;
    for (int s = 0; s < total; s += per_draw) {
        const int e = std::min(s + per_draw, total);
        runs.push_back({std::min(s, lattice), std::min(e, lattice), std::clamp(s - lattice, 0, edge),
                        std::clamp(e - lattice, 0, edge)});
    }
    return runs;
}

int samples_per_draw(int passes) {
    // A run's own loops: the lattice's and the edge's exits (2) and the witness's 3 passes.
    constexpr int kRunOverhead = 8;
    const int per_sample = passes + 1;
    const int half = (kLoopCap / 2 - kRunOverhead) / per_sample;
    if (half > 0) return half;
    return per_sample + kRunOverhead < kLoopCap ? 1 : 0;
}

void set_map_run(GLuint chunk_program, const MapRun& run, bool last, int census_trips) {
    glUniform4i(glGetUniformLocation(chunk_program, "srefl_map_runs"), run.lattice_begin, run.lattice_end,
                run.edge_begin, run.edge_end);
    glUniform1i(glGetUniformLocation(chunk_program, "srefl_map_last"), last ? 1 : 0);
    glUniform1i(glGetUniformLocation(chunk_program, "srefl_map_two"), 2);
    glUniform1i(glGetUniformLocation(chunk_program, "srefl_map_census"), census_trips);
    glUniform1i(glGetUniformLocation(chunk_program, "srefl_map_state"), kUnitMapState);
    glUniform1i(glGetUniformLocation(chunk_program, "srefl_map_which"), kUnitMapState + 1);
}

std::optional<int> measure_loop_passes(GLuint chunk_program, const FloorGrid& grid, glm::dvec3 origin) {
    constexpr int kWidth = 16, kHeight = 8, kTrips = 2 * kLoopCap;
    FloorGrid census = grid;
    census.width = kWidth;
    census.height = kHeight;
    const PackedBlock block = pack_grid_block(census, origin);
    const GlBuffer grid_ubo = GlBuffer::create();
    glBindBuffer(GL_UNIFORM_BUFFER, grid_ubo.get());
    glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(block.bytes.size()), block.bytes.data(), GL_STATIC_DRAW);
    glBindBufferBase(GL_UNIFORM_BUFFER, kBindingGrid, grid_ubo.get());

    const GlTexture target = make_float_texture(GL_RGBA32F, kWidth, kHeight);
    const GlFramebuffer fbo = make_float_framebuffer(target, "the loop census's target (GL_RGBA32F)");
    glViewport(0, 0, kWidth, kHeight);
    const GlVertexArray vao = GlVertexArray::create();  // core GL draws nothing without one
    glBindVertexArray(vao.get());
    glUseProgram(chunk_program);
    set_map_run(chunk_program, MapRun{0, 1, 0, 0}, false, kTrips);  // one lattice sample a point
    glDrawArrays(GL_TRIANGLES, 0, 3);
    std::vector<float> texels(size_t(4 * kWidth * kHeight));
    glReadPixels(0, 0, kWidth, kHeight, GL_RGBA, GL_FLOAT, texels.data());
    check_gl("loop census");
    float fewest = float(kTrips);
    for (size_t i = 0; i < texels.size(); i += 4) fewest = std::min(fewest, texels[i]);
    if (fewest >= float(kTrips)) return std::nullopt;  // every trip ran: no cap
    // What the sample spent (with its run's loops) is what the counting loop did not get; with 1
    // left (a loop's first pass always runs) it spent it all.
    return fewest <= 1.0f ? kLoopCap : kLoopCap - int(fewest);
}

std::string loop_budget_message(const std::string& what) {
    return "objects: " + what + ", and this OpenGL driver (Mesa's llvmpipe) ends a fragment's loops after " +
           std::to_string(kLoopCap) + " in all: fewer lights x objects, or \"occlusion\": false";
}

}  // namespace srefl
