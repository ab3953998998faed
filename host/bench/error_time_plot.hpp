// error_vs_time.png: log-log rel-L1 against ms per frame, one panel per object type (circle,
// sphere), one curve per method (splat: a curve over N per scene; the closed forms: one point per
// scene), the baseline's frame time as a dashed line. Drawn by bench/canvas.hpp.
#pragma once
#include "bench/bench_row.hpp"

#include <string>
#include <vector>

namespace srefl::bench {

void write_error_time_plot(const std::string& path, const std::vector<BenchRow>& rows);

}  // namespace srefl::bench
