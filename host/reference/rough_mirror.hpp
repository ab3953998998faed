// The rough (microfacet) mirror's exact reflected irradiance in double precision (docs/physics.md
// "Rough mirrors"): GGX (Trowbridge-Reitz) normals of width alpha, Smith's height-correlated
// masking-shadowing, the object's Fresnel at the angle between the incident direction and the
// microfacet normal. The integral over the mirror's surface, by quadrature concentrated at the
// perfect mirror's reflection point. The photon tracer (photon_tracer.hpp) is the independent route.
#pragma once
#include "scene.hpp"

#include <glm/vec3.hpp>

namespace srefl::ref {

// D(h) = alpha^2 / (pi ((n.h)^2 alpha^2 + |n x h|^2)^2): the GGX density of microfacet normals
// per unit solid angle, projected (its integral of (n.h) over the hemisphere is 1). Written with
// sin^2 = |n x h|^2 (passed in), not 1 - (n.h)^2, which would cancel for alpha -> 0.
double ggx_distribution(double alpha, double cos_h, double sin2_h);

// Lambda(w) = (-1 + sqrt(1 + alpha^2 tan^2 theta))/2, written as x/(2 (1 + sqrt(1 + x))) with
// x = alpha^2 tan^2 theta (no cancellation for small x); cos_theta > 0.
double ggx_lambda(double alpha, double cos_theta);

// G2 = 1 / (1 + Lambda(wi) + Lambda(wo)): Smith's height-correlated masking-shadowing.
double ggx_g2(double alpha, double cos_i, double cos_o);

// G1(w) = 1 / (1 + Lambda(w)).
double ggx_g1(double alpha, double cos_theta);

// The Fresnel factor F(wi.h) of a rough mirror: the one place where a Fresnel law plugs in. Today
// the object's constant reflectance (contract: without "fresnel").
double rough_fresnel(const Object& o, double cos_ih);

// The integrand of the irradiance integral at mirror point S with the surface normal n (outward
// for a sphere or a cylinder; either side for a disc or a polygon, which mirror both faces):
// f I (n.wi)/|L - S|^2 (n.wo) max(0, N.(S - x)/|S - x|)/|S - x|^2, with
// f (n.wi)(n.wo) = F D G2 / 4. Zero where wi or wo is behind the face.
// emitter: zero for a point light of intensity I; else the unit outward normal of a Lambertian
// emitter at L (a patch of a light sphere), whose intensity toward S is I max(0, emitter.(S - L))/|S - L|.
double rough_integrand(const Object& o, glm::dvec3 S, glm::dvec3 n, glm::dvec3 L, double I, glm::dvec3 x,
                       glm::dvec3 N, glm::dvec3 emitter = glm::dvec3(0.0));

// Whether a path L -> S -> x is blocked by another object (the occlusion test per quadrature node).
struct RoughBlockers {
    const Scene* scene = nullptr;  // null: no occlusion
    size_t self = 0;               // the mirror's index in scene->objects
};

// E [W/m^2] at receiver x (unit normal N, its front side) from object o (roughness > 0) lit by a
// point light L of intensity I: the integral over the mirror's surface. Gauss-Legendre on nodes
// concentrated at the perfect mirror's reflection point (x = w tan t in each coordinate, w the
// lobe's width on the surface: 2 alpha / (1/|L - S| + 1/|S - x|) on a flat mirror, alpha /
// (1/r + (1/|L - S| + 1/|S - x|)/2) across a curved one). Disc and polygon: rows of the outline
// (split where a vertex or the reflection point lies, the disc's rim rows in the variable that
// removes the square root); sphere: geodesic polar coordinates about the reflection point;
// cylinder: arc length by axial position. `nodes` Gauss nodes per coordinate and piece; the
// error at the default is stated in docs/physics.md and held by tests/unit/test_rough_mirror.cpp.
// A light with a size (rho > 0: a sphere of radiance I/(pi rho^2) about L): the integral over its
// surface too, light_nodes Gauss nodes in cos(polar) a hemisphere by 2 light_nodes azimuths, each patch a
// Lambertian emitter taken as a point source (its own lobe concentration). The photon tracer's
// sized-light photons are the independent route (tests/unit/test_rough_mirror.cpp).
constexpr int kRoughNodes = 24;
constexpr int kRoughLightNodes = 6;
double rough_irradiance(const Object& o, glm::dvec3 L, double I, glm::dvec3 x, glm::dvec3 N,
                        int nodes = kRoughNodes, RoughBlockers blockers = {}, double rho = 0.0,
                        int light_nodes = kRoughLightNodes);

}  // namespace srefl::ref
