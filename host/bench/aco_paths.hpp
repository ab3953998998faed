// A path-weighted GPU cost for a term that branches (issue 25, item 5): the exact sphere's
// early-out past its cutoff radius rho_c (glsl/floor/spheres.glsl). ACO's estimate weighs both
// sides of a branch by its own guess; on a GPU a wave whose fragments are all past rho_c runs only
// the cheap side. So the shader is compiled twice more with the branch forced, each way (its `if`
// replaced by `continue;` or removed), and each path's inverse throughput is weighted by the share
// of the bench scene's waves that take it: waves of 8 x 8 fragments (wave64) or 8 x 4 (wave32), as
// the family's compiled fragment shader reports its subgroup size, over the 1920x1080 map, counted
// on the CPU from rho_c (ref::sphere_cutoff_radius, epsilon 1e-3 as the bench's cutoff rows); a
// wave with any fragment inside pays the solve.
#pragma once
#include "bench/aco_suite.hpp"

#include <string>
#include <vector>

namespace srefl::bench {

// The two forced shaders, named "<case>.path_skip" and "<case>.path_solve", of the cost case
// sphere_exact; throws std::logic_error if the branch is no longer in the composed text.
std::vector<AcoShader> sphere_path_shaders();

struct PathShare {
    std::string scene;             // the accuracy suite's first sphere scene
    double pixels_skip = 0.0;      // share of the map's fragments past rho_c
    double waves_skip_64 = 0.0;    // share of its 8 x 8 waves wholly past rho_c
    double waves_skip_32 = 0.0;    // of its 8 x 4 waves
};
PathShare sphere_skip_share(int width = 1920, int height = 1080);

// The report's lines for the path-weighted figure, from the table's path rows; "" without them.
std::string path_weighted_section(const AcoTable& table, const PathShare& share);

}  // namespace srefl::bench
