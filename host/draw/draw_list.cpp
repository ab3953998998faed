#include "draw/draw_list.hpp"

#include "draw/float_guard.hpp"
#include "reference/reach.hpp"

#include <algorithm>
#include <cmath>

namespace srefl {

bool is_horizontal_circle(const Object& o) { return o.type == ObjectType::circle && std::abs(o.normal.y) == 1.0; }

DrawList make_draw_list(const Scene& scene, const DrawListOptions& opt) {
    DrawList d;
    const FloorGrid* g = opt.extent;
    std::vector<bool> light_used(scene.lights.size(), !opt.cull);
    for (const Object& o : scene.objects) {
        bool used = !opt.cull;
        for (size_t k = 0; opt.cull && k < scene.lights.size(); ++k) {
            const bool contributes =
                o.reflectance > 0.0 && scene.lights[k].intensity > 0.0 &&
                ref::reflection_reach(scene.lights[k], o).reflects &&
                (!g || ref::patch_may_touch(scene.lights[k], o, opt.method == Method::paper, g->x0, g->z0, g->x1,
                                            g->z1, std::max(g->dx(), g->dz())));
            used = used || contributes;
            light_used[k] = light_used[k] || contributes;
        }
        if (!used) continue;
        switch (o.type) {
            case ObjectType::circle: d.circles.push_back(o); break;
            case ObjectType::sphere: d.spheres.push_back(o); break;
            case ObjectType::polygon: d.polygons.push_back(o); break;
            case ObjectType::cylinder: d.cylinders.push_back(o); break;
        }
    }
    for (size_t k = 0; k < scene.lights.size(); ++k)
        if (light_used[k] || opt.every_light) d.lights.push_back(scene.lights[k]);
    // The paper's closed form holds for horizontal circles: the floor shader takes them first.
    std::stable_partition(d.circles.begin(), d.circles.end(), is_horizontal_circle);
    d.horizontal_circles = int(std::count_if(d.circles.begin(), d.circles.end(), is_horizontal_circle));
    // Paper: the characteristic points. Exact: the inverse test, unless float32 cannot hold it at
    // this map (draw/float_guard.hpp): then the characteristic points, the same lit set.
    const bool far = g && polygons_need_host_patches(d.lights, d.polygons, {(g->x0 + g->x1) / 2, 0.0, (g->z0 + g->z1) / 2},
                                                     0.5 * std::hypot(g->x1 - g->x0, g->z1 - g->z0));
    d.polygon_patches = (opt.method == Method::paper || far) && !d.polygons.empty();
    if (has_sized_light(d)) {  // a penumbra: the sized closed form for every disc and polygon
        d.horizontal_circles = 0;
        d.polygon_patches = false;
    }
    return d;
}

bool has_sized_light(const DrawList& d) {
    return std::any_of(d.lights.begin(), d.lights.end(), [](const Light& l) { return l.radius > 0.0; });
}

FloorVariant variant_of(const DrawList& d, Method method, int subsamples, bool direct_light, int sphere_steps) {
    FloorVariant v;
    v.method = method == Method::paper ? Method::paper : Method::exact;
    v.lights = std::max<int>(1, int(d.lights.size()));
    v.circles = int(d.circles.size());
    v.spheres = int(d.spheres.size());
    v.horizontal_circles = has_sized_light(d) ? 0 : d.horizontal_circles;
    v.polygons = int(d.polygons.size());
    v.polygon_patches = d.polygon_patches && !has_sized_light(d);
    v.cylinders = int(d.cylinders.size());
    v.subsamples = subsamples;
    v.direct_light = direct_light;
    v.sphere_steps = sphere_steps;
    v.sized_lights = has_sized_light(d);
    return v;
}

}  // namespace srefl
