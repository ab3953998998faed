// Frame timing for `srefl bench`: wall clock around draw + glFinish. llvmpipe defers (and drops
// overwritten) work: without glFinish inside the span, repeated full-screen draws time at a
// sixth of their cost (design/machine-notes.md). A GPU's timer queries would measure the same
// span without the CPU's wake-up; on llvmpipe the draw runs on the CPU anyway.
#pragma once
#include <functional>

namespace srefl::bench {

struct FrameTime {
    double median_ms = 0.0, min_ms = 0.0;
    int reps = 0;
};

// warmup frames (llvmpipe compiles a shader at its first draw), then at least min_reps timed
// frames, more while the timed total is under budget_s (at most max_reps).
FrameTime time_frames(const std::function<void()>& draw, int warmup, int min_reps, int max_reps, double budget_s);

}  // namespace srefl::bench
