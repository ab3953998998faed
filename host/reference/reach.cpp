#include "reference/reach.hpp"
#include "constants.hpp"

#include "reference/circle.hpp"
#include "reference/polygon.hpp"
#include "reference/sphere.hpp"

#include <glm/geometric.hpp>
#include <vector>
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
    // The inner face is seen from inside, and from outside over a rim (docs/physics.md "Concave faces").
    if (!has_inner_face(o) && !(glm::length(d - glm::dot(d, o.axis) * o.axis) > o.radius))
        return {false, "light within the cylinder's radius beyond an open end: it sees only the inside"};
    const double top = o.center.y + 0.5 * o.height * std::abs(o.axis.y) +
                       o.radius * std::sqrt(std::max(0.0, 1.0 - o.axis.y * o.axis.y));
    if (!(top > 0.0)) return {false, "the cylinder is at or under the floor"};
    return {};
}

// A rough flat mirror sends light into every direction on the light's side of its plane: some
// goes down unless the plane is horizontal with the light above it (and the mirror is above
// the floor). A superset of the perfect mirror's rule.
bool rough_flat_reaches(glm::dvec3 L, const Object& o) {
    const double a = glm::dot(L - o.center, o.normal);
    if (a == 0.0) return false;
    double highest = o.center.y + o.radius * std::sqrt(std::max(0.0, 1.0 - o.normal.y * o.normal.y));
    if (o.type == ObjectType::polygon) {
        highest = -INFINITY;
        for (const glm::dvec3& v : o.vertices) highest = std::max(highest, v.y);
    }
    if (!(highest > 0.0)) return false;
    return !(std::abs(o.normal.y) == 1.0 && a * o.normal.y > 0.0);
}

// The outer surface: seen from L unless the frustum lies at or under the floor (a light beyond
// the narrow end within the cone's extension sees no outer point: its map is 0, not culled).
Reach cone_reach(const Object& o) {
    const double across = std::sqrt(std::max(0.0, 1.0 - o.axis.y * o.axis.y));
    const double top = std::max(o.center.y - 0.5 * o.height * o.axis.y + o.radius * across,
                                o.center.y + 0.5 * o.height * o.axis.y + o.radius1 * across);
    if (!(top > 0.0)) return {false, "the cone is at or under the floor"};
    return {};
}

}  // namespace

bool reflects(const Light& light, const Object& o) {
    const glm::dvec3 L = light.position;
    if (!(L.y > 0.0)) return false;
    if (o.roughness > 0.0 && (o.type == ObjectType::circle || o.type == ObjectType::polygon))
        return rough_flat_reaches(L, o);
    switch (o.type) {
        case ObjectType::sphere: return true;
        case ObjectType::polygon: return polygon_reach(L, o).reflects;
        case ObjectType::cylinder: return cylinder_reach(L, o).reflects;
        case ObjectType::cone: return cone_reach(o).reflects;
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
    if (o.type == ObjectType::cone) return cone_reach(o);
    if (glm::dot(light.position - o.center, o.normal) == 0.0) return {false, "light in the disc's plane"};
    return {false, std::abs(o.normal.y) == 1.0 ? "light at or above the disc (yl >= d): its reflection goes up"
                                               : "every reflected ray goes up"};
}

namespace {

// The floor points of a planar mirror disc's patch: the corners of the regular 64-gon that
// circumscribes its rim, projected from the virtual light; false where some corner's ray does not
// go down (the patch may be unbounded). The disc lies in that polygon, and a central projection
// whose every corner ray goes down maps a convex polygon to the convex polygon of the corners'
// images, containment kept: their hull holds the patch exactly, however the projection stretches
// it (rim samples instead would cut a stretched ellipse's far end by far more than any fixed
// fraction of its extent).
bool disc_patch_points(glm::dvec3 Lv, glm::dvec3 P, glm::dvec3 n, double r, std::vector<glm::dvec2>& points) {
    const glm::dvec3 helper = std::abs(n.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 e1 = glm::normalize(glm::cross(n, helper)), e2 = glm::cross(n, e1);
    const double corner_radius = r / std::cos(kPi / 64);
    for (int k = 0; k < 64; ++k) {
        const double t = 2.0 * kPi * k / 64;
        const glm::dvec3 Q = P + corner_radius * (std::cos(t) * e1 + std::sin(t) * e2);
        const glm::dvec3 d = Q - Lv;
        if (!(d.y < 0.0) || Q.y < 0.0) return false;
        const glm::dvec3 F = Q + d * (Q.y / -d.y);
        points.push_back({F.x, F.z});
    }
    return true;
}

// Where the sized closed form (circle_irradiance_sized, what the GPU draws) is nonzero: the
// cone's trace at Q0 (where F -> L' crosses the plane) is replaced by a circle of radius
// h = k sqrt(1 + (u.v_t)^2/(v.n)^2) <= k |v|/|v.n| = k/cos(gamma), k = s rho/sqrt(1 - rho^2/|v|^2),
// and F is lit where |Q0 - P| < r + h. That circle reaches past the true trace where the cone is
// oblique to the plane, so the lit set is the projection from L' of the disc of radius r + H,
// H the largest h over it: with |v| >= a (L'-to-plane distance a, F-to-plane b, v.n = a + b,
// s = b/(a + b)), h <= rho/sqrt(1 - rho^2/a^2) * s|v|/(a + b). H is found by iterating from the
// point light's patch (h grows with the patch), each time over the new polygon's corners, and
// taken 1.25 times (the bound's largest value may lie between corners).
bool sized_closed_form_points(glm::dvec3 L, glm::dvec3 Lv, const Object& o, double rho, std::vector<glm::dvec2>& points) {
    const double a = std::abs(glm::dot(L - o.center, o.normal));
    if (!(rho < a)) return false;
    const double cone = rho / std::sqrt(1.0 - rho * rho / (a * a));
    double H = 0.0;
    std::vector<glm::dvec2> ring;
    for (int pass = 0; pass < 4; ++pass) {
        ring.clear();
        if (!disc_patch_points(Lv, o.center, o.normal, o.radius + H, ring)) return false;
        double h = 0.0;
        for (glm::dvec2 f : ring) {
            const glm::dvec3 F(f.x, 0.0, f.y), v = Lv - F;
            const double b = std::abs(glm::dot(F - o.center, o.normal));
            h = std::max(h, cone * (b / (a + b)) * glm::length(v) / (a + b));
        }
        H = std::max(H, 1.25 * h);
    }
    ring.clear();
    if (!disc_patch_points(Lv, o.center, o.normal, o.radius + H, ring)) return false;
    points.insert(points.end(), ring.begin(), ring.end());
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
    if (has_inner_face(o)) return true;  // the concave face's paths: no bound derived (kept, never culled)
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

bool patch_outline(const Light& light, const Object& o, bool paper_model, std::vector<glm::dvec2>& points) {
    points.clear();
    // A rough mirror's lobe has tails in every direction: no patch is bounded (the paper's model
    // ignores roughness, so its patch stands).
    if (o.roughness > 0.0 && !paper_model) return false;
    if (o.type == ObjectType::cylinder || o.type == ObjectType::cone) return false;  // bounded along its axis only
    if (o.type == ObjectType::polygon) {
        // A light with a size widens the patch by its penumbra: not bounded here.
        if (light.radius > 0.0) return false;
        // The patch polygon is the lit region exactly (docs/physics.md "Polygon").
        const PolygonPatch patch = polygon_patch_paper(light.position, o.center, o.normal, polygon_vertices(o.vertices),
                                                       static_cast<int>(o.vertices.size()));
        if (!patch.bounded) return false;
        for (int i = 0; i < patch.count; ++i) points.push_back({patch.points[i].x, patch.points[i].z});
        return true;
    }
    if (o.type == ObjectType::circle) {
        // A light with a size: the penumbra is the rim projected from every point of the virtual
        // sphere. A rim point's floor image is monotone in each coordinate of the light point
        // (y above the rim), so the cube's 8 corners about L' bound it: conservative.
        const glm::dvec3 Lv = mirror_virtual_light(light.position, o.center, o.normal);
        const double rho = light.radius;
        for (int c = 0; c < (rho > 0.0 ? 8 : 1); ++c) {
            const glm::dvec3 corner = rho > 0.0 ? Lv + rho * glm::dvec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1) : Lv;
            if (!disc_patch_points(corner, o.center, o.normal, o.radius, points)) return false;
        }
        return rho > 0.0 ? sized_closed_form_points(light.position, Lv, o, rho, points) : true;
    }
    if (!paper_model) return false;  // the exact sphere's reflection has no edge
    const TangencyCircle t = sphere_tangency(light.position, o.center, o.radius);
    return disc_patch_points(sphere_virtual_light_paper(light.position, o.center, o.radius), t.center, t.normal,
                             t.radius, points);
}

double patch_outline_growth(const std::vector<glm::dvec2>& points, double margin) {
    double x0 = INFINITY, z0 = INFINITY, x1 = -INFINITY, z1 = -INFINITY;
    for (glm::dvec2 p : points) x0 = std::min(x0, p.x), z0 = std::min(z0, p.y), x1 = std::max(x1, p.x), z1 = std::max(z1, p.y);
    // The hull holds the patch exactly (disc_patch_points); 1 % of its extent is room for the
    // rounding of the floats that draw it and of the term's own tests.
    return 0.01 * std::max(x1 - x0, z1 - z0) + margin;
}

bool patch_may_touch(const Light& light, const Object& o, bool paper_model, double x0, double z0, double x1,
                     double z1, double margin) {
    if (o.roughness > 0.0 && !paper_model) return true;  // unbounded (patch_outline)
    if (o.type == ObjectType::cylinder) return cylinder_may_touch(light.position, o, x0, z0, x1, z1, margin);
    std::vector<glm::dvec2> points;
    if (!patch_outline(light, o, paper_model, points)) return true;  // unbounded: may touch
    double bx0 = INFINITY, bz0 = INFINITY, bx1 = -INFINITY, bz1 = -INFINITY;
    for (glm::dvec2 p : points)
        bx0 = std::min(bx0, p.x), bz0 = std::min(bz0, p.y), bx1 = std::max(bx1, p.x), bz1 = std::max(bz1, p.y);
    const double grow = patch_outline_growth(points, margin);
    return bx0 - grow <= x1 && bx1 + grow >= x0 && bz0 - grow <= z1 && bz1 + grow >= z0;
}

}  // namespace srefl::ref
