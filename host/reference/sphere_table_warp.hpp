// The warp of a tabulated sphere field, in double: the twins of glsl/lib/sphere_table_warp.glsl
// (docs/physics.md, "The sphere in one fetch"). e: the floor offset from the peak's foot over the
// warp scale c (the sphere center's height); uv: the table coordinate in (0, 1)^2.
#pragma once
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <cmath>

namespace srefl::ref {

inline glm::dvec2 sphere_table_uv(glm::dvec2 e) {
    return {0.5 + 0.5 * e.x / (1.0 + std::abs(e.x)), 0.5 + 0.5 * e.y / (1.0 + std::abs(e.y))};
}

inline glm::dvec2 sphere_table_offset(glm::dvec2 uv) {
    const glm::dvec2 s = 2.0 * uv - 1.0;
    return {s.x / (1.0 - std::abs(s.x)), s.y / (1.0 - std::abs(s.y))};
}

// (1 + |e|^2)^(-3/2): E falls as 1/rho^3, so E over this stays O(1) out to the horizon.
inline double sphere_table_weight_inverse(glm::dvec2 e) { return std::pow(1.0 + glm::dot(e, e), -1.5); }

}  // namespace srefl::ref
