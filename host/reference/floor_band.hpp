// The floor shader's bound tests for the rim forms of discs and polygons in double
// (glsl/floor/circle_band.glsl, glsl/floor/polygon_band.glsl: their twins line for line; the
// bound itself is derived there). The bench weighs the rim's paths by them (bench/aco_paths.hpp).
#pragma once
#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace srefl::ref {

// The bound both tests share, for the mirror plane through P with unit normal n, a light at L
// of trace radius rho (0: a point) and the pixel's steps Fx, Fy on the floor (zero: none):
// nullopt where no path reflects there (the forms give 0), else the reflection point Q0 - P and
// the blur's reach from Q0; `open` where the light's cone does not close on the plane (m^2 <= 0
// or NaN: the reach is no bound, the forms must run).
struct FloorBand {
    glm::dvec3 q;
    double reach;
    bool open;
};
std::optional<FloorBand> floor_band(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double rho, glm::dvec3 P,
                                    glm::dvec3 n);

// srefl_floor_circle_near's answer: true where the disc's rim forms run (the blur may meet the
// rim of the disc of center P, unit normal n, radius r, or the test cannot tell), false where the
// point formula or 0 stands; positions absolute.
bool floor_circle_near(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double rho, glm::dvec3 P, glm::dvec3 n,
                       double r);

// srefl_floor_polygon_banded's `near`, for the polygon of vertices V (convex, in order).
bool floor_polygon_near(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double rho,
                        const std::vector<glm::dvec3>& V);

}  // namespace srefl::ref
