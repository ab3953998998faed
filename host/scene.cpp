#include "scene.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <limits>

namespace srefl {

double light_object_distance(glm::dvec3 L, const Object& o) {
    if (o.type == ObjectType::sphere) return glm::length(L - o.center) - o.radius;
    if (o.type == ObjectType::cylinder) {
        // The side surface: radial gap |q - r| and the axial excess beyond the ends (the rim).
        const glm::dvec3 v = L - o.center;
        const double a = glm::dot(v, o.axis);
        const double q = glm::length(v - a * o.axis);
        const double beyond = std::max(0.0, std::abs(a) - 0.5 * o.height);
        return std::hypot(q - o.radius, beyond);
    }
    if (o.type == ObjectType::cone) {
        // In L's meridian half-plane (q from the axis, a along it) the side is the segment from
        // (r0, -h/2) to (r1, h/2): the distance to it.
        const glm::dvec3 v = L - o.center;
        const double a = glm::dot(v, o.axis);
        const double q = glm::length(v - a * o.axis);
        const double dq = o.radius1 - o.radius, da = o.height;
        const double t = std::clamp(((q - o.radius) * dq + (a + 0.5 * o.height) * da) / (dq * dq + da * da), 0.0, 1.0);
        return std::hypot(q - (o.radius + t * dq), a - (-0.5 * o.height + t * da));
    }
    if (o.type == ObjectType::polygon) {
        // The foot of L on the plane if it lies inside the outline, else the nearest edge point.
        const double a = glm::dot(L - o.center, o.normal);
        const glm::dvec3 foot = L - a * o.normal;
        const size_t n = o.vertices.size();
        double edge = std::numeric_limits<double>::infinity();
        bool inside = true, any_sign = false, positive = false;
        for (size_t i = 0; i < n; ++i) {
            const glm::dvec3 A = o.vertices[i], B = o.vertices[(i + 1) % n];
            const double side = glm::dot(glm::cross(B - A, foot - A), o.normal);
            if (side != 0.0) {
                if (any_sign && (side > 0.0) != positive) inside = false;
                any_sign = true, positive = side > 0.0;
            }
            const glm::dvec3 AB = B - A;
            const double t = std::clamp(glm::dot(L - A, AB) / glm::dot(AB, AB), 0.0, 1.0);
            edge = std::min(edge, glm::length(L - (A + t * AB)));
        }
        return inside ? std::abs(a) : edge;
    }
    // A disc: the distance to its nearest point, the foot of L on the plane clamped to the rim.
    const glm::dvec3 v = L - o.center;
    const double a = glm::dot(v, o.normal);
    const glm::dvec3 in_plane = v - a * o.normal;
    const double q = glm::length(in_plane);
    const double outside = std::max(0.0, q - o.radius);
    return std::sqrt(a * a + outside * outside);
}

bool has_rough_objects(const Scene& scene) {
    for (const Object& o : scene.objects)
        if (o.roughness > 0.0) return true;
    return false;
}

const char* to_string(ObjectType type) {
    switch (type) {
        case ObjectType::circle: return "circle";
        case ObjectType::sphere: return "sphere";
        case ObjectType::polygon: return "polygon";
        case ObjectType::cylinder: return "cylinder";
        case ObjectType::cone: return "cone";
    }
    return "?";
}

}  // namespace srefl
