// The rows of the bench's device-independent cost table (issue 15, item 3): the real-time floor
// shader (one sample a fragment, the lights' direct irradiance: the floor an app draws anyway)
// with no object, then with one object of each kind and each variant; a row's term is its
// fragment's count less the empty floor's, i.e. the cost of that term once. Adding a variant is
// one line of cost_cases().
#pragma once
#include "bench/bench_row.hpp"
#include "bench/shader_cost.hpp"
#include "compose/shader_compose.hpp"

#include <string>
#include <vector>

namespace srefl::bench {

// Which count of the fragment a row reports (spirv_cost.hpp): every instruction (both sides of
// every branch: llvmpipe, a diverging warp), or the cheapest path (a warp that takes the early
// way, e.g. fragments past the sphere's cutoff).
enum class CostPath { all, shortest };

struct CostCase {
    std::string name;  // results and report key, e.g. "sphere_exact_halley_1"
    std::string what;  // one line for the report
    FloorVariant variant;
    CostPath path = CostPath::all;
};

struct CostRow {
    CostCase source;
    SpirvCost cost;           // the whole fragment shader
    InstructionMix fragment;  // cost's count of the row's path
    InstructionMix term;      // fragment less the empty floor's (the first case): the term once
};

// The empty floor first, then each term and variant.
std::vector<CostCase> cost_cases();

// Compiles and counts every case (Vulkan GLSL 450, the map pass's fragment shader). Throws
// std::runtime_error when a tool is missing or fails (spirv_tools_missing() says which first).
std::vector<CostRow> measure_costs(const std::vector<CostCase>& cases);

// The bench's table: measure_costs(cost_cases()), each row printed to stderr as "[bench] cost
// ...". Where a tool is missing or fails, no rows and one stderr line saying why, which is
// returned in why_not (the report then says it and leaves the table out).
std::vector<CostRow> bench_cost_table(std::string& why_not);

// Sets has_cost and cost (every block of the fragment shader) on each timed row whose shader's
// loops all run once (one light, at most one object of a kind, one sample); each distinct
// shader compiled once. A tool's failure leaves the rows without (one stderr line).
void attach_shader_costs(std::vector<BenchRow>& rows);

}  // namespace srefl::bench
