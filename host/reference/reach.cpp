#include "reference/reach.hpp"

#include "reference/circle.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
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

namespace {

struct Box {
    double x0 = INFINITY, z0 = INFINITY, x1 = -INFINITY, z1 = -INFINITY;
    void add(glm::dvec3 p) { x0 = std::min(x0, p.x), z0 = std::min(z0, p.z), x1 = std::max(x1, p.x), z1 = std::max(z1, p.z); }
};

// The floor points of a planar mirror disc's patch: its rim projected from the virtual light;
// false where some rim ray does not go down (the patch is unbounded).
bool disc_patch_box(glm::dvec3 Lv, glm::dvec3 P, glm::dvec3 n, double r, Box& box) {
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 e1 = glm::normalize(glm::cross(n, helper)), e2 = glm::cross(n, e1);
    for (int k = 0; k < 64; ++k) {
        const double t = 2.0 * M_PI * k / 64;
        const glm::dvec3 Q = P + r * (std::cos(t) * e1 + std::sin(t) * e2);
        const glm::dvec3 d = Q - Lv;
        if (!(d.y < 0.0) || Q.y < 0.0) return false;
        box.add(Q + d * (Q.y / -d.y));
    }
    return true;
}

}  // namespace

bool patch_may_touch(const Light& light, const Object& o, bool paper_model, double x0, double z0, double x1,
                     double z1, double margin) {
    Box box;
    if (o.type == ObjectType::circle) {
        // A light with a size: the penumbra is the rim projected from every point of the virtual
        // sphere. A rim point's floor image is monotone in each coordinate of the light point
        // (y above the rim), so the cube's 8 corners about L' bound it: conservative.
        const glm::dvec3 Lv = mirror_virtual_light(light.position, o.center, o.normal);
        const double rho = light.radius;
        for (int c = 0; c < (rho > 0.0 ? 8 : 1); ++c) {
            const glm::dvec3 corner = rho > 0.0 ? Lv + rho * glm::dvec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1) : Lv;
            if (!disc_patch_box(corner, o.center, o.normal, o.radius, box)) return true;
        }
    } else {
        if (!paper_model) return true;
        const TangencyCircle t = sphere_tangency(light.position, o.center, o.radius);
        if (!disc_patch_box(sphere_virtual_light_paper(light.position, o.center, o.radius), t.center, t.normal,
                            t.radius, box))
            return true;
    }
    // 64 rim samples miss at most 1 - cos(pi/64) = 0.12 % of the ellipse's extent: 1 % covers it.
    const double grow = 0.01 * std::max(box.x1 - box.x0, box.z1 - box.z0) + margin;
    return box.x0 - grow <= x1 && box.x1 + grow >= x0 && box.z0 - grow <= z1 && box.z1 + grow >= z0;
}

}  // namespace srefl::ref
