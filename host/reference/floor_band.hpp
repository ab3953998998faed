// The floor shader's bound tests for the rim forms of discs and polygons, in double: the twins of
// glsl/floor/circle_band.glsl and polygon_band.glsl (the bound is derived there), one bound for
// both (floor_band.cpp). The bench weighs the rim's paths by them (bench/aco_paths.hpp).
#pragma once
#include <glm/vec3.hpp>

#include <vector>

namespace srefl::ref {

// srefl_floor_circle_near's answer: true where the rim forms of the disc (center P, unit normal
// n, radius r) run at F for a light at L of trace radius rho (0: a point) and the pixel's steps
// Fx, Fy on the floor (zero: none): the blur may meet the rim, or the test cannot tell; false
// where the point formula or 0 stands. Positions absolute.
bool floor_circle_near(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double rho, glm::dvec3 P, glm::dvec3 n,
                       double r);

// srefl_floor_polygon_banded's `near`, for the polygon of vertices V (convex, in order).
bool floor_polygon_near(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double rho,
                        const std::vector<glm::dvec3>& V);

}  // namespace srefl::ref
