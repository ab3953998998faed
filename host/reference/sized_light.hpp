// Closed forms for lights with a size (docs/physics.md, "Lights with a size"). Each has a GLSL
// twin in glsl/lib/ (srefl_<name>) with the same parameters in the same order. Their error
// against the exact integral (sized_light_exact.hpp) is measured in
// tests/unit/test_sized_light_closed.cpp, which prints the table.
#pragma once
#include <glm/vec3.hpp>

namespace srefl::ref {

// The fraction of circle 1 (radius r1, its center at distance d from circle 2's) that lies
// inside circle 2 (radius r2): the two-circle lens area over pi r1^2. Fast paths without
// trigonometry: wholly inside (1), wholly outside (0), circle 2 inside circle 1 (r2^2/r1^2);
// only a partial overlap pays two acos. r1 = 0: a point test (1 if d <= r2).
double disc_overlap_fraction(double d, double r1, double r2);

// E(F) at the receiver (F, N) from a light of radius rho by the disc (center P, unit normal n,
// radius r, reflectance R): the point formula at L' times the fraction of the cone to the
// virtual sphere that passes the aperture. The cone's trace on the mirror's plane is nearly an
// ellipse centered at Q0 (where F -> L' crosses the plane), semi-axes k and k/cos(gamma),
// k = s rho/sqrt(1 - rho^2/|L' - F|^2), s = |Q0 - F|/|L' - F|, gamma the axis' incidence. It is
// replaced by the circle whose radius is the ellipse's support in the direction from P to Q0,
// h = k sqrt(1 + (u.v_t)^2/(v.n)^2) (v = L' - F, v_t its in-plane part, u = (Q0 - P)/|Q0 - P|):
// near the rim an ellipse and that circle cover the same fraction of any half-plane, and the
// lens area adds the rim's curvature. No loops; no trigonometry unless the trace straddles the
// rim. rho = 0 is circle_irradiance_point (up to the aperture test's rounding at the rim).
// Ignored (the measured error): the cosine's variation over the cone, the trace's O(beta^2)
// shift from Q0, and the horizon of N cutting the cone. Error against the exact integral:
// see test_sized_light_closed.cpp (table printed; header summary in the GLSL twin).
double circle_irradiance_sized(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                               glm::dvec3 P, glm::dvec3 n, double r, double R);

}  // namespace srefl::ref
