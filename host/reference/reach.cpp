#include "reference/reach.hpp"

#include "reference/circle.hpp"

#include <glm/geometric.hpp>
#include <cmath>

namespace srefl::ref {

Reach reflection_reach(const Light& light, const Object& o) {
    const glm::dvec3 L = light.position;
    if (L.y <= 0.0) return {false, "light at or under the floor (y <= 0)"};
    if (o.type == ObjectType::sphere) return {};
    const double a = glm::dot(L - o.center, o.normal);
    if (a == 0.0) return {false, "light in the disc's plane"};
    const glm::dvec3 Lv = mirror_virtual_light(L, o.center, o.normal);
    const double lowest = o.center.y - o.radius * std::sqrt(std::max(0.0, 1.0 - o.normal.y * o.normal.y));
    if (!(lowest < Lv.y)) {
        return {false, std::abs(o.normal.y) == 1.0 ? "light at or above the disc (yl >= d): its reflection goes up"
                                                   : "every reflected ray goes up"};
    }
    return {};
}

}  // namespace srefl::ref
