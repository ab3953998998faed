// Where the ray from the light L through mirror point Q lands on the floor y = 0 after the mirror
// of unit normal n there, by the law of reflection (not through the virtual light): the brute
// force the characteristic points are checked against (tests/unit/test_circle_reference.cpp,
// tests/cli/test_points.cpp). (0, 1, 0), off the floor, when the reflected ray does not go down.
#pragma once
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace srefl::test {

inline glm::dvec3 mirror_landing(glm::dvec3 L, glm::dvec3 Q, glm::dvec3 n) {
    const glm::dvec3 d = glm::normalize(Q - L);
    const glm::dvec3 out = d - 2.0 * glm::dot(d, n) * n;
    if (out.y >= 0.0) return {0, 1, 0};
    return Q + out * (Q.y / -out.y);
}

}  // namespace srefl::test
