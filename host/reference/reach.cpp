#include "reference/reach.hpp"

#include "reference/circle.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

bool reflects(const Light& light, const Object& o) {
    const glm::dvec3 L = light.position;
    if (!(L.y > 0.0)) return false;
    if (o.type == ObjectType::sphere) return true;
    const double a = glm::dot(L - o.center, o.normal);
    if (a == 0.0) return false;
    // lowest < L'.y with L'.y = L.y - 2 a n.y, in differences from L.y: forming L' first rounds
    // L'.y = 2d - yl to d when h = d - yl is below d's ULP (yl = 2 - 2^-52 under d = 2), which
    // would call a light under the disc one at its height. For a horizontal disc this is h < 2h,
    // exact; the GPU path (host culling), --cpu and points all follow this one test.
    const double drop = o.radius * std::sqrt(std::max(0.0, 1.0 - o.normal.y * o.normal.y));
    return (o.center.y - L.y) - drop < -2.0 * a * o.normal.y;
}

Reach reflection_reach(const Light& light, const Object& o) {
    if (reflects(light, o)) return {};
    if (!(light.position.y > 0.0)) return {false, "light at or under the floor (y <= 0)"};
    if (glm::dot(light.position - o.center, o.normal) == 0.0) return {false, "light in the disc's plane"};
    return {false, std::abs(o.normal.y) == 1.0 ? "light at or above the disc (yl >= d): its reflection goes up"
                                               : "every reflected ray goes up"};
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
        if (!disc_patch_box(mirror_virtual_light(light.position, o.center, o.normal), o.center, o.normal, o.radius, box))
            return true;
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
