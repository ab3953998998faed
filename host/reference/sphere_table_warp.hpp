// The warp of a tabulated sphere field, in double: the twins of glsl/lib/sphere_table_warp.glsl
// (docs/physics.md, "The sphere in one fetch"). d: the floor offset from the peak's foot; c > 0:
// the warp scale (the sphere center's height); uv: the table coordinate in (0, 1)^2.
#pragma once
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <cmath>

namespace srefl::ref {

inline glm::dvec2 sphere_table_uv(glm::dvec2 d, double c) {
    return {0.5 + std::atan(d.x / c) / M_PI, 0.5 + std::atan(d.y / c) / M_PI};
}

inline glm::dvec2 sphere_table_offset(glm::dvec2 uv, double c) {
    return {c * std::tan(M_PI * (uv.x - 0.5)), c * std::tan(M_PI * (uv.y - 0.5))};
}

// (1 + |d|^2/c^2)^(3/2): E falls as 1/rho^3, so E times this stays O(1) out to the horizon.
inline double sphere_table_weight(glm::dvec2 d, double c) {
    const double q = 1.0 + glm::dot(d, d) / (c * c);
    return q * std::sqrt(q);
}

}  // namespace srefl::ref
