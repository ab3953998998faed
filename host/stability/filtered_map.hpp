// The double twin of the real-time map pass with filtered edges (MapPassOptions{subsamples = 1,
// filtered_edges}; docs/physics.md "Filtered edges"), for the stability catalog's cases that set
// "filter": one evaluation at each pixel's center, the flat mirrors' edges blurred over the grid
// cell (the footprint steps Fx = (dx, 0, 0), Fy = (0, 0, dz), as glsl/floor/map.frag.glsl hands
// them on), every term the GPU's: discs ref::circle_irradiance_filtered and polygons
// ref::polygon_irradiance_filtered under both methods (with the light's radius); spheres under
// paper ref::sphere_irradiance_paper_filtered at the light's center (radius 0, as the floor pass
// composes it), under exact the exact field, which has no edge to filter (the point formula at the
// light's center for a light with a size, the sphere's closed form); cylinders the exact form.
// Terms follow the host's one reach decision (ref::reflects) and, with scene.occlusion, the
// exact method drops a blocked term (ref::term_blocked from the light's center), as the
// reference's floor map does.
#pragma once
#include "floor_grid.hpp"
#include "method.hpp"
#include "scene.hpp"

#include <glm/vec3.hpp>

namespace srefl::stability {

// E [W/m^2] of the pixel centered on floor point F whose floor steps are Fx, Fy.
double filtered_irradiance(const Scene& scene, Method method, glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy);

// The map of filtered_irradiance at the grid's pixel centers (both cores).
Image filtered_map(const Scene& scene, Method method, const FloorGrid& grid);

}  // namespace srefl::stability
