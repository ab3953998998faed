// Closed forms for rough mirrors (docs/physics.md "Rough mirrors", "The closed form"): the
// perfect mirror's E at the reflection point S0, times the GGX lobe's share that falls on the
// mirror, times a normalisation. Near S0 the lobe on a flat mirror's plane is
// p(d) = (1/(pi w1 w2)) (1 + (d1/w1)^2 + (d2/w2)^2)^-2 (d1 along the plane of incidence, d2 across
// it; w1 = 2 alpha/(kappa c), w2 = 2 alpha c/kappa, kappa = 1/|L - S0| + 1/|S0 - F|, c the cosine
// of incidence): in the coordinates (d1/w1, d2/w2) it is the density a Lambertian point at unit
// height throws on a plane, so its share over an outline is a view factor, in closed form: for a
// polygon Lambert's edge sum (exact for that density), for a disc the parallel disc's view
// factor with the lobe's width toward the nearest rim point (exact where w1 = w2). The measured
// errors against the surface integral (rough_mirror.hpp) are in docs/physics.md.
#pragma once
#include "reference/polygon.hpp"

#include <glm/vec3.hpp>

namespace srefl::ref {

// The normalisation of the lobe's energy: the height-correlated G2 at the perfect geometry
// (cos_i = cos_o = c), the share the single-scattering model keeps.
double rough_lobe_energy(double alpha, double c);

// The share of the isotropic lobe of width s centered at distance d from the center of a disc of
// radius r: (1 - (s^2 + d^2 - r^2)/sqrt((s^2 + (d - r)^2)(s^2 + (d + r)^2)))/2, the factored
// root without cancellation as s -> 0.
double disc_lobe_share(double s, double d, double r);

// Mirror disc (P, n, r, R, roughness alpha > 0), point light L, receiver (F, N).
double circle_irradiance_rough(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                               double r, double R, double alpha);

// Mirror polygon (its plane through P with unit normal n, vertices V[0..count)).
double polygon_irradiance_rough(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                                const PolygonVertices& V, int count, double R, double alpha);

// Mirror sphere: the perfect sphere's E times rough_lobe_energy at its reflection point (its
// reflection has no outline to cut the lobe).
double sphere_irradiance_rough(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, double r, double R,
                               double alpha);

// Mirror cylinder: the infinite cylinder's E times rough_lobe_energy, times the lobe's share
// along the axis within the height (the marginal (1 + t/sqrt(w^2 + t^2))/2 at each rim).
double cylinder_irradiance_rough(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C, glm::dvec3 axis,
                                 double r, double h, double R, double alpha);

}  // namespace srefl::ref
