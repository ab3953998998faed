#include "draw/footprint_terms.hpp"

#include "reference/footprint.hpp"
#include "reference/reach.hpp"

#include <algorithm>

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
    }
    return d.cylinders;
}

// The term's own draw list: one light, one object, counted as make_draw_list counts.
DrawList term_list(const DrawList& drawn, const Light& l, const Object& o) {
    DrawList d;
    d.lights = {l};
    kind_list(d, o.type).push_back(o);
    d.horizontal_circles = is_horizontal_circle(o) && !(l.radius > 0.0) ? 1 : 0;
    d.polygon_patches = drawn.polygon_patches && o.type == ObjectType::polygon;
    return d;
}

}  // namespace

FootprintSplit split_footprints(const DrawList& drawn, Method method, const FootprintMargin& margin) {
    FootprintSplit out;
    out.full_floor.lights = drawn.lights;
    out.full_floor.polygon_patches = drawn.polygon_patches;
    const bool paper = method == Method::paper;
    for (const std::vector<Object>* kind : {&drawn.circles, &drawn.spheres, &drawn.polygons, &drawn.cylinders})
        for (const Object& o : *kind) {
            std::vector<FootprintTerm> terms;
            bool bounded = true;
            for (const Light& l : drawn.lights) {
                if (!reaches(l, o)) continue;
                auto tight = ref::patch_footprint(l, o, paper, 0.0);
                const double m = tight ? margin(*tight) : -1.0;
                if (tight) tight = m >= 0.0 ? ref::patch_footprint(l, o, paper, m) : std::nullopt;
                if (!tight || tight->size() > kMaxFootprintCorners) {
                    bounded = false;
                    break;
                }
                terms.push_back({term_list(drawn, l, o), std::move(*tight)});
            }
            if (bounded) {
                for (FootprintTerm& t : terms) out.terms.push_back(std::move(t));
            } else {
                kind_list(out.full_floor, o.type).push_back(o);
            }
        }
    DrawList& f = out.full_floor;
    f.horizontal_circles = int(std::count_if(f.circles.begin(), f.circles.end(), is_horizontal_circle));
    if (has_sized_light(f)) f.horizontal_circles = 0;
    f.polygon_patches = drawn.polygon_patches && !f.polygons.empty();
    return out;
}

}  // namespace srefl
