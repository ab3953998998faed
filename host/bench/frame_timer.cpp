#include "bench/frame_timer.hpp"

#include <GL/gl.h>
#include <algorithm>
#include <chrono>
#include <vector>

namespace srefl::bench {

namespace {

FrameTime summary(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    const size_t n = ms.size();
    return {n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]), ms.front(), int(n)};
}

}  // namespace

FrameTime time_frames(const std::function<void()>& draw, int warmup, int min_reps, int max_reps, double budget_s) {
    return time_interleaved({draw}, warmup, min_reps, max_reps, budget_s).front();
}

std::vector<FrameTime> time_interleaved(const std::vector<std::function<void()>>& draws, int warmup, int min_reps,
                                        int max_reps, double budget_s) {
    using clock = std::chrono::steady_clock;
    for (const auto& draw : draws)
        for (int k = 0; k < warmup; ++k) draw();
    glFinish();
    std::vector<std::vector<double>> ms(draws.size());
    double total = 0.0;
    for (int rep = 0; rep < min_reps || (total < budget_s * 1e3 && rep < max_reps); ++rep)
        for (size_t d = 0; d < draws.size(); ++d) {
            const auto t0 = clock::now();
            draws[d]();
            glFinish();
            ms[d].push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
            total += ms[d].back();
        }
    std::vector<FrameTime> out;
    for (auto& m : ms) out.push_back(summary(m));
    return out;
}

}  // namespace srefl::bench
