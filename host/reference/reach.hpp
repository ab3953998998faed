// Whether an object's reflection of a light can reach the floor at all (contract: a valid scene
// may hold objects that contribute nothing; `points` says why). Used by `points` and by the
// host-side culling of the floor pass.
#pragma once
#include "scene.hpp"

#include <string>

namespace srefl::ref {

struct Reach {
    bool reflects = true;
    std::string reason;  // why not, when !reflects
};

// Geometry only (reflectance and intensity do not enter).
// Disc: the light must be above the floor and off the disc's plane, and some reflected ray must
// go down: rays leave from Q away from L', so one goes down iff the disc's lowest point is
// below L' (for the paper's horizontal disc: iff yl < d). Sphere: the light above the floor.
Reach reflection_reach(const Light& light, const Object& object);

}  // namespace srefl::ref
