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

// circle_irradiance_sized (sized_light.hpp) with the pixel's blur: in the cone's gnomonic chart
// the light's cap (radius tan(beta); 0 for a point) and the pixel's footprint carried into the
// chart across the rim (mirror_footprint_width towards (nu + t w)/k, disc_rim_gnomonic's nu, k and
// t = -nu.xi) add in quadrature, h^2 = tan^2(beta) + p_n^2; the light's weight is diluted by the
// blur (its slope times tan^2(beta)/h^2, which keeps the mean shift; its radial term times the
// square of that share). The blur along the rim (h_t^2 = tan^2(beta) + p_t^2) moves the rim by
// (h_t^2 - h^2)/(8 rc): the rim's bend x^2/(2 rc) averaged over the blur's variance along it,
// beyond what the lens of radius h counts. Fast paths on the trace's semi-major axis plus the
// pixel's widths in quadrature. A point light or a trace narrower than the pixel (the pixel
// dominates; radius 1e-7 then draws the point light's map), and the fallbacks of
// circle_irradiance_sized (a light far larger than the disc, a rim point behind the chart): the
// lens of the trace's support circle in the mirror's plane with the pixel's width in quadrature,
// the same bend term with r, and under h = r/50 the rim as straight (halfplane_disc_fraction). Fx = Fy = 0, rho > 0 is circle_irradiance_sized but for its fast paths' radius.
double circle_irradiance_filtered(glm::dvec3 F, glm::dvec3 N, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double I,
                                  double rho, glm::dvec3 P, glm::dvec3 n, double r, double R);

// polygon_irradiance_sized with the blur whose support towards each edge's inward normal u is
// h = sqrt(h_light^2 + mirror_footprint_width^2), h_light the support of the light's trace
// (cone_trace_ellipse): both squared supports are quadratic forms in u, so the blur is one ellipse
// (the forms' sum S) about the trace's center. One edge across it: the half-plane's share of the
// disc of radius h; two or more (a corner within the blur): S = A A^T (Cholesky), A^-1 takes the
// ellipse to the unit disc and the outline to a convex polygon, disc_polygon_overlap the share.
// The light's linear weight pulls on the moment by A^-1 S_light g (the light's share of an
// offset, exact for Gaussians). Fx = Fy = 0 is polygon_irradiance_sized (to rounding:
// FilteredPolygonCorner.NoFootprintIsTheSizedForm).
double polygon_irradiance_filtered(glm::dvec3 F, glm::dvec3 N, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double I,
                                   double rho, glm::dvec3 P, glm::dvec3 n, const std::array<glm::dvec3, 16>& V,
                                   int count, double R);

// The paper's sphere (the tangency disc as a flat mirror, sphere_irradiance_paper) through
// circle_irradiance_filtered on the floor (N = (0, 1, 0)).
double sphere_irradiance_paper_filtered(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec3 L, double I, double rho,
                                        glm::dvec3 C, double r, double R);

}  // namespace srefl::ref
