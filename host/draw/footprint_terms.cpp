#include "draw/footprint_terms.hpp"

#include "reference/footprint.hpp"
#include "reference/reach.hpp"

#include <algorithm>
#include <cmath>

namespace srefl {
namespace {

bool reaches(const Light& l, const Object& o) {
    return o.reflectance > 0.0 && l.intensity > 0.0 && ref::reflection_reach(l, o).reflects;
}

std::vector<Object>& kind_list(DrawList& d, ObjectType t) {
    switch (t) {
        case ObjectType::circle: return d.circles;
        case ObjectType::sphere: return d.spheres;
        case ObjectType::polygon: return d.polygons;
        case ObjectType::cylinder: break;
        case ObjectType::cone: break;  // not drawn by the GPU passes yet
    }
    return d.cylinders;
}

// make_draw_list's counts for a list whose kind vectors are filled.
void recount(DrawList& d, bool paper) {
    std::stable_partition(d.circles.begin(), d.circles.end(), is_horizontal_circle);
    d.horizontal_circles = int(std::count_if(d.circles.begin(), d.circles.end(), is_horizontal_circle));
    d.polygon_patches = paper && !d.polygons.empty();
    apply_light_size_rule(d);
}

}  // namespace

FootprintSplit split_footprints(const DrawList& drawn, Method method, const FootprintMargin& margin) {
    FootprintSplit out;
    out.full_floor.lights = drawn.lights;
    const bool paper = method == Method::paper;
    std::vector<const Object*> bounded_objects;
    std::vector<std::vector<glm::dvec2>> hulls;
    for (const std::vector<Object>* kind : {&drawn.circles, &drawn.spheres, &drawn.polygons, &drawn.cylinders})
        for (const Object& o : *kind) {
            std::vector<glm::dvec2> corners;
            bool bounded = true;
            for (const Light& l : drawn.lights) {
                if (!reaches(l, o)) continue;
                auto tight = ref::patch_footprint(l, o, paper, 0.0);
                const double m = tight ? margin(*tight) : -1.0;
                if (tight) tight = m >= 0.0 ? ref::patch_footprint(l, o, paper, m) : std::nullopt;
                if (!tight) {
                    bounded = false;
                    break;
                }
                corners.insert(corners.end(), tight->begin(), tight->end());
            }
            if (bounded && !corners.empty()) corners = ref::convex_hull(corners);
            if (bounded && corners.size() >= 3 && corners.size() <= kMaxFootprintCorners) {
                bounded_objects.push_back(&o);
                hulls.push_back(std::move(corners));
            } else if (bounded && corners.empty()) {
                continue;  // no light reaches it: no term
            } else {
                kind_list(out.full_floor, o.type).push_back(o);
            }
        }
    out.full_floor.cones = drawn.cones;  // no footprint yet: every cone's term over the full floor
    recount(out.full_floor, paper);
    for (size_t i = 0; i < bounded_objects.size(); ++i) {
        const Object& o = *bounded_objects[i];
        FootprintTerm t;
        t.drawn.lights = drawn.lights;
        kind_list(t.drawn, o.type).push_back(o);
        recount(t.drawn, paper);
        t.corners = std::move(hulls[i]);
        out.terms.push_back(std::move(t));
    }
    return out;
}

bool footprints_apply(const FloorVariant& v) {
    return !v.filtered_edges && v.subsamples <= 1 && v.view_samples <= 1 && !v.direct_shadows &&
           v.occlusion_mirrors == 0;
}

double clipped_area(std::vector<glm::dvec2> p, double x0, double z0, double x1, double z1) {
    auto clip = [&](auto inside, auto cross) {
        std::vector<glm::dvec2> out;
        for (size_t i = 0; i < p.size(); ++i) {
            const glm::dvec2 a = p[i], b = p[(i + 1) % p.size()];
            if (inside(a)) out.push_back(a);
            if (inside(a) != inside(b)) out.push_back(cross(a, b));
        }
        p = out;
    };
    auto at_x = [](double x) { return [x](glm::dvec2 a, glm::dvec2 b) { return a + (b - a) * ((x - a.x) / (b.x - a.x)); }; };
    auto at_z = [](double z) { return [z](glm::dvec2 a, glm::dvec2 b) { return a + (b - a) * ((z - a.y) / (b.y - a.y)); }; };
    clip([&](glm::dvec2 a) { return a.x >= x0; }, at_x(x0));
    clip([&](glm::dvec2 a) { return a.x <= x1; }, at_x(x1));
    clip([&](glm::dvec2 a) { return a.y >= z0; }, at_z(z0));
    clip([&](glm::dvec2 a) { return a.y <= z1; }, at_z(z1));
    double area = 0.0;
    for (size_t i = 0; i < p.size(); ++i) {
        const glm::dvec2 a = p[i], b = p[(i + 1) % p.size()];
        area += a.x * b.y - b.x * a.y;
    }
    return std::abs(area) / 2.0;
}

}  // namespace srefl
