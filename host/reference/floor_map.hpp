// The CPU twin of the floor shader (glsl/floor/): E at a floor point, summed over every light and
// object, and the floor map of pixel means, in double precision.
#pragma once
#include "floor_grid.hpp"
#include "method.hpp"
#include "scene.hpp"

namespace srefl::ref {

// Pixel means (contract: "A pixel holds the mean over its area"): E on a (kBaseSubsamples+1)^2
// lattice spanning the pixel, corners and borders included, averaged by the trapezoidal rule
// (second order, like the midpoint rule, for smooth E). Where the number of nonzero light x
// object terms, or which terms they are, varies over the lattice the pixel holds an edge (of any term: a disc's edge inside
// a sphere's light too), and the mean of a kEdgeSubsamples^2 midpoint grid replaces it. The lattice reaches the pixel's border, so an edge that only clips a corner is
// still seen (a midpoint grid misses those: 1e-3 of error at 32x32 pixels, measured). Same rule,
// same points as glsl/floor/map.frag.glsl, so GPU and CPU maps of point lights differ only by
// float32 rounding (lights with a size: the GPU's closed forms against the exact integral).
// Measured against 64x64 brute-force point samples (tests/unit/test_floor_map.cpp): see there.
constexpr int kBaseSubsamples = 4;
constexpr int kEdgeSubsamples = 32;

// E(F) [W/m^2] reflected onto floor point F = (x, 0, z) by every object, from every light.
// A light with a size (radius > 0; sized_light_exact.hpp): exact, the disc by the cone route
// (to 1e-9), the sphere by the surface integral at 12 x 24 nodes a half (to 2.3e-3 at
// rho/D = 0.3, 6e-4 at 0.1, measured in test_sized_light_exact.cpp), the cylinder by the surface
// integral at 16 x 32 (its rims cut the light: see test_cylinder_sized.cpp); paper, the disc's closed
// form (sized_light.hpp), the sphere's tangency disc through the same, the cylinder the GPU's form
// (cylinder_irradiance_sized). Radius 0: unchanged.
// Method::splat has no per-point form; it is evaluated as Method::exact here. Polygons:
// Method::paper is the patch polygon of the vertices' images (exact for a flat mirror) where it is
// bounded, the exact test where not. Cylinders: every method is exact for a point light (the paper
// has none); a light with a size: see above.
// floor_irradiance is receiver_irradiance's floor form, y = 0 and N = (0, 1, 0), without the
// inside test: the floor map (GPU and CPU alike) does not look for objects that dip into the
// floor (a sphere whose center is lower than its radius); elsewhere the two are the same.
// With scene.occlusion, every method but paper drops a term whose path L -> S -> F another object
// blocks (occlusion.hpp; docs/physics.md "Occlusion"); a blocked term counts as unlit for the
// pixel's edge test, so a shadow's edge gets the fine grid too.
double floor_irradiance(const Scene& scene, Method method, glm::dvec3 F);

// E [W/m^2] at a receiver on any surface: the point F with unit normal N (its front side), every
// light's reflection off every object (docs/physics.md, "Any receiver"). Front side only (light
// from behind counts 0), and 0 for F inside an object (a sphere: |F - C| < r). The same methods
// as floor_irradiance: the horizontal disc's paper form is eq. 2-3 on the horizontal plane
// through F (circle_irradiance_paper_at), the sphere's paper model its tangency disc seen from F.
// `srefl probe --cpu` prints it.
double receiver_irradiance(const Scene& scene, Method method, glm::dvec3 F, glm::dvec3 N);

// The term of light `light` and cylinder scene.objects[k] with a concave face (side inner or both;
// docs/physics.md "Concave faces") at the receiver (F, N): its outer face's term where it has one,
// plus every inner path's, each blocked as the scene's occlusion says (its own wall included);
// lit_paths (if given): how many paths light F (the map's edge test sees a fold by it).
double cylinder_faces_term(const Scene& scene, size_t k, const Light& light, Method method, glm::dvec3 F,
                           glm::dvec3 N, int* lit_paths = nullptr);
// The same for a cone with a concave face (reference/cone_faces.hpp).
double cone_faces_term(const Scene& scene, size_t k, const Light& light, Method method, glm::dvec3 F, glm::dvec3 N,
                       int* lit_paths = nullptr);

// The map of pixel means of floor_irradiance over the grid (both cores).
Image floor_map(const Scene& scene, Method method, const FloorGrid& grid);

}  // namespace srefl::ref
