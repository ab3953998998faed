#include "draw/draw_list.hpp"

#include "draw/float_guard.hpp"
#include "reference/reach.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace srefl {

bool is_horizontal_circle(const Object& o) { return o.type == ObjectType::circle && std::abs(o.normal.y) == 1.0; }

DrawList make_draw_list(const Scene& scene, const DrawListOptions& opt) {
    DrawList d;
    const FloorGrid* g = opt.extent;
    std::vector<bool> light_used(scene.lights.size(), !opt.cull);
    std::array<std::vector<std::size_t>, kOcclusionKinds> drawn;  // scene indices, per kind
    for (std::size_t index = 0; index < scene.objects.size(); ++index) {
        const Object& o = scene.objects[index];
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
            case ObjectType::circle: drawn[int(OcclusionKind::circle)].push_back(index); break;
            case ObjectType::sphere: drawn[int(OcclusionKind::sphere)].push_back(index); break;
            case ObjectType::polygon: drawn[int(OcclusionKind::polygon)].push_back(index); break;
            case ObjectType::cylinder: drawn[int(OcclusionKind::cylinder)].push_back(index); break;
            case ObjectType::cone: d.cones.push_back(o); break;  // outside the occlusion table (draw_list.hpp)
        }
    }
    // The paper's closed form holds for horizontal circles: the floor shader takes them first.
    auto& circles = drawn[int(OcclusionKind::circle)];
    std::stable_partition(circles.begin(), circles.end(),
                          [&](std::size_t i) { return is_horizontal_circle(scene.objects[i]); });
    for (std::size_t i : circles) d.circles.push_back(scene.objects[i]);
    for (std::size_t i : drawn[int(OcclusionKind::sphere)]) d.spheres.push_back(scene.objects[i]);
    for (std::size_t i : drawn[int(OcclusionKind::polygon)]) d.polygons.push_back(scene.objects[i]);
    for (std::size_t i : drawn[int(OcclusionKind::cylinder)]) d.cylinders.push_back(scene.objects[i]);
    for (size_t k = 0; k < scene.lights.size(); ++k)
        if (light_used[k] || opt.every_light) d.lights.push_back(scene.lights[k]);
    d.horizontal_circles = int(std::count_if(d.circles.begin(), d.circles.end(), is_horizontal_circle));
    // Paper: the characteristic points. Exact: the inverse test, unless float32 cannot hold it at
    // this map (draw/float_guard.hpp): then the characteristic points, the same lit set.
    const bool far = g && polygons_need_host_patches(d.lights, d.polygons, {(g->x0 + g->x1) / 2, 0.0, (g->z0 + g->z1) / 2},
                                                     0.5 * std::hypot(g->x1 - g->x0, g->z1 - g->z0));
    d.polygon_patches = (opt.method == Method::paper || far) && !d.polygons.empty();
    apply_light_size_rule(d);
    d.self_occlusion = scene.occlusion && opt.method == Method::exact;
    // docs/physics.md "Occlusion": the exact method only (the paper's model adds every patch).
    if (opt.method == Method::exact) {
        const bool decided = opt.occlusion_pairs == OcclusionPairs::decided && g;
        d.occlusion = make_occlusion_table(scene, d.lights, drawn,
                                           decided ? OcclusionPairs::decided : OcclusionPairs::every,
                                           g ? g->x0 : 0.0, g ? g->z0 : 0.0, g ? g->x1 : 0.0, g ? g->z1 : 0.0);
    }
    return d;
}

void apply_light_size_rule(DrawList& d) {
    if (!has_sized_light(d)) return;
    d.horizontal_circles = 0;
    d.polygon_patches = false;
}

bool has_sized_light(const DrawList& d) {
    return std::any_of(d.lights.begin(), d.lights.end(), [](const Light& l) { return l.radius > 0.0; });
}

const std::vector<Object>& fresnel_kind_objects(const DrawList& d, int kind) {
    const std::vector<Object>* kinds[kFresnelKinds] = {&d.circles, &d.spheres, &d.polygons, &d.cylinders, &d.cones};
    return *kinds[kind];
}

std::array<bool, kFresnelKinds> fresnel_kinds(const DrawList& d) {
    std::array<bool, kFresnelKinds> out{};
    for (int kind = 0; kind < kFresnelKinds; ++kind)
        for (const Object& o : fresnel_kind_objects(d, kind))
            out[size_t(kind)] = out[size_t(kind)] || o.fresnel.kind != FresnelKind::none;
    return out;
}

std::array<int, kFresnelKinds> fresnel_offsets(const DrawList& d) {
    const std::array<bool, kFresnelKinds> has = fresnel_kinds(d);
    std::array<int, kFresnelKinds> out{};
    out.fill(-1);
    int at = 0;
    for (int kind = 0; kind < kFresnelKinds; ++kind)
        if (has[size_t(kind)]) out[size_t(kind)] = at, at += int(fresnel_kind_objects(d, kind).size());
    return out;
}

FloorVariant variant_of(const DrawList& d, Method method, int subsamples, bool direct_light, int sphere_steps) {
    FloorVariant v;
    v.method = method == Method::paper ? Method::paper : Method::exact;
    v.lights = std::max<int>(1, int(d.lights.size()));
    v.circles = int(d.circles.size());
    v.spheres = int(d.spheres.size());
    v.horizontal_circles = d.horizontal_circles;
    v.polygons = int(d.polygons.size());
    v.polygon_patches = d.polygon_patches;
    v.cylinders = int(d.cylinders.size());
    v.cones = int(d.cones.size());
    v.subsamples = subsamples;
    v.direct_light = direct_light;
    v.sphere_steps = sphere_steps;
    v.sized_lights = has_sized_light(d);
    v.concave_cylinders = std::any_of(d.cylinders.begin(), d.cylinders.end(), has_inner_face);
    v.self_occlusion = v.concave_cylinders && d.self_occlusion;
    v.fresnel = fresnel_kinds(d);
    for (int kind = 0; kind < kFresnelKinds; ++kind)
        for (const Object& o : fresnel_kind_objects(d, kind)) {
            v.fresnel_schlick = v.fresnel_schlick || o.fresnel.kind == FresnelKind::schlick;
            v.fresnel_complex = v.fresnel_complex || o.fresnel.kind == FresnelKind::complex;
        }
    if (!d.occlusion.empty()) {
        v.occlusion_mirrors = d.occlusion.mirrors;
        for (int k = 0; k < kOcclusionKinds; ++k) {
            v.blockers[size_t(k)] = int(d.occlusion.blockers[size_t(k)].size());
            v.tested[size_t(k)] = d.occlusion.tested[size_t(k)];
        }
    }
    return v;
}

}  // namespace srefl
