// Where a mirror sphere's exact reflection has faded below a fraction of its peak (issue 6: the
// documented cutoff of its long 1/rho^3 falloff, for a per-fragment early-out).
#pragma once
#include <glm/vec3.hpp>

namespace srefl::ref {

// The radius rho_c around the floor point below C beyond which E(F) < epsilon * E_peak, E the
// exact irradiance (sphere_irradiance_exact) and E_peak its largest value found on the floor.
// Found by marching outward along 32 directions in steps of 10 % from r/50 to 1e4 r, keeping the
// last radius where E >= epsilon E_peak (so a shadow that E crosses on the way is no trap), grown
// by a step and 10 %. A few ms: compute it when the scene changes, not per frame.
// Past the march E is in its far field, falling as 1/rho^3. Returns 0 when E is zero everywhere
// (nothing to draw), infinity when it never falls below (epsilon <= 0: no cutoff).
double sphere_cutoff_radius(glm::dvec3 L, double I, glm::dvec3 C, double r, double R, double epsilon);

}  // namespace srefl::ref
