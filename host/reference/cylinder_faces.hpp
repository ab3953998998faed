// Double-precision reference for a cylinder's faces, concave included (docs/physics.md "Concave
// faces"). The cylinder: unit axis `axis` through C, radius r, reaching h/2 to either side of C.
// The outer face alone keeps cylinder.hpp's solver (its outputs bit for bit); these functions add
// the inner face, where a floor point can see up to four reflection points (the caustic's folds
// are where two of them meet).
#pragma once
#include "scene.hpp"

#include <glm/vec3.hpp>
#include <functional>

namespace srefl::ref {

// One reflection path L -> S -> F on the cylinder's side surface.
struct CylinderPath {
    glm::dvec3 S;
    bool inner;              // S is on the concave face (L and F inside the tangent plane's half-space)
    double s_perp, t_perp;   // |S_perp - L_perp|, |F_perp - S_perp|
    double cos_perp;         // the in-plane cosine of incidence, > 0
};

// Every reflection point of L seen from F on the INFINITE cylinder's surface, both faces, in the
// plane perpendicular to the axis: with l, f the perpendicular parts of L - C and F - C as complex
// numbers over r and S = r e^{i phi}, the law of reflection (the normal bisects the angle L S F) is
//   g(phi) = Im(l f e^{-2 i phi}) - Im((l + f) e^{-i phi}) = 0,
// a trigonometric polynomial of degree 2: at most four roots, the real roots on the unit circle of
// Alhazen's quartic conj(l f) z^4 - conj(l + f) z^3 + (l + f) z - l f = 0. They are bracketed
// between the critical points of g (the roots of g', found by sign changes on 256 samples and
// bisection), so two roots that nearly meet (at a fold of the caustic) are still told apart; only
// where g' has two roots closer than 2 pi/256 (near a cusp) may a pair be missed. A root is kept
// where L and F are on one side of its tangent plane (outer: outside; inner: inside) and its axial
// position is within the height. Returns how many (<= 4) were written to paths.
int cylinder_paths(glm::dvec3 F, glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r, double h,
                   CylinderPath paths[4]);

// E [W/m^2] at the receiver (F, unit normal N) from the inner face's paths, summed:
//   E = R I r cos_perp / ((1 + kappa^2)(s + t) |r cos_perp (s + t) - 2 s t|) max(N.(S - F), 0)/|S - F|
// per path (s, t the perpendicular lengths, kappa = (F_a - L_a)/(s + t)): the outer face's
// formula (cylinder.hpp) with the curvature's sign turned, so it is infinite on the caustic
// (r cos_perp (s + t) = 2 s t) and +inf there exactly. With self_occlusion (the scene's occlusion),
// a path whose L -> S or S -> F crosses the side surface anywhere else is dropped (a ring lit from
// outside is lit inside only over its rim; the other crossing must lie 1e-4 of the leg
// from its ends, the occlusion legs' trim), and so is an S at or under the floor. 0 where the
// light is at or under the floor. Checked against a finite-difference Jacobian of the traced ray
// map and against photons (tests/unit/test_cylinder_faces.cpp).
// paths (if given): how many paths light the receiver. The twin of srefl_cylinder_inner_irradiance.
double cylinder_inner_irradiance(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C,
                                 glm::dvec3 axis, double r, double h, double R, bool self_occlusion,
                                 int* paths = nullptr);

// Whether other objects block the path L -> S -> F (given S); empty: nothing else blocks.
using PathBlocked = std::function<bool(glm::dvec3 S)>;

// A path's factor on R (Fresnel's at its own angle of incidence); empty: 1.
using CylinderPathFactor = std::function<double(const CylinderPath& path, double cos_incidence)>;

// cylinder_inner_irradiance with each path also dropped where `blocked` says another object
// stands in it (the scene's occlusion), and weighted by `factor`.
double cylinder_inner_irradiance_unblocked(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C,
                                           glm::dvec3 axis, double r, double h, double R, bool self_occlusion,
                                           const PathBlocked& blocked, int* paths, const CylinderPathFactor& factor = {});

// Whether the light sees the outer face at all: outside the circle of radius r about the axis.
bool sees_outer_face(glm::dvec3 L, glm::dvec3 C, glm::dvec3 axis, double r);

}  // namespace srefl::ref
