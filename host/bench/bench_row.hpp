// One measurement of `srefl bench`: a scene x method x N (x variant) and its figures.
#pragma once
#include "bench/frame_timer.hpp"
#include "bench/spirv_cost.hpp"
#include "compose/shader_compose.hpp"
#include "reference/map_error.hpp"

#include <optional>
#include <string>

namespace srefl::bench {

struct BenchRow {
    std::string scene, kind;     // kind: circle, sphere, multi
    std::string method;          // baseline (no reflection term), paper, exact, splat
    std::string variant = "composed";  // composed (culled, only the kinds used), no_cull, everything
    long long samples = 0;       // splat: photons per light x object pair at the timed size
    int objects = 0;             // in the scene
    int drawn_circles = 0, drawn_spheres = 0;  // compiled into the pass (splat: 0)
    int width = 0, height = 0;   // the timed pass
    FrameTime time;
    double baseline_ms = 0.0;    // the same scene's baseline, same size
    bool has_error = false;      // error figures below are valid
    MapError error;              // against ref::floor_map(exact) on the error grid
    int error_width = 0, error_height = 0;
    long long error_samples = 0;  // splat: photons per pair on the error grid (same per pixel)
    FrameTime fill;              // tabulated spheres (variant table_N): filling the tables once

    // The timed pass's floor shader (unset: splat, or not a map pass), and its instruction count
    // (issue 15, spirv_cost.hpp: every block of the fragment shader) where every loop of it runs
    // once (one light, at most one object of a kind, one sample) and the tools are installed.
    std::optional<FloorVariant> shader;
    bool has_cost = false;
    InstructionMix cost;

    double ratio() const { return baseline_ms > 0.0 ? time.median_ms / baseline_ms : 0.0; }
};

}  // namespace srefl::bench
