// Path-weighted GPU costs for terms that branch: the exact sphere's early-out
// past its cutoff radius rho_c (glsl/floor/spheres.glsl), and the discs' bound test around the rim
// (glsl/floor/circle_band.glsl: the filtered edge's and the light's trace's code only where the
// blur can meet the rim). ACO's estimate weighs both sides of a branch by its own guess; on a GPU a
// wave whose fragments all take the cheap side runs only that. So each such case's shader is
// compiled twice more with the branch forced, each way (the sphere's `if` replaced by `continue;`
// or removed; the disc's SREFL_HOST_CIRCLE_BAND defined (false) or (true)), and each path's
// inverse throughput is weighted by the share of the bench scene's waves that take it: waves of
// 8 x 8 fragments (wave64) or 8 x 4 (wave32), as the family's compiled fragment shader reports its
// subgroup size, over the case's 1920x1080 map (grid_of), counted on the CPU by the branch's
// double twin (sphere: rho_c from ref::sphere_cutoff_radius, epsilon 1e-3 as the bench's cutoff
// rows; disc: the bound test's twin, ref::floor_circle_near, with the map's cell as the footprint where
// the case filters); a wave with any fragment on the costly side pays that side.
#pragma once
#include "bench/aco_suite.hpp"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace srefl::bench {

// The cases, their shares counted on maps of width x height.
std::vector<PathCase> path_cases(int width = 1920, int height = 1080);

// Each case's two forced shaders, "<case>.path_<cheap>" and "<case>.path_<costly>"; throws
// std::logic_error if a branch is no longer once in its composed text.
std::vector<AcoShader> path_shaders(const std::vector<PathCase>& cases);

// The path-weighted inverse throughput of case `name` on family f, share x costly + (1 - share)
// x cheap; 0 where the case or a path row is missing.
double path_weighted(const AcoTable& table, const std::string& name, std::size_t f);

// The paper's four views at width x height (the real-time default, view_floor): per wave, the
// trips of the footprint's strip loop (the K of pixel_footprint.glsl from the footprint the
// homography gives, each pixel's central differences) and, for a disc, the bound test's twin on
// the whole pixel's footprint (its strips' are shorter: an upper bound on the rim's share).
std::vector<ViewPath> view_paths(int width = 960, int height = 540);

// Per view: "view_path.<scene>.fast" (the strip loop forced to one trip; ".fast2" to two, the disc's band forced
// fast, the sphere's early-out forced to solve: no fragment of the paper's sphere views is past
// rho_c's waves), ".rim" (a disc's band forced near), and "view_path.<scene>.empty" (the same view
// with no object, one trip). Throws std::logic_error where a branch is not once in its text.
std::vector<AcoShader> view_path_shaders(const std::vector<ViewPath>& views);

// The whole term of the paper's view `scene` on family f, x PBR, path-weighted: the one-trip
// shader less the empty view, (mean trips - 1) x a trip (".fast2", two trips, less ".fast"), the
// rim's share x mean trips x the rim's extra a trip (".rim" less ".fast"); NaN where a row is
// missing.
double view_term_weighted(const AcoTable& table, const std::string& scene, std::size_t f);

// The report's lines for the path-weighted figures, from the table's path rows; "" without them.
std::string path_weighted_section(const AcoTable& table);

}  // namespace srefl::bench
