// `srefl bench`'s rows for the exact sphere in one fetch (issue 15 item 2, gl/sphere_tables.hpp):
// per table side n, the lit floor's time (the lights' direct irradiance plus the reflection, one
// sample a fragment) with the table against the solve and the lit floor alone, timed interleaved;
// the fill's time (what a moved light or sphere costs, once); rel-L1 of the floor command's map
// with the table against the double reference. Needs a current OpenGL context.
#pragma once
#include "bench/bench_row.hpp"
#include "bench/suite.hpp"
#include "floor_grid.hpp"

#include <functional>
#include <ostream>
#include <vector>

namespace srefl::bench {

// The table sides measured: 64 to 1024 (quick: 64 and 256).
std::vector<int> sphere_table_sides(bool quick);

// Appends the rows (variant "lit_floor", "solve", "table_N"; method exact, baseline the lit floor)
// of a sphere scene; `reference` is the double exact map on error_grid. `time` times draws
// interleaved (time_interleaved with the run's settings).
using InterleavedTimer = std::function<std::vector<FrameTime>(const std::vector<std::function<void()>>&)>;
void append_sphere_table_rows(const BenchScene& s, const FloorGrid& grid, const FloorGrid& error_grid,
                              const Image& reference, bool quick, const InterleavedTimer& time,
                              std::vector<BenchRow>& rows);

// The report's section for those rows (Markdown).
void write_sphere_table_section(std::ostream& out, const std::vector<BenchRow>& rows);

}  // namespace srefl::bench
