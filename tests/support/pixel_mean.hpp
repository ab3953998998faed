// The mean of f over pixel (i, j) of a floor grid by k x k midpoint sub-samples (docs/physics.md
// "Measuring error"): the brute-force pixel mean the maps are checked against
// (tests/unit/test_floor_map.cpp, tests/unit/test_photon_tracer.cpp). f takes the floor point
// (x, 0, z) and returns E there.
#pragma once
#include "floor_grid.hpp"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace srefl::test {

template <class Irradiance>
double pixel_mean(const FloorGrid& g, int i, int j, int k, Irradiance&& f) {
    double sum = 0.0;
    for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a) {
            const glm::dvec2 xz = g.at(i + (a + 0.5) / k, j + (b + 0.5) / k);
            sum += f(glm::dvec3(xz.x, 0.0, xz.y));
        }
    return sum / (k * k);
}

}  // namespace srefl::test
