// The footprint of a light x object term on the floor (issue 15): a convex polygon that contains
// every floor point where the term is nonzero, so a pass can rasterize the term over it alone
// (additively, as deferred renderers draw light volumes) and fragments outside pay nothing.
// Double precision, GL-free: the host computes it once per light x object and frame.
#pragma once
#include "scene.hpp"

#include <glm/vec2.hpp>
#include <optional>
#include <vector>

namespace srefl::ref {

// The footprint's corners (x, z) on the floor, counter-clockwise seen from above (+y), in scene
// units: the convex hull of ref::patch_outline's points (reach.hpp, the one bound of a patch),
// grown by patch_outline_growth(points, margin) (a square of that half-side about every point,
// which holds the disc of that radius). margin [scene units]: what a pass adds beyond the lit
// region, e.g. one pixel's floor size for a filtered edge or the map's sub-sample reach.
// nullopt where the patch is not bounded (patch_outline false): the term takes the full floor.
std::optional<std::vector<glm::dvec2>> patch_footprint(const Light& light, const Object& object, bool paper_model,
                                                       double margin);

// The convex hull of points, counter-clockwise seen from above (x right, z down the screen of a
// floor map: the turn (b - a) x (c - a) = (b.x - a.x)(c.y - a.y) - (b.y - a.y)(c.x - a.x) > 0).
// Collinear points are dropped.
std::vector<glm::dvec2> convex_hull(std::vector<glm::dvec2> points);

// Whether p lies in the convex polygon (convex_hull's order), its border included.
bool convex_polygon_contains(const std::vector<glm::dvec2>& polygon, glm::dvec2 p);

}  // namespace srefl::ref
