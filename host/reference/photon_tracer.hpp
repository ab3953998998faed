// The brute force (docs/physics.md "Brute force"): an independent photon tracer for the floor map of
// reflected irradiance. It shares no code with the closed forms of circle.cpp and sphere.cpp, so
// agreement with them is evidence for both.
#pragma once
#include "floor_grid.hpp"
#include "scene.hpp"

#include <cstdint>

namespace srefl::ref {

// For every light x object pair, photons_per_pair photons leave the light uniformly over the
// cone that subtends the object (sphere: half-angle asin(r/D); disc, polygon, cylinder: the cone
// around its bounding sphere, or all directions if the light is inside that sphere), each carrying
// power I Omega / N. Each is intersected exactly with the object (both faces of a disc or a
// polygon; a cylinder's outer side surface within its height, nearest hit), reflected
// by the law of reflection, weighted by R, and binned where it meets the floor (y = 0) going down;
// photons whose path crosses the floor before the object are dropped. A light with a size
// (radius rho > 0) emits from its sphere's surface: a point x uniform on it, a direction
// uniform over the cone from x that covers the object, weighted by Le cos_e Omega_x 4 pi rho^2
// (so the total power is 4 pi I, as a point light's; unbiased, docs/physics.md "Lights with a size"). Pixel = binned power / pixel
// area [W/m^2], the same units and grid as the exact maps. A light inside a sphere gives nothing.
// With scene.occlusion (docs/physics.md "Occlusion"), nearest-hit tracing: a photon aimed at
// object j counts only if no other object meets its ray before j, and none meets its reflected
// ray before the floor (point and sized lights alike: the photon's own path).
// Deterministic: the result depends only on the arguments (fixed streams of xoshiro256**, seeded
// by splitmix64, summed in a fixed order), not on the number of cores that run it.
Image trace_photons(const Scene& scene, const FloorGrid& grid, long long photons_per_pair,
                    std::uint64_t seed);

}  // namespace srefl::ref
