// `srefl bench` (issues 4 and 6): every scene of the suite with every method, timed at the
// real-time size and compared with the double-precision reference, plus the composition and
// culling scenes. Needs a current OpenGL 4.3+ context. Progress goes to stderr.
#pragma once
#include "bench/aco_suite.hpp"
#include "bench/bench_row.hpp"
#include "bench/cost_suite.hpp"
#include "bench/equal_error.hpp"
#include "bench/footprint_rows.hpp"
#include "bench/view_edge_rows.hpp"

#include <vector>

namespace srefl::bench {

struct BenchOptions {
    bool quick = false;               // CI: two scenes, N <= 1e5, 1 and 4 objects
    int width = 1920, height = 1080;  // the timed pass
};

// The error grid: the same floor rectangle at 1/kErrorScale of the timed size per side (the
// double reference of the exact sphere costs ~1 us a sample: 1080p would take minutes).
constexpr int kErrorScale = 5;

struct BenchResult {
    std::vector<BenchRow> rows;
    std::vector<EqualError> equal;
    std::vector<FootprintRow> footprints;  // the bounded-draw rows (footprint_rows.hpp)
    std::vector<ViewEdgeRow> view_edges;   // the filtered edges in grazing views (view_edge_rows.hpp)
    double seconds = 0.0;  // the whole run
    // The device-independent cost table (cost_suite.hpp); empty with costs_missing saying why
    // (glslangValidator or spirv-opt not installed, or failed).
    std::vector<CostRow> costs;
    std::string costs_missing;
    // ACO's statistics (aco_suite.hpp); empty with aco.why_not saying why (RADV not installed).
    AcoTable aco;
};

BenchResult run_bench(const BenchOptions& options);

}  // namespace srefl::bench
