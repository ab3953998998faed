// "At equal error" (issue 4): how many photons N, and how much time, the brute force needs to
// reach the error of a closed form on the same scene, and the ratio of the times.
#pragma once
#include "bench/bench_row.hpp"

#include <string>
#include <vector>

namespace srefl::bench {

struct EqualError {
    std::string scene, method;  // method: paper or exact
    double target_rel_l1 = 0.0;  // the closed form's rel-L1, or 1e-2 (see below)
    double method_ms = 0.0;
    double splat_samples = 0.0, splat_ms = 0.0;  // N and frame time of the splat at that error
    double ratio = 0.0;                          // splat_ms / method_ms
    // measured: a splat row already at or below the error (the first such N; "<=" N);
    // interpolated: log-log between two measured N; extrapolated: past the largest N, with
    // rel-L1 ~ N^-1/2 (docs/physics.md; checked by tests/gl/test_splat_pixels.cpp) and time linear in
    // N through the two largest measured N.
    std::string how;
};

// For every scene with splat rows, and each closed form (rows with has_error), the splat's N and
// time at the closed form's rel-L1; and, where the closed form's rel-L1 is below 1e-2, at 1e-2
// too (a visible-noise level: the closed form is at least that good, so the ratio is a lower
// bound of its advantage, and needs no extrapolation down to float32 rounding).
constexpr double kPracticalRelL1 = 1e-2;
std::vector<EqualError> equal_error(const std::vector<BenchRow>& rows);

}  // namespace srefl::bench
