// The sphere tests' random scene (tests/unit/test_sphere_reference.cpp, the GLSL's float32 test
// tests/gl/test_sphere_exact_glsl.cpp): r in [0.1, 1.1], the sphere 0.05..3.05 above the floor,
// the light in a cube of +-3 r around the center, outside the sphere by >= 1 %, above the floor.
// Draws the same scenes from the same generator state in every test that uses it.
#pragma once
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <random>

namespace srefl::test {

struct RandomSphereScene {
    glm::dvec3 L, C;
    double r;
};

inline RandomSphereScene random_sphere_scene(std::mt19937_64& g) {
    std::uniform_real_distribution<double> U(0.0, 1.0);
    RandomSphereScene s;
    s.r = 0.1 + U(g);
    s.C = {2 * U(g) - 1, s.r + 0.05 + 3 * U(g), 2 * U(g) - 1};
    do {
        s.L = s.C + glm::dvec3(6 * U(g) - 3, 6 * U(g) - 3, 6 * U(g) - 3) * s.r;
    } while (glm::length(s.L - s.C) <= 1.01 * s.r || s.L.y <= 0.01);
    return s;
}

}  // namespace srefl::test
