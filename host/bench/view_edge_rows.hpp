// The bench's grazing-view rows of the filtered edges (issue 11, item 3): the camera view of one
// disc, the reflected term alone, at camera elevations from 45 degrees down to 1, drawn with the
// staircase (one evaluation at the pixel's center) and with the filtered edge (split into strips
// where the pixel's footprint on the floor is long: glsl/floor/pixel_footprint.glsl), timed
// interleaved with the same view without the mirror. Error: rel-L1 over the partly lit pixels of
// a small view against the mean of a grid of rays through each pixel onto the floor, evaluated in
// double (ref::floor_irradiance), through the view's own projection.
#pragma once
#include "bench/frame_timer.hpp"

#include <string>
#include <vector>

namespace srefl::bench {

struct ViewEdgeRow {
    std::string scene;            // e.g. "view_edge_3deg"
    double elevation_deg = 0.0;   // the camera's look-down angle at its target
    int width = 0, height = 0;    // the timed view
    FrameTime baseline, unfiltered, filtered;  // without the mirror; the staircase; the filtered edge
    bool view_splits = false;     // the view compiles the split (view_splits_footprints)
    double strips_mean = 1.0;     // strips a floor pixel of the timed view (the filter's evaluations)
    double split_share = 0.0;     // floor pixels split into 2 strips or more / floor pixels
    int error_width = 0, error_height = 0, edge_pixels = 0;
    double edge_unfiltered = 0.0, edge_filtered = 0.0;  // rel-L1 over the partly lit pixels
    double unfiltered_ratio() const { return unfiltered.median_ms / baseline.median_ms; }
    double filtered_ratio() const { return filtered.median_ms / baseline.median_ms; }
};

// The rows (quick: 45 and 3 degrees only), each printed to stderr as "[bench] view edge ...".
std::vector<ViewEdgeRow> view_edge_rows(int width, int height, bool quick, int warmup, int min_reps, int max_reps,
                                        double budget_s);

}  // namespace srefl::bench
