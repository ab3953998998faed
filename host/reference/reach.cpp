#include "reference/reach.hpp"

#include "reference/circle.hpp"
#include "reference/polygon.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>

namespace srefl::ref {

namespace {

// L'.y > y, in differences from L.y: L'.y = L.y - 2 a n.y with a = (L - P).n. Forming L' first
// rounds L'.y = 2d - yl to d when h = d - yl is below d's ULP (yl = 2 - 2^-52 under d = 2), which
// would call a light under the disc one at its height. For a horizontal disc this is h < 2h,
// exact; the GPU path (host culling), --cpu and points all follow this one test.
bool below_virtual_light(double y, glm::dvec3 L, double a, glm::dvec3 n) { return y - L.y < -2.0 * a * n.y; }

// As the disc: off the plane, and some reflected ray goes down (the lowest vertex below L');
// and some of the polygon above the floor.
Reach polygon_reach(glm::dvec3 L, const Object& o) {
    const double a = glm::dot(L - o.center, o.normal);
    if (a == 0.0) return {false, "light in the polygon's plane"};
    double lowest = INFINITY, highest = -INFINITY;
    for (const glm::dvec3& v : o.vertices) lowest = std::min(lowest, v.y), highest = std::max(highest, v.y);
    if (!(highest > 0.0)) return {false, "the polygon is at or under the floor"};
    if (!below_virtual_light(lowest, L, a, o.normal))
        return {false, "every reflected ray goes up (the light at or above the polygon's plane)"};
    return {};
}

// The outer surface is seen only from outside the circle of radius r around the axis.
Reach cylinder_reach(glm::dvec3 L, const Object& o) {
    const glm::dvec3 d = L - o.center;
    if (!(glm::length(d - glm::dot(d, o.axis) * o.axis) > o.radius))
        return {false, "light within the cylinder's radius beyond an open end: it sees only the inside"};
    const double top = o.center.y + 0.5 * o.height * std::abs(o.axis.y) +
                       o.radius * std::sqrt(std::max(0.0, 1.0 - o.axis.y * o.axis.y));
    if (!(top > 0.0)) return {false, "the cylinder is at or under the floor"};
    return {};
}

}  // namespace

bool reflects(const Light& light, const Object& o) {
    const glm::dvec3 L = light.position;
    if (!(L.y > 0.0)) return false;
    switch (o.type) {
        case ObjectType::sphere: return true;
        case ObjectType::polygon: return polygon_reach(L, o).reflects;
        case ObjectType::cylinder: return cylinder_reach(L, o).reflects;
        case ObjectType::circle: break;
    }
    const double a = glm::dot(L - o.center, o.normal);
    if (a == 0.0) return false;
    const double drop = o.radius * std::sqrt(std::max(0.0, 1.0 - o.normal.y * o.normal.y));
    return below_virtual_light(o.center.y - drop, L, a, o.normal);
}

Reach reflection_reach(const Light& light, const Object& o) {
    if (reflects(light, o)) return {};
    if (!(light.position.y > 0.0)) return {false, "light at or under the floor (y <= 0)"};
    if (o.type == ObjectType::polygon) return polygon_reach(light.position, o);
    if (o.type == ObjectType::cylinder) return cylinder_reach(light.position, o);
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

// A cylinder's patch is bounded along its axis: with u = s_perp/(s_perp + t_perp) in (0, 1],
// F_a = L_a + (S_a - L_a)/u and |S_a| <= h/2 (docs/physics.md "Cylinder"). 1/u = 1 + t_perp/s_perp
// <= 1 + (|F_perp| + r)/(|L_perp| - r) =: k_max, and |F_perp| over the rectangle is largest at a
// corner (a convex function). So F_a lies in the hull of L_a + (+-h/2 - L_a) k for k in
// [1, k_max]; the rectangle's F_a (linear in x, z) spans its corners' values.
bool cylinder_may_touch(glm::dvec3 L, const Object& o, double x0, double z0, double x1, double z1, double margin) {
    const glm::dvec3 a = o.axis, V = L - o.center;
    const double La = glm::dot(V, a), Lp = glm::length(V - La * a);
    if (!(Lp > o.radius)) return false;  // no outer surface seen (cylinder_reach)
    double far = 0.0, fa_lo = INFINITY, fa_hi = -INFINITY;
    for (glm::dvec3 F : {glm::dvec3(x0, 0, z0), glm::dvec3(x1, 0, z0), glm::dvec3(x0, 0, z1), glm::dvec3(x1, 0, z1)}) {
        const glm::dvec3 w = F - o.center;
        const double Fa = glm::dot(w, a);
        far = std::max(far, glm::length(w - Fa * a));
        fa_lo = std::min(fa_lo, Fa), fa_hi = std::max(fa_hi, Fa);
    }
    const double k_max = 1.0 + (far + o.radius) / (Lp - o.radius);
    const double half = 0.5 * o.height;
    const double lo = std::min({-half, La + (-half - La) * k_max, La + (half - La) * k_max});
    const double hi = std::max({half, La + (-half - La) * k_max, La + (half - La) * k_max});
    const double grow = 1e-9 * (hi - lo) + margin;
    return fa_lo - grow <= hi && fa_hi + grow >= lo;
}

}  // namespace

bool patch_may_touch(const Light& light, const Object& o, bool paper_model, double x0, double z0, double x1,
                     double z1, double margin) {
    Box box;
    if (o.type == ObjectType::cylinder) return cylinder_may_touch(light.position, o, x0, z0, x1, z1, margin);
    if (o.type == ObjectType::polygon) {
        // A light with a size widens the patch by its penumbra: not bounded here, so it may touch.
        if (light.radius > 0.0) return true;
        // The patch polygon is the lit region exactly (docs/physics.md "Polygon"); unbounded: may.
        const PolygonPatch patch = polygon_patch_paper(light.position, o.center, o.normal, polygon_vertices(o.vertices),
                                                       static_cast<int>(o.vertices.size()));
        if (!patch.bounded) return true;
        for (int i = 0; i < patch.count; ++i) box.add(patch.points[i]);
    } else if (o.type == ObjectType::circle) {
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
