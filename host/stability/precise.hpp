// Independent checks of the double-precision reference for the stability catalog (issue 5):
// the exact irradiance again in long double (64-bit significand: 11 more bits than double), and
// the paper's literal forms against the stable ones, in the precision a shader has.
#pragma once
#include "floor_grid.hpp"
#include "scene.hpp"

#include <glm/vec3.hpp>

namespace srefl::stability {

// E(F) of the exact model (docs/physics.md), every light and object, in long double. Written apart
// from host/reference: the disc by the inverse test, the sphere's reflection point by bisection
// (not Illinois) to the last bit of long double, then Coddington.
long double precise_irradiance(const Scene& scene, glm::dvec3 F);

struct PointError {
    double rel_l1 = 0.0;   // sum |E - E_precise| / sum E_precise over the points
    double rel_max = 0.0;  // max |E - E_precise| / max E_precise
    bool finite = true;
};

// ref::floor_irradiance (double, Method::exact) against precise_irradiance at the grid's pixel
// centers.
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
