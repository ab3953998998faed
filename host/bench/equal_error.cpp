#include "bench/equal_error.hpp"

#include <algorithm>
#include <cmath>

namespace srefl::bench {

namespace {

EqualError at_error(const BenchRow& m, const std::vector<const BenchRow*>& splat, double target) {
    EqualError e{m.scene, m.method, target, m.time.median_ms, 0.0, 0.0, 0.0, ""};
    target = std::max(target, 1e-30);
    auto at_or_below = std::find_if(splat.begin(), splat.end(), [&](auto* r) { return r->error.rel_l1 <= target; });
    if (at_or_below == splat.begin()) {
        e.splat_samples = double(splat.front()->samples), e.splat_ms = splat.front()->time.median_ms;
        e.how = "measured";
    } else if (at_or_below != splat.end()) {
        const BenchRow &a = **(at_or_below - 1), &b = **at_or_below;  // a above target, b below
        const double f = std::log(a.error.rel_l1 / target) / std::log(a.error.rel_l1 / b.error.rel_l1);
        e.splat_samples = a.samples * std::pow(double(b.samples) / a.samples, f);
        e.splat_ms = a.time.median_ms * std::pow(b.time.median_ms / a.time.median_ms, f);
        e.how = "interpolated";
    } else {
        const BenchRow& last = *splat.back();
        e.splat_samples = last.samples * std::pow(last.error.rel_l1 / target, 2.0);
        // Time = a + b N through the two largest N (the clear and resolve are the fixed a);
        // one point only: proportional, which overstates the time by a/(a + b N).
        double slope = last.time.median_ms / last.samples;
        if (splat.size() >= 2) {
            const BenchRow& prev = **(splat.end() - 2);
            const double b = (last.time.median_ms - prev.time.median_ms) / double(last.samples - prev.samples);
            if (b > 0.0) slope = b;
        }
        e.splat_ms = last.time.median_ms + slope * (e.splat_samples - last.samples);
        e.how = "extrapolated";
    }
    e.ratio = e.method_ms > 0.0 ? e.splat_ms / e.method_ms : 0.0;
    return e;
}

}  // namespace

std::vector<EqualError> equal_error(const std::vector<BenchRow>& rows) {
    std::vector<EqualError> out;
    for (const BenchRow& m : rows) {
        if ((m.method != "paper" && m.method != "exact") || !m.has_error || m.variant != "composed") continue;
        std::vector<const BenchRow*> splat;
        for (const BenchRow& r : rows)
            if (r.scene == m.scene && r.method == "splat" && r.has_error && r.error.rel_l1 > 0.0) splat.push_back(&r);
        if (splat.empty()) continue;
        std::sort(splat.begin(), splat.end(), [](auto* a, auto* b) { return a->samples < b->samples; });
        out.push_back(at_error(m, splat, m.error.rel_l1));
        if (m.error.rel_l1 < kPracticalRelL1) out.push_back(at_error(m, splat, kPracticalRelL1));
    }
    return out;
}

}  // namespace srefl::bench
