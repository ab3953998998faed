// Independent checks of the double-precision reference for the stability catalog (issue 5):
// the exact irradiance again in long double (64-bit significand: 11 more bits than double), and
// the paper's literal forms against the stable ones, in the precision a shader has.
#pragma once
#include "floor_grid.hpp"
#include "scene.hpp"

#include <glm/vec3.hpp>

namespace srefl::stability {

// E(F) of the exact model (docs/physics.md), every light and object, in long double. Written apart
// from host/reference: discs and polygons by the inverse test, the reflection point of spheres and
// cylinders by bisection on the in-plane problem (not Illinois/Halley) to the last bit of long
// double, then Coddington (sphere) or the cylinder's formula. With scene.occlusion a term is dropped
// where another object meets L-S or S-F (long-double segment tests; touching does not block; a
// light with a size is tested from its center), as host/reference/occlusion.hpp does. A light
// with a size: for discs and polygons the library's closed forms (ref::circle_irradiance_sized,
// ref::polygon_irradiance_sized) in long double; for spheres and cylinders the point formula at
// the light's center (their closed form, sized_light.hpp). Where the closed form is itself the
// approximation this checks its rounding, not its model: PointError::closed_vs_exact is that.
// Terms follow the host's one reach decision (ref::reflects).
long double precise_irradiance(const Scene& scene, glm::dvec3 F);

// The double reference's sum of the same formulas precise_irradiance evaluates: for point lights
// the terms of ref::floor_irradiance (Method::exact), for lights with a size the closed forms
// (ref::circle_irradiance_sized, ref::polygon_irradiance_sized; spheres and cylinders at the
// light's center), with ref::term_blocked for occlusion.
double closed_form_irradiance(const Scene& scene, glm::dvec3 F);

bool has_sized_light(const Scene& scene);

struct PointError {
    double rel_l1 = 0.0;   // sum |E - E_precise| / sum E_precise over the points
    double rel_max = 0.0;  // max |E - E_precise| / max E_precise
    bool finite = true;
    // Lights with a size: the closed forms (closed_form_irradiance) against the exact integral
    // (ref::floor_irradiance, Method::exact), rel-L1 in double; -1 without a sized light.
    double closed_vs_exact = -1.0;
};

// The double reference against precise_irradiance at the grid's pixel centers: ref::floor_irradiance
// (Method::exact) for point lights, closed_form_irradiance where a light has a size (and then
// closed_vs_exact).
PointError double_vs_long_double(const Scene& scene, const FloorGrid& grid);

// The circle's two per-fragment tests run in float32 the way a shader runs them (positions made
// relative to the grid's center in double, then rounded to float): the paper's forward form
// (patch center and radius from h, eq. 2-3) and the inverse form (srefl_disc_coverage). Each
// returns the fraction of the grid's pixel centers (sub-sampled k x k) that it classifies
// differently from the double-precision inverse test, over the number the reference lights:
// 0 is perfect, 1 means the patch's area is wholly wrong. Horizontal discs only, first light.
struct CoverageError {
    double forward = 0.0;
    double inverse = 0.0;
};
CoverageError circle_coverage_float32(const Scene& scene, const FloorGrid& grid, int k = 2);

// Tangent points from the light to the sphere in the plane of L, C and the vertical (the paper's
// plane z = 0), by the paper's slope form (eq. 8 as printed, r = 1 by scaling), the corrected
// slope form (docs/physics.md errata), and the vector form (ref::sphere_tangent_points), each against
// the vector form in long double: max distance of a tangent point from the true one, over r.
// Infinity where a form gives no point (a NaN or infinite slope: the vertical tangent at |X| = r,
// or eq. 8's negative square root).
struct TangentError {
    double paper_slopes, slopes, vectors;
};
TangentError tangent_forms(glm::dvec3 L, glm::dvec3 C, double r);

}  // namespace srefl::stability
