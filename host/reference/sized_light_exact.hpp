// Double-precision reference for lights with a size (docs/physics.md, "Lights with a size" and
// "Any receiver"): E(F) = R Le Integral_Omega(F) max(N.omega, 0) d omega, Le = I/(pi rho^2), at a
// receiver F with unit normal N (the floor: N = (0, 1, 0)). Two routes that share nothing with
// the closed forms of sized_light.hpp, nor with each other:
//   (a) flat mirrors: the cone from F to the virtual sphere, integrated direction by direction
//       with the aperture test (circle_irradiance_sized_cone);
//   (b) any mirror: the point formula integrated over the light sphere's visible surface
//       (*_irradiance_sized_surface).
// rho = 0 gives the point formulas (circle_irradiance_exact_at, sphere_irradiance_exact_at) exactly.
#pragma once
#include "reference/circle.hpp"
#include "reference/cylinder.hpp"
#include "reference/sphere.hpp"
#include "scene.hpp"

#include <glm/vec3.hpp>

#include <array>

namespace srefl::ref {

// A point light's E at the receiver (F, N): circle_irradiance_exact_at (circle.hpp) and
// sphere_irradiance_exact_at (sphere.hpp), the point formulas every route below integrates. The
// names circle_irradiance_point and sphere_irradiance_point are the same functions under the
// name they had before the library's receiver forms (kept for callers on other branches; use
// the _at names).
inline double circle_irradiance_point(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P,
                                      glm::dvec3 n, double r, double R) {
    return circle_irradiance_exact_at(F, N, L, I, P, n, r, R);
}
inline double sphere_irradiance_point(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 C,
                                      double r, double R) {
    return sphere_irradiance_exact_at(F, N, L, I, C, r, R);
}

// Route (a), the disc. The cone from F to the virtual sphere (center L', angular radius
// beta = asin(rho/|L' - F|)) in polar coordinates (delta from the axis, azimuth phi). At a fixed
// phi the directions form a half-plane's fan; the fan's plane cuts the mirror's plane in a line
// and the disc in a chord, so the directions that pass the aperture are one interval of delta,
// found exactly. Over that interval (clipped to [0, beta] and to N.omega > 0) the integral of
// (N.omega) sin(delta) d delta is analytic. Only the azimuth is left to quadrature: a continuous
// function of phi with kinks where the interval's ends meet 0 or beta, done by adaptive Simpson
// to an absolute error tol * (pi sin^2 beta) -- the aperture's discontinuity is integrated
// exactly, never sampled. Fast paths, both exact identities: a trace of the cone on the plane
// wholly inside the disc (by a rigorous bound on the trace: |Q - Q0| <= s0 sin(beta)/cos(gamma +
// beta)) and the cone wholly above N's horizon give the point formula at L' (a uniform sphere's
// light on a plane wholly above it); a trace wholly outside gives 0.
// Precondition: the light sphere does not cross the mirror's plane (|(L - P).n| >= rho), so every
// direction of the cone that crosses the disc goes on to the virtual sphere; else route (b) is
// used at 100 x 200 nodes a half (~1e-3 of E in the penumbra, slow: 40000 point formulas). Checked
// against route (b) within 3e-4 of the patch E on discs (SizedLightExact.ConeQuadratureMatches...).
double circle_irradiance_sized_cone(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                                    glm::dvec3 P, glm::dvec3 n, double r, double R, double tol = 1e-9);

// Route (a) for a flat convex polygon (vertices V[0..count) in order, either winding, on the plane
// through P with unit normal n; the same std::array<dvec3, 16> as the polygon's PolygonVertices):
// the fan's chord is the line clipped by every edge's inner half-plane; the fast paths use the
// trace's bound against the nearest edge line. Precondition: |(L - P).n| >= rho.
double polygon_irradiance_sized_cone(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                                     glm::dvec3 P, glm::dvec3 n, const std::array<glm::dvec3, 16>& V,
                                     int count, double R, double tol = 1e-9);

// Route (b): E = Integral over the light sphere of Le max(m_x.(S_x - x)/|S_x - x|, 0) G(x, F) dA_x,
// G the point formula per unit intensity for a light at x (circle_irradiance_exact_at,
// sphere_irradiance_exact_at), S_x its reflection point, m_x the sphere's outward normal at x.
// Tensor rule: about the axis from L towards S_0 (the reflection point of the light's center; for
// the disc where F -> L' crosses its plane), n_polar Gauss-Legendre nodes in cos(theta) on each
// side of the visible cap's rim cos(theta) = rho/|S_0 - L| (where max(cos_e, 0) kinks), times
// n_azimuth midpoints in phi.
// The integrand is smooth for a sphere away from its shadow's edge (converges fast: 16 x 32 nodes
// give ~1e-7); the disc's aperture makes it discontinuous, so there the error falls only as
// 1/n (the check against route (a) uses 400 x 800 nodes).
double circle_irradiance_sized_surface(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                                       glm::dvec3 P, glm::dvec3 n, double r, double R, int n_polar,
                                       int n_azimuth);
double sphere_irradiance_sized_surface(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                                       glm::dvec3 C, double r, double R, int n_polar, int n_azimuth);
// The cylinder (cylinder.hpp: center C, unit axis, radius r, height h), its point formula
// cylinder_irradiance_exact_at, the axis towards the reflection point of the light's center on
// the infinite cylinder (the axis' center C where there is none). The rims cut the set of light
// points that reach F (|S_a| <= h/2), so in the rims' penumbra the error falls only as 1/n, as
// the disc's aperture does; its convergence on whole maps: tests/unit/test_cylinder_sized.cpp.
double cylinder_irradiance_sized_surface(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                                         glm::dvec3 C, glm::dvec3 axis, double r, double h, double R, int n_polar,
                                         int n_azimuth);

// Route (b) for any mirror o (scene.hpp) with its Fresnel factor taken per light point x, at x's
// own reflection point (reference/fresnel.hpp): the exact integral that the closed forms' model
// (the factor at the light's center, the centre path) approximates. The point formula is the
// kind's _exact_at (a polygon's too); the rule's axis as the kind's route (b) above.
double object_irradiance_sized_fresnel(const Object& o, glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, double rho,
                                       int n_polar, int n_azimuth);

}  // namespace srefl::ref
