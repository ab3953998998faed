// The bench's bounded-draw rows (issue 15, item 1): the lit floor drawn with each bounded term
// over its footprint against the same floor drawn full-screen, at several shares of the map
// the patch covers. The lit-floor ratio is the time with the term over the time of the floor
// with the direct light only (the floor an app draws anyway); the three passes are timed
// interleaved in one run (frame_timer.hpp), so the two ratios stand side by side.
#pragma once
#include "bench/frame_timer.hpp"
#include "reference/map_error.hpp"

#include <string>
#include <vector>

namespace srefl::bench {

struct FootprintRow {
    std::string scene;           // e.g. "footprint_disc_15": the patch's share in per cent
    std::string note;
    int width = 0, height = 0;   // the timed pass
    double patch_share = 0.0;    // pixels the term lights (E > 0 in the full-screen map) / all
    double footprint_share = 0.0;  // the footprints' area / the map's (MapPass::footprint_share)
    FrameTime floor, full_screen, footprint;  // direct light only; with the term full-screen; over its footprint
    MapError equal;              // the footprint map against the full-screen map
    double full_screen_ratio() const { return full_screen.median_ms / floor.median_ms; }
    double footprint_ratio() const { return footprint.median_ms / floor.median_ms; }
};

// The rows, each printed to stderr as "[bench] footprint ...". min_reps, max_reps, budget_s as
// time_interleaved's (budget for the three passes of a row together).
std::vector<FootprintRow> footprint_rows(int width, int height, int warmup, int min_reps, int max_reps, double budget_s);

}  // namespace srefl::bench
