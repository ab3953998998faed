// The CPU twin of the floor shader (glsl/floor/): E at a floor point, summed over every light and
// object, and the floor map of pixel means, in double precision.
#pragma once
#include "floor_grid.hpp"
#include "method.hpp"
#include "scene.hpp"

namespace srefl::ref {

// Pixel means (contract: "A pixel holds the mean over its area"): a kBaseSubsamples^2 grid of
// sample points; where it sees both lit (E > 0) and unlit samples the pixel holds an edge, and a
// kEdgeSubsamples^2 grid replaces it. Same rule, same points as glsl/floor/floor.frag.glsl, so
// the GPU and the CPU maps differ only by float32 rounding. 16x16 at an edge: the coverage error
// of a straight edge is below 1/32 of a pixel's area; over a 256x256 map of a disc's patch that
// is a rel-L1 well under 1e-4 (physics.md: 4x4 vs 32x32 is 5e-4 at 256x256).
constexpr int kBaseSubsamples = 4;
constexpr int kEdgeSubsamples = 16;

// E(F) [W/m^2] reflected onto floor point F = (x, 0, z) by every object, from every light.
// Method::splat has no per-point form; it is evaluated as Method::exact here.
double floor_irradiance(const Scene& scene, Method method, glm::dvec3 F);

// The map of pixel means of floor_irradiance over the grid (both cores).
Image floor_map(const Scene& scene, Method method, const FloorGrid& grid);

}  // namespace srefl::ref
