// Runs the stability catalog (issue 5) and writes its table (docs/stability.md, `srefl
// stability`): per case the double reference against long double, the GPU's float32 maps
// against the double reference, and the paper's literal forms against the stable ones.
#pragma once
#include "method.hpp"
#include "reference/map_error.hpp"
#include "stability/catalog.hpp"
#include "stability/precise.hpp"

#include <optional>
#include <string>
#include <vector>

namespace srefl::stability {

// The double reference against its long-double twin (same formulas): rounding only. The catalog
// measures <= 1e-13 (unit tests hold 1e-11); a failed decision or a wrong formula is >= 1e-4.
constexpr double kLongDoubleBound = 1e-9;

struct CaseResult {
    std::string name, what, bound_why;
    double bound = 1e-3;
    bool circle = false, sphere = false, polygon = false, cylinder = false;  // which kinds the scene holds
    bool sized = false;                   // some light has a size
    bool filter = false;                  // Case::filter: the real-time pass with filtered edges
    double point_bound = 0.0;             // Case::point_bound (0: none)
    double vs_point = -1.0;               // sized: the exact map against the point lights' (rel-L1), else -1
    double ref_max = 0.0;                 // max of the double reference's exact map
    bool ref_finite = true;               // the CPU maps (exact and paper) hold no NaN/Inf
    PointError long_double;               // double reference against long double
    MapError cpu_paper;                   // CPU paper map against CPU exact (circle: forward form)
    CoverageError float32_coverage;       // the circle's forward and inverse tests in float32
    std::optional<TangentError> tangents; // the sphere's slope forms against the vector form
    bool gpu = false;                     // the GPU rows below were measured
    MapError gpu_exact;                   // GPU exact against CPU exact
    MapError gpu_paper;                   // GPU paper against CPU paper
    bool gpu_unculled_finite = true;      // the GPU exact map with host culling off: no NaN/Inf

    // No NaN/Inf anywhere, the double reference within kLongDoubleBound of long double, the point
    // light's map within point_bound where one is given, and the GPU's exact map within the bound.
    bool pass() const;
};

// The case's double reference under `method`: the floor map of pixel means (ref::floor_map), or
// for a filter case the real-time pass's twin (filtered_map).
Image reference_map(const Case& c, Method method);
// The GPU's float32 map of the case under `method` (needs a current OpenGL context): the floor
// command's pass (MapPass, pixel means), or for a filter case the real-time pass with filtered
// edges. cull = false: every object and light compiled in and drawn.
Image gpu_map(const Case& c, Method method, bool cull = true);

// The CPU parts always; the GPU parts if gpu (needs a current OpenGL context).
CaseResult run_case(const Case& c, bool gpu);

// The Markdown page: what was measured, how to reproduce it (`command`), the table, the verdict.
std::string markdown(const std::vector<CaseResult>& results, const std::string& renderer,
                     const std::string& command);

}  // namespace srefl::stability
