// Frame timing for `srefl bench`: wall clock around draw + glFinish. llvmpipe defers (and drops
// overwritten) work: without glFinish inside the span, repeated full-screen draws time at a
// sixth of their cost (design/machine-notes.md). A GPU's timer queries would measure the same
// span without the CPU's wake-up; on llvmpipe the draw runs on the CPU anyway.
#pragma once
#include <functional>
#include <vector>

namespace srefl::bench {

struct FrameTime {
    double median_ms = 0.0, min_ms = 0.0;
    int reps = 0;
};

// warmup frames (llvmpipe compiles a shader at its first draw), then at least min_reps timed
// frames, more while the timed total is under budget_s (at most max_reps).
FrameTime time_frames(const std::function<void()>& draw, int warmup, int min_reps, int max_reps, double budget_s);

// The same for several passes, interleaved frame by frame (A B C A B C ...), so a change in the
// machine's load during the run (a shared machine) affects each of them alike and their ratios
// stay fair; budget_s is for all of them together.
std::vector<FrameTime> time_interleaved(const std::vector<std::function<void()>>& draws, int warmup, int min_reps,
                                        int max_reps, double budget_s);

}  // namespace srefl::bench
