// A receiver: a point on any surface and the unit normal of its front side (docs/physics.md,
// "Any receiver"; `srefl probe`). The floor's receivers are (x, 0, z) with normal (0, 1, 0).
#pragma once
#include <glm/vec3.hpp>

namespace srefl {

struct Receiver {
    glm::dvec3 point;
    glm::dvec3 normal;  // unit
};

}  // namespace srefl
