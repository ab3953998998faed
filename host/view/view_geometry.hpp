// The camera view's geometry, GL-free: its origin, clip matrix, floor quad, the part of the floor
// it sees and its pixels' footprints on the floor; and its exposure.
//
// The camera (scene.camera): a pinhole at `position` looking at `target`, up +y (a camera looking
// straight up or down takes +x as its right: ref::camera_frame), vertical field of view fov_deg,
// aspect width/height: glm's lookAt and perspective. Pixel (i, j), row j = 0 at the top, sees NDC x = (2 (i + 0.5)/W - 1),
// y = (1 - 2 (j + 0.5)/H).
#pragma once
#include "floor_grid.hpp"
#include "scene.hpp"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <optional>

namespace srefl {

// An exposure that maps the brightest floor point under a light to x = 2 on the Reinhard curve
// (display 0.67): 2 / (albedo/pi * max_k I_k / y_k^2). 1 when no light is above the floor.
double auto_exposure(const Scene& scene);

// Clip from world coordinates relative to `origin`, as the view draws them (see the top).
glm::dmat4 view_clip_matrix(const Camera& camera, glm::dvec3 origin, int width, int height);

// The part of the floor square [-half, half]^2 (relative to the view's origin) the camera sees, as
// a rectangle for culling the reflection terms (cull's extent): the bounding box of a 129 x 129
// grid of the square's points inside the frustum, grown by one grid step. nullopt when fewer
// than 16 grid points are inside (a grazing view: too little to tell; cull nothing by view).
std::optional<FloorGrid> visible_floor(const glm::dmat4& clip, double half);

// The longest pixel footprint, length over width (|longer step|^2 / |Fx x Fy|, the steps of the
// floor point between neighbouring pixels), over the floor square [-half, half]^2 (relative to the
// view's origin) as a width x height view sees it: sampled at 65 x 65 window points, borders
// included, with exact steps (central differences of the rays' hits, 1e-3 pixel). 0 where the
// view sees no floor, infinity where a sample's pixel reaches past the horizon. The view splits
// footprints where it exceeds kFootprintStripAspect / 1.25 (view_splits_footprints; the margin
// is for the footprints between the samples).
double view_footprint_aspect(const glm::dmat4& clip, double half, int width, int height);

// The view's floor quad, [-half, half]^2 about the view's origin: half = 50 beyond every object
// and light.
double view_floor_half(const Scene& scene, glm::dvec3 origin);

// Whether the view of `scene` at width x height splits its pixels' footprints
// (FloorVariant::footprint_strips): view_footprint_aspect of its floor quad over
// kFootprintStripAspect / 1.25.
bool view_splits_footprints(const Scene& scene, int width, int height);

// The origin the view's floor shader works relative to: the objects' centroid on y = 0 (the
// lights' when there are no objects).
glm::dvec3 view_origin(const Scene& scene);

// The floor length of one pixel of a view `height` pixels high at floor point F = (x, z), seen
// from the camera: |F - eye| times the pixel's angle, stretched by 1/sin(elevation) =
// |F - eye|/eye.y along the view ray (the longest way).
double pixel_floor_size(glm::dvec2 F, const Camera& camera, int height);

}  // namespace srefl
