#include "bench/frame_timer.hpp"

#include <GL/gl.h>
#include <algorithm>
#include <chrono>
#include <vector>

namespace srefl::bench {

FrameTime time_frames(const std::function<void()>& draw, int warmup, int min_reps, int max_reps, double budget_s) {
    using clock = std::chrono::steady_clock;
    for (int k = 0; k < warmup; ++k) draw();
    glFinish();
    std::vector<double> ms;
    double total = 0.0;
    while (int(ms.size()) < min_reps || (total < budget_s * 1e3 && int(ms.size()) < max_reps)) {
        const auto t0 = clock::now();
        draw();
        glFinish();
        ms.push_back(std::chrono::duration<double, std::milli>(clock::now() - t0).count());
        total += ms.back();
    }
    std::sort(ms.begin(), ms.end());
    const size_t n = ms.size();
    return {n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]), ms.front(), int(n)};
}

}  // namespace srefl::bench
