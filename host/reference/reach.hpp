// Whether an object's reflection of a light can reach the floor at all (contract: a valid scene
// may hold objects that contribute nothing; `points` says why). Used by `points` and by the
// host-side culling of the floor pass.
#pragma once
#include "scene.hpp"

#include <glm/vec2.hpp>
#include <string>
#include <vector>

namespace srefl::ref {

struct Reach {
    bool reflects = true;
    std::string reason;  // why not, when !reflects
};

// Geometry only (reflectance and intensity do not enter).
// Disc: the light must be above the floor and off the disc's plane, and some reflected ray must
// go down: rays leave from Q away from L', so one goes down iff the disc's lowest point is
// below L' (for the paper's horizontal disc: iff yl < d). Sphere: the light above the floor.
// Polygon: as the disc (its lowest vertex below L'), and some of it above the floor. Cylinder:
// the light farther from the axis than r (else it sees only the inside) and the cylinder not
// wholly under the floor.
// The one decision (issue 16), made in double on the host; every path (the floor and view passes'
// culling, the splat pass, the --cpu reference maps and tracer, points) follows it.
Reach reflection_reach(const Light& light, const Object& object);
bool reflects(const Light& light, const Object& object);  // reflection_reach(...).reflects, no reason

// Whether the patch can touch the floor rectangle [x0, x1] x [z0, z1] (host-side culling of a
// floor map, issue 6). Conservative: false only when the patch's bounding box, grown by 1 % and
// by `margin`, misses the rectangle. Disc: the projection of its rim from L' (an ellipse, or the
// paper's circle) where every rim ray goes down; unbounded patches always may. Sphere: the exact
// reflection has no edge (always may); the paper's model is its tangency disc's bounded conic.
// Polygon: its patch polygon where bounded (else may). Cylinder (any method: both are exact):
// the patch is bounded along the axis (reach.cpp, cylinder_may_touch), not across it.
bool patch_may_touch(const Light& light, const Object& object, bool paper_model, double x0, double z0,
                     double x1, double z1, double margin);

// The one bound of a patch behind patch_may_touch and the footprint (footprint.hpp): floor
// points (x, z) whose convex hull, grown by patch_outline_growth, contains every floor point the
// term lights. Disc: the images from L' of the 64 corners of the polygon circumscribing its rim (from the 8 corners of the cube of side 2 rho
// about L' for a light with a size); the paper's sphere: its tangency disc's; polygon (point
// light): its patch's corners. false (points empty) where the patch is unbounded or not bounded
// here: the exact sphere, a cylinder, a sized light over a polygon, a rim ray that goes up.
bool patch_outline(const Light& light, const Object& object, bool paper_model, std::vector<glm::dvec2>& points);
// How far beyond the points' hull a pass should grow it: 1 % of their extent (room for rounding;
// the hull itself holds the patch) plus margin (scene units).
double patch_outline_growth(const std::vector<glm::dvec2>& points, double margin);

}  // namespace srefl::ref
