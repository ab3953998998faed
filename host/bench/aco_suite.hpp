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

struct AcoTable {
    std::string why_not;       // "" when measured; then rows[0] is the PBR floor, rows[1] the empty floor
    std::vector<AcoRow> rows;
    std::string path_weighted;  // the report's path-weighted figure (aco_paths.hpp), "" without it
    // The row's inverse throughput on family f over the PBR floor's; its term's (less the empty
    // floor's) where the row is a term. 0 where either is missing.
    double fraction(const AcoRow& r, std::size_t f) const;
    double term_fraction(const AcoRow& r, std::size_t f) const;
};

// The PBR floor first, then the empty floor and the cost table's cases (quick: a few of them),
// the exact sphere's two forced paths (aco_paths.hpp), the real-time defaults, then the timed
// rows' shaders (not in quick runs).
std::vector<AcoShader> aco_shaders(bool quick, const std::vector<BenchRow>& timed);

// Each shader on each family, one stderr line "[bench] aco ..." a row. Where RADV is missing or
// the baseline fails, no rows and why_not says why (one stderr line).
AcoTable bench_aco_table(const std::vector<AcoShader>& shaders);

}  // namespace srefl::bench
