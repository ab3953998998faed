// Which objects can block which terms (docs/physics.md "Occlusion"), decided on the host before
// composing the floor shader, so that the shader compiles the segment tests of those pairs only
// and none where no object can block another. GL-free.
#pragma once
#include "scene.hpp"

namespace srefl {

// Whether `blocker` can meet a path L -> S -> F of the term (light, mirror) for some floor point F
// in [x0, x1] x [z0, z1] (y = 0). Conservative (false only where it cannot): S lies in the
// mirror's bounding sphere (M, rm), so L-S lies within t rm of (1 - t) L + t M, and S-F within
// (1 - t) rm of the rectangle (1 - t) M + t [x0, x1] x [z0, z1]; the blocker's bounding sphere
// (B, rb) is tested against both by minimizing the (convex in t) signed distance. The light is
// its center (a sized light's paths are tested from there).
bool blocker_may_meet_term(const Light& light, const Object& mirror, const Object& blocker, double x0, double z0,
                           double x1, double z1);

// Whether the ball (B, rb) meets the points (1 - t) S + t F, S in the ball (M, rm), F in the floor
// rectangle [x0, x1] x [z0, z1], t in [0, 1] (a mirror's paths to the floor; a sized light's rays).
bool ball_meets_floor_fan(glm::dvec3 B, double rb, glm::dvec3 M, double rm, double x0, double z0, double x1, double z1);

// The bounding sphere's radius of an object around its center (a cylinder's half-diagonal).
double bounding_radius(const Object& o);

// Whether any (light, mirror, blocker) triple of the scene may block, over that rectangle; false
// when scene.occlusion is off or there are fewer than two objects.
bool scene_may_occlude(const Scene& scene, double x0, double z0, double x1, double z1);

}  // namespace srefl
