// The bench's GPU cost from a real GPU compiler (issue 25): every shader of the cost table
// (cost_suite.hpp), the real-time floor that `render` and `view` compile by default for each
// accuracy scene, and (full runs) each distinct shader the bench times, compiled by RADV's ACO
// for the families of aco_families() (vk/aco_stats.hpp), beside a PBR floor (pbr_floor.frag.glsl:
// the floor an app draws anyway) whose inverse throughput every row is given a fraction of.
// Compiler's static estimates, not measured times.
#pragma once
#include "bench/bench_row.hpp"
#include "vk/aco_stats.hpp"

#include <string>
#include <vector>

namespace srefl::bench {

struct AcoShader {
    std::string name;  // report and CSV key, e.g. "sphere_exact", "view_default.sphere_fig4"
    std::string what;  // one line for the report
    std::string vertex, fragment;  // Vulkan GLSL 450
    bool term = false;  // a cost case: its term is its inverse throughput less the empty floor's
};

struct AcoRow {
    std::string name, what;
    bool term = false;
    std::vector<vk::AcoStats> stats;  // by aco_families()
};

// A term that branches, its two paths weighted by the share of waves that take each (aco_paths.hpp).
struct PathCase {
    std::string name;               // the cost case, e.g. "disc_filtered"
    std::string cheap, costly;      // the paths' names: "skip"/"solve", "fast"/"rim"
    std::string scene;              // the bench scene (accuracy_suite) whose map weighs them
    std::string what;               // one line: the branch
    double pixels = 0.0;            // share of the map's fragments on the costly side
    double waves_64 = 0.0;          // share of its 8 x 8 waves with any fragment there
    double waves_32 = 0.0;          // of its 8 x 4 waves
    double share(int wave) const { return wave == 32 ? waves_32 : waves_64; }
};

// The view of one of the paper's scenes, weighed per wave (aco_paths.hpp): the footprint's strip
// loop runs the trips of the wave's longest footprint, the disc's rim code where any fragment of
// the wave is near the rim.
struct ViewPath {
    std::string scene;
    bool strips = false;         // the variant splits footprints (a loop of K trips a fragment)
    bool disc = false;           // its term is a disc behind the bound test
    double mean_trips_64 = 1.0;  // the mean over the view's 8 x 8 waves (with a floor fragment) of their largest K
    double mean_trips_32 = 1.0;  // over 8 x 4 waves
    double rim_64 = 0.0;         // the share of those waves with a fragment near the disc's rim
    double rim_32 = 0.0;
    double floor_share = 0.0;    // the share of the view's pixels on the floor
};

struct AcoTable {
    std::string why_not;       // "" when measured; then rows[0] is the PBR floor, rows[1] the empty floor
    std::vector<AcoRow> rows;
    std::vector<PathCase> paths;  // the cases whose forced paths are in rows (aco_paths.hpp)
    std::vector<ViewPath> views;  // the paper's views whose forced paths are in rows
    std::string path_weighted;    // the report's path-weighted figures (aco_paths.hpp), "" without them
    // The row's inverse throughput on family f over the PBR floor's; its term's (less the empty
    // floor's) where the row is a term. 0 where either is missing.
    double fraction(const AcoRow& r, std::size_t f) const;
    double term_fraction(const AcoRow& r, std::size_t f) const;
};

// The paper's four scenes' names (accuracy_suite): the views whose whole term the targets weigh.
const std::vector<std::string>& paper_scenes();

// The PBR floor first, then the empty floor and the cost table's cases (quick: those the targets
// read), the branching cases' forced paths (aco_paths.hpp), the real-time defaults (view_default.*;
// the paper's four scenes also with no object, view_empty.*), then the timed rows' shaders (not
// in quick runs).
std::vector<AcoShader> aco_shaders(bool quick, const std::vector<BenchRow>& timed);

// Each shader on each family, one stderr line "[bench] aco ..." a row. Where RADV is missing or
// the baseline fails, no rows and why_not says why (one stderr line).
// first_family_only (--quick): the first family alone is compiled (the others' cells say so): the
// compiles are most of a quick run's time, and one family shows the statistics are produced.
AcoTable bench_aco_table(const std::vector<AcoShader>& shaders, bool first_family_only = false);

}  // namespace srefl::bench
