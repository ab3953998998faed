// The scenes `srefl bench` measures (issue 4): the paper's Fig. 3 (circle) and Fig. 4 (sphere)
// configurations, light straight below and offset, plus a hard case of each; and, for issue 6,
// scenes of 1, 4 and 16 objects for the cost of composition and culling.
#pragma once
#include "floor_grid.hpp"
#include "scene.hpp"

#include <string>
#include <vector>

namespace srefl::bench {

struct BenchScene {
    std::string name;  // e.g. "circle_fig3a"
    std::string kind;  // "circle" or "sphere" (the plot's panel), "multi" for composition scenes
    std::string note;  // one line: what the scene is
    Scene scene;
    double cx, cz, half_z;  // the floor map: centered at (cx, cz), z in [cz - half_z, cz + half_z]
    // The error grid's size in --quick runs; 0: the timed size / kErrorScale as in full runs (a
    // sized light's double reference costs ~10 ms a pixel: --quick takes a coarser grid).
    int quick_error_width = 0, quick_error_height = 0;
};

// The accuracy suite: every method, error and time. quick: the two light-below scenes only.
std::vector<BenchScene> accuracy_suite(bool quick);

// Scenes of n objects (kinds alternating circle, sphere; every second circle sits under the
// light, so it reflects nothing and culling drops it), for n in counts.
std::vector<BenchScene> composition_suite(const std::vector<int>& counts);

// The filtered edges' scenes (issue 11 items 3 and 5): a disc and a sphere, each with a point
// light and with a light of radius 0.1 (rho/D = 0.1); in quick runs too (their error is against
// the GPU's refined map, no double reference to wait for).
std::vector<BenchScene> edge_suite();

// Objects that block each other (issue 13, docs/physics.md "Occlusion"): a sphere under a disc's
// reflected beam, on a floor mostly lit by the disc. The host's pair decision leaves the sphere's
// term untested (the disc sits above the light, out of its paths), so "composed per pair" and
// "every test compiled in" differ by the sphere's reflection point and the disc test.
std::vector<BenchScene> occlusion_suite();

// The grid of width x height square pixels over the scene's map (x extent from the aspect).
FloorGrid grid_of(const BenchScene& s, int width, int height);

}  // namespace srefl::bench
