#include "reference/occlusion.hpp"

#include "reference/circle.hpp"
#include "reference/cone.hpp"
#include "reference/cylinder.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

bool segment_meets_sphere(glm::dvec3 a, glm::dvec3 b, glm::dvec3 C, double r) {
    const glm::dvec3 d = b - a, ac = C - a;
    const double dd = glm::dot(d, d);
    // The closest point's parameter, clamped to the segment; a zero-length segment is its point.
    const double t = dd > 0.0 ? std::clamp(glm::dot(ac, d) / dd, 0.0, 1.0) : 0.0;
    const glm::dvec3 q = ac - t * d;
    return glm::dot(q, q) < r * r;
}

namespace {

// The crossing of segment a-b with the plane (P, n), where a and b lie strictly on opposite
// sides. The parameter sa / (sa - sb) has no cancellation: sa and sb have opposite signs.
bool plane_crossing(glm::dvec3 a, glm::dvec3 b, glm::dvec3 P, glm::dvec3 n, glm::dvec3& q) {
    const double sa = glm::dot(a - P, n), sb = glm::dot(b - P, n);
    if (!((sa > 0.0 && sb < 0.0) || (sa < 0.0 && sb > 0.0))) return false;
    q = a + (sa / (sa - sb)) * (b - a);
    return true;
}

}  // namespace

bool segment_meets_disc(glm::dvec3 a, glm::dvec3 b, glm::dvec3 P, glm::dvec3 n, double r) {
    glm::dvec3 q;
    if (!plane_crossing(a, b, P, n, q)) return false;
    const glm::dvec3 rel = q - P;
    return glm::dot(rel, rel) < r * r;
}

bool segment_meets_polygon(glm::dvec3 a, glm::dvec3 b, glm::dvec3 P, glm::dvec3 n, const PolygonVertices& V, int count) {
    glm::dvec3 q;
    if (!plane_crossing(a, b, P, n, q)) return false;
    // Convex: inside where no edge has q on its right about m, the normal the vertices turn
    // counter-clockwise about (n itself, exactly, when they already do).
    const glm::dvec3 m = polygon_orientation(P, n, V, count) * n;
    for (int i = 0; i < count; ++i) {
        const glm::dvec3& v0 = V[i];
        if (glm::dot(glm::cross(V[(i + 1) % count] - v0, q - v0), m) < 0.0) return false;
    }
    return true;
}

bool segment_meets_cylinder(glm::dvec3 a, glm::dvec3 b, glm::dvec3 C, glm::dvec3 axis, double r, double h) {
    const glm::dvec3 d = b - a, ac = a - C;
    const glm::dvec3 op = ac - glm::dot(ac, axis) * axis, dp = d - glm::dot(d, axis) * axis;
    const double A = glm::dot(dp, dp), B = glm::dot(op, dp), c = glm::dot(op, op) - r * r;
    if (!(A > 0.0)) return false;  // parallel to the axis: it never crosses the side surface
    // |op + t dp|^2 = r^2: A t^2 + 2 B t + c = 0. The discriminant as A (r^2 - |h|^2), h the
    // closest approach of the line to the axis (no B^2 - A c cancellation); the roots as
    // c / q and q / A with q = -B - sign(B) sqrt(disc) (no cancellation in either).
    const glm::dvec3 hp = op - (B / A) * dp;
    const double disc = A * (r * r - glm::dot(hp, hp));
    if (disc < 0.0) return false;
    const double qq = -B - std::copysign(std::sqrt(disc), B);
    const double roots[2] = {qq != 0.0 ? c / qq : 0.0, qq / A};
    for (double t : roots) {
        if (!(t >= 0.0 && t <= 1.0)) continue;
        if (std::abs(glm::dot(ac + t * d, axis)) <= 0.5 * h) return true;
    }
    return false;
}

bool segment_meets_object(glm::dvec3 a, glm::dvec3 b, const Object& o) {
    switch (o.type) {
        case ObjectType::sphere: return segment_meets_sphere(a, b, o.center, o.radius);
        case ObjectType::circle: return segment_meets_disc(a, b, o.center, o.normal, o.radius);
        case ObjectType::polygon:
            return segment_meets_polygon(a, b, o.center, o.normal, polygon_vertices(o.vertices), int(o.vertices.size()));
        case ObjectType::cylinder: return segment_meets_cylinder(a, b, o.center, o.axis, o.radius, o.height);
        case ObjectType::cone: return segment_meets_cone(a, b, o.center, o.axis, o.radius, o.radius1, o.height);
    }
    return false;
}

ReflectionPoint object_reflection_point(glm::dvec3 F, glm::dvec3 L, const Object& o) {
    if (o.type == ObjectType::sphere) {
        const SphereReflection s = sphere_reflection_point(F, L, o.center, o.radius);
        return {s.found, s.S};
    }
    if (o.type == ObjectType::cylinder) {
        const CylinderReflection c = cylinder_reflection_point(F, L, o.center, o.axis, o.radius, o.height);
        return {c.found, c.S};
    }
    if (o.type == ObjectType::cone) {
        const ConeReflection c = cone_reflection_point(F, L, o.center, o.axis, o.radius, o.radius1, o.height);
        return {c.found, c.S};
    }
    return mirror_reflection_point(F, L, o.center, o.normal);
}

ReflectionPoint mirror_reflection_point(glm::dvec3 F, glm::dvec3 L, glm::dvec3 P, glm::dvec3 n) {
    // F -> L' crosses the plane where the reflected ray left it. F and L' lie on opposite sides
    // wherever the term is lit; elsewhere there is no S.
    glm::dvec3 q;
    if (!plane_crossing(F, mirror_virtual_light(L, P, n), P, n, q)) return {false, {}};
    return {true, q};
}

PathLegs path_legs(glm::dvec3 L, glm::dvec4 S, glm::dvec3 F) {
    const glm::dvec3 s(S);
    return {glm::mix(s, L, kOcclusionEndTrim), glm::mix(s, F, kOcclusionEndTrim)};
}

bool path_blocked_by_sphere(glm::dvec3 L, glm::dvec4 S, glm::dvec3 F, glm::dvec3 C, double r) {
    if (S.w == 0.0) return false;
    const PathLegs l = path_legs(L, S, F);
    return segment_meets_sphere(L, l.Sa, C, r) || segment_meets_sphere(l.Sb, F, C, r);
}

bool path_blocked_by_disc(glm::dvec3 L, glm::dvec4 S, glm::dvec3 F, glm::dvec3 P, glm::dvec3 n, double r) {
    if (S.w == 0.0) return false;
    const PathLegs l = path_legs(L, S, F);
    return segment_meets_disc(L, l.Sa, P, n, r) || segment_meets_disc(l.Sb, F, P, n, r);
}

bool path_blocked_by_polygon(glm::dvec3 L, glm::dvec4 S, glm::dvec3 F, glm::dvec3 P, glm::dvec3 n,
                             const PolygonVertices& V, int count) {
    if (S.w == 0.0) return false;
    const PathLegs l = path_legs(L, S, F);
    return segment_meets_polygon(L, l.Sa, P, n, V, count) || segment_meets_polygon(l.Sb, F, P, n, V, count);
}

bool path_blocked_by_cylinder(glm::dvec3 L, glm::dvec4 S, glm::dvec3 F, glm::dvec3 C, glm::dvec3 axis, double r,
                              double h) {
    if (S.w == 0.0) return false;
    const PathLegs l = path_legs(L, S, F);
    return segment_meets_cylinder(L, l.Sa, C, axis, r, h) || segment_meets_cylinder(l.Sb, F, C, axis, r, h);
}

bool term_blocked(const Scene& scene, size_t mirror, glm::dvec3 L, glm::dvec3 F) {
    if (scene.objects.size() < 2) return false;
    const ReflectionPoint s = object_reflection_point(F, L, scene.objects[mirror]);
    if (!s.found) return false;
    return path_blocked(scene, mirror, L, s.S, F);
}

bool path_blocked(const Scene& scene, size_t mirror, glm::dvec3 L, glm::dvec3 S, glm::dvec3 F) {
    const auto [Sa, Sb] = path_legs(L, glm::dvec4(S, 1.0), F);
    for (size_t k = 0; k < scene.objects.size(); ++k) {
        if (k == mirror) continue;
        const Object& blocker = scene.objects[k];
        if (segment_meets_object(L, Sa, blocker) || segment_meets_object(Sb, F, blocker)) return true;
    }
    return false;
}

}  // namespace srefl::ref
