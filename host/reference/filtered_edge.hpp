// The real-time pass's filtered patch edges (docs/physics.md, "Filtered edges"): a pixel's E at
// its center with the flat mirrors' aperture edge blurred over the pixel's footprint on the floor,
// carried onto the mirror's plane by the projection from the virtual light, in quadrature with
// the light's own trace. Each has a GLSL twin in glsl/lib/ (srefl_<name>) with the same
// parameters in the same order. Measured against the floor map's pixel means in
// tests/gl/test_filtered_edge.cpp.
#pragma once
#include <glm/vec3.hpp>

#include <array>

namespace srefl::ref {

// The width h [m] along the in-plane unit direction u of a flat mirror's plane (unit normal n) of
// the pixel footprint Fx, Fy (the floor-position steps of one pixel along the screen's x and y)
// carried onto the plane from the virtual light: v = L' - F, a = (L - P).n, b = (F - P).n (a b > 0).
// Q0 = F + s v, s = b/(a + b), moves by dQ = (1 - s) dF + v a (dF.n)/(a + b)^2; h is the radius of
// the uniform disc whose projection on u has the box's variance: h^2 = ((dQx.u)^2 + (dQy.u)^2)/3.
double mirror_footprint_width(glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 v, glm::dvec3 n, double a, double b,
                              glm::dvec3 u);

// The support-circle model (the light's trace as the circle of the ellipse's support radius
// towards the rim about Q0, uniform weight; circle_irradiance_sized used it before its gnomonic
// chart, docs/physics.md "Lights with a size", and the chart is not applied here yet) with the
// trace's radius towards the rim h = sqrt(h_light^2 + mirror_footprint_width^2): the light's trace (0 for rho = 0) and the
// pixel's footprint in quadrature. The blur along the rim (radius h_t, the same sum along
// t = n x u) moves the disc's distance by (h_t^2 - h^2)/(8 r): the rim's bend x^2/(2 r) averaged over
// the blur's variance along it, beyond what the lens of radius h counts. Under h = r/50 the rim is taken as straight
// (halfplane_disc_fraction of r - |Q0 - P|, off by under h/(3 pi r) of the pixel): in float the
// lens's segment of the mirror disc is a difference of near-equal terms. Fx = Fy = 0, rho > 0 is
// that model's sized form (off the exact integral by up to 6.6e-3 rel-L1 at rho/|L - P| = 0.3).
double circle_irradiance_filtered(glm::dvec3 F, glm::dvec3 N, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double I,
                                  double rho, glm::dvec3 P, glm::dvec3 n, double r, double R);

// polygon_irradiance_sized with each edge's radius h = sqrt(h_light^2 + mirror_footprint_width^2)
// along the edge's inward normal. Fx = Fy = 0 is polygon_irradiance_sized.
double polygon_irradiance_filtered(glm::dvec3 F, glm::dvec3 N, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double I,
                                   double rho, glm::dvec3 P, glm::dvec3 n, const std::array<glm::dvec3, 16>& V,
                                   int count, double R);

// The paper's sphere (the tangency disc as a flat mirror, sphere_irradiance_paper) through
// circle_irradiance_filtered on the floor (N = (0, 1, 0)).
double sphere_irradiance_paper_filtered(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double I, double rho,
                                        glm::dvec3 C, double r, double R);

}  // namespace srefl::ref
