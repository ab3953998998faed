// What the float32 floor pass must not lose to rounding (issue 5): which side of a disc's plane
// each light is on, and that each light is outside each sphere. Where the light is within
// rounding of a disc's plane (h/d ~ 1e-7) or of a sphere's surface (D - r ~ 1e-7 r), float(L) and
// float(P) (or float(r)) can tie or cross, and the shader then shows no reflection at all where
// the reference shows a full patch. These return the float32 values to upload, moved by a few
// ULP (the size of the rounding itself) where that happens, so the map degrades to the rounding
// error instead of vanishing. Positions relative to the pass's origin.
#pragma once
#include <glm/vec3.hpp>
#include <vector>

namespace srefl {

// The disc's float center: float(P), moved along n away from any light whose float side (the
// sign of (L - P).n as the shader computes it, with a margin of 2 ULP of |L - P|) differs from
// its double side. Lights in the plane (a = 0) are left there: they light nothing either way.
glm::vec3 float_disc_center(glm::dvec3 P, glm::dvec3 n, const std::vector<glm::dvec3>& lights);

// The sphere's float radius: float(r), shrunk where needed so that every light's float distance
// to the float center exceeds it by a few ULP (the scene loader guarantees D > r in double).
float float_sphere_radius(glm::dvec3 C, double r, const std::vector<glm::dvec3>& lights);

}  // namespace srefl
