// A driver's cap on the loop iterations of one fragment, and how the map pass keeps under it.
//
// Mesa's llvmpipe gives each fragment shader invocation one loop counter of 65535, decremented at
// the end of every pass of every loop, nested or one after another (a loop of t trips spends
// t + 1); at 0 every loop exits, silently (tests/gl/test_driver_loop_limit.cpp measures it). The
// map pass's pixel means evaluate every light x object term at 25 lattice points and, at an edge,
// 1024 more, each with its occlusion loops: a few terms with occlusion spend more than 65535, and
// the map lost light without a word. So where the driver has a cap, MapPass measures what one
// evaluation spends (the census, glsl/floor/loop_census.frag.glsl), draws the samples in runs
// that fit (glsl/floor/map_chunk.frag.glsl, the same sums in the same order), and checks that no
// run ran out. A GPU without a cap keeps the single draw of glsl/floor/map.frag.glsl.
#pragma once
#include "floor_grid.hpp"
#include <GL/gl.h>

#include <glm/vec3.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace srefl {

// llvmpipe's cap (gallivm's LP_MAX_TGSI_LOOP_ITERATIONS).
constexpr int kLoopCap = 65535;

// A scene whose single evaluation of its terms already spends the driver's whole cap: no split
// of the samples can draw it (srefl exits 2 with this message, before writing anything).
struct LoopBudgetError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// One draw's samples: lattice samples [lattice_begin, lattice_end) of the (k + 1)^2 lattice and
// edge samples [edge_begin, edge_end) of the m^2 edge grid, each in map.frag.glsl's order.
struct MapRun {
    int lattice_begin, lattice_end, edge_begin, edge_end;
};

// The runs that draw `lattice` then `edge` samples, at most `per_draw` in a draw.
std::vector<MapRun> plan_map_runs(int lattice, int edge, int per_draw);

// How many samples a draw may take when one evaluation spends `passes` of the cap: half the cap
// (a SIMD group whose lanes part ways more than the census's did spends more) over each sample's
// passes and its loop's own; 0 when not even one fits the cap.
int samples_per_draw(int passes);

// The census: the most loop passes one sample of the map's chunk program (FloorStage::
// map_chunk_fragment, its blocks bound) spends on this driver, over a 16 x 8 grid of points spread
// over `grid`'s extent; nullopt where the driver has no cap. Needs a current context.
std::optional<int> measure_loop_passes(GLuint chunk_program, const FloorGrid& grid, glm::dvec3 origin);

// Sets the chunk program's uniforms for one run (srefl_map_runs, srefl_map_last, srefl_map_two,
// srefl_map_census, the state's unit); the program in use.
void set_map_run(GLuint chunk_program, const MapRun& run, bool last, int census_trips = 0);

// The refusal's text, every pass's: `what` (in words: what ran out, or what one evaluation
// spends) against the cap.
std::string loop_budget_message(const std::string& what);

}  // namespace srefl
