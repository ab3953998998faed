// Fresnel's reflectance (docs/physics.md, "Fresnel"): the mirror's reflectance as a function of
// the angle of incidence theta, c = cos(theta) in [0, 1]. Double twins of glsl/lib/fresnel_*.glsl.
#pragma once
#include "scene.hpp"

#include <glm/vec3.hpp>

namespace srefl::ref {

// Schlick's approximation: R0 + (1 - R0)(1 - c)^5.
double fresnel_schlick(double r0, double c);

// The unpolarized reflectance of a surface of complex index n + ik (n > 0, k >= 0) seen from air
// (pbrt's FrComplex). Written with a + ib = sqrt(eta^2 - s^2) as Rs = ((a - c)^2 + b^2) /
// ((a + c)^2 + b^2), Rp = Rs ((a c - s^2)^2 + (b c)^2) / ((a c + s^2)^2 + (b c)^2): the same
// numbers as the sums of physics.md, each a sum of squares (no cancellation at normal incidence
// on glass), and a, b from whichever of the two square roots does not cancel (a b = n k), so a
// metal of k up to 1e6 keeps its digits in float32.
double fresnel_complex(double n, double k, double c);

// The object's factor F(theta): 1 without Fresnel, else its formula (Schlick's r0, or n, k).
double fresnel_factor(const Fresnel& f, double c);

// cos(theta) at the reflection point S of mirror o for the light at L and the receiver at F:
// a flat mirror |n.(F - L')|/|F - L'| (L' the virtual light; no solve), a sphere or a cylinder
// n.(L - S)/|L - S| at the solved S (1 where there is none: the term is 0 there anyway).
double incidence_cosine(const Object& o, glm::dvec3 L, glm::dvec3 F);

// The factor of the term of light L, mirror o, receiver F: fresnel_factor at incidence_cosine.
double object_fresnel(const Object& o, glm::dvec3 L, glm::dvec3 F);

}  // namespace srefl::ref
