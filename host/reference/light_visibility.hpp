// Soft shadows of the direct light of a light with a size (docs/physics.md "Occlusion" and
// "Lights with a size"): the fraction of the light sphere, seen from the receiver F, that one
// blocker leaves visible; the view's direct irradiance is the point formula at the light's center
// times the product over blockers. Each has a GLSL twin in glsl/lib/ (srefl_<name>) with the same
// parameters in the same order. Their error against a quadrature over the light's visible
// directions (cosine-weighted, each direction's ray tested against the blocker exactly) is
// measured in tests/unit/test_light_visibility.cpp, which prints the tables. A cylinder has no
// closed form here: the view shadows it hard, from the light's center (segment_meets_cylinder).
#pragma once
#include <glm/vec3.hpp>

#include <array>

namespace srefl::ref {

// A blocking sphere (C, r): 1 - the overlap of the discs the light and the blocker subtend seen
// from F, in the plane across the light's direction (orthographic): radii rho/|L - F| and
// r/|C - F|, centers |u x w|/(|u| |w|) apart, by disc_overlap_fraction; right to second order in
// the angles, no trigonometry (the float32 twin's reason). 1 where the blocker's center is
// farther from F than the light's, behind F, or F is inside it.
// Measured (LightVisibility.SphereErrorTable, floor points across the penumbra, light 2 over
// the floor, blocker halfway: mean |error| / max |error|; the max at 1e-2 is the quadrature grid's):
//   rho/|L - F|   1e-2            3e-2            0.1             0.3
//   r = rho       2.3e-5/1.1e-4   1.7e-4/7.8e-4   1.9e-3/7.3e-3   2.4e-2/4.0e-2
//   r = 3 rho     8.2e-5/6.5e-4   7.1e-4/4.9e-3   6.5e-3/2.1e-2
// The error grows as (angle)^2: the orthographic view's foreshortening of the blocker's cap and
// the cosine across the light. Float32 against this twin: <= 3.1e-6 (DirectShadows_GL).
double sphere_light_visibility(glm::dvec3 F, glm::dvec3 L, double rho, glm::dvec3 C, double r);

// A blocking disc (P, n, r): the cone from F to the light sphere cut by the disc's plane, as
// circle_irradiance_sized's trace (the ellipse's support circle towards the rim about Q0, where
// F -> L crosses the plane), 1 - its overlap with the disc. 1 where F and L are on one side.
// Measured (LightVisibility.DiscErrorTable, as the sphere's; r = 0.3):
//   rho/|L - F|   1e-2            3e-2            0.1             0.3
//   horizontal    3.0e-5/6.4e-4   1.9e-4/2.0e-3   9.6e-4/6.9e-3   6.6e-3/2.3e-2
//   tilted 22 deg 4.1e-5/8.5e-4   4.1e-4/5.7e-3   3.3e-3/2.1e-2   1.9e-2/7.5e-2
// (the tilted trace's shift from Q0, O(beta^2), moves the penumbra).
double disc_light_visibility(glm::dvec3 F, glm::dvec3 L, double rho, glm::dvec3 P, glm::dvec3 n, double r);

// A blocking convex polygon (vertices V[0..count) on the plane through P with unit normal n): the
// cone's trace on the plane (polygon_cone_trace, exact) clipped as polygon_irradiance_sized clips
// it (polygon_edge_cover, polygon_trace_share: a corner within the trace exactly), the light's
// directions weighted by their solid angle per unit area, |n.D|/|D|^3, linear about the trace's
// center; 1 - the covered share.
// Measured (LightVisibility.PolygonErrorTable, a square of side 0.6 halfway, along a line through
// an edge's middle; along the diagonal through a corner's shadow): rho/|L - F| 1e-2:
// 3.8e-6/7.9e-5; 7.2e-5/6.7e-4, 3e-2: 1.4e-4/1.8e-3; 3.1e-4/1.8e-3, 0.1: 1.1e-3/6.1e-3;
// 1.0e-3/5.0e-3. Before (the support circle about Q0, the per-edge losses summed): the edge
// 2.9e-5/6.0e-4, 2.1e-4/1.9e-3, 1.1e-3/7.1e-3; the corner 3.0e-2/0.26 at each (a quarter of the
// light lost at the corner).
double polygon_light_visibility(glm::dvec3 F, glm::dvec3 L, double rho, glm::dvec3 P, glm::dvec3 n,
                                const std::array<glm::dvec3, 16>& V, int count);

}  // namespace srefl::ref
