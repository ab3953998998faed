#include "compose/shader_catalog.hpp"

#include "compose/glsl_sources.hpp"

#include <algorithm>

namespace srefl {

std::vector<CatalogShader> shader_catalog(Target target) {
    std::vector<CatalogShader> out;
    // Floor shaders: each method with each set of kinds, one and several of each, one and several
    // lights, both sub-sampling modes; and the empty variant (nothing reaches the floor).
    // {lights, circles, spheres, horizontal circles}: all, none and some discs horizontal.
    struct Kinds {
        int lights, circles, spheres, horizontal_circles;
    };
    const Kinds kinds[] = {{1, 0, 0, 0}, {1, 1, 0, 1}, {1, 1, 0, 0}, {1, 0, 1, 0}, {3, 4, 5, 2}};
    for (Method method : {Method::paper, Method::exact})
        for (const Kinds& k : kinds)
            for (int subsamples : {1, 4}) {
                FloorVariant v;
                v.lights = k.lights;
                v.circles = k.circles;
                v.spheres = k.spheres;
                v.horizontal_circles = k.horizontal_circles;
                v.method = method;
                v.subsamples = subsamples;
                const std::string name = std::string(to_string(method)) + ".c" + std::to_string(v.circles) + "h" +
                                         std::to_string(v.horizontal_circles) + "s" +
                                         std::to_string(v.spheres) + "l" + std::to_string(v.lights) + ".k" +
                                         std::to_string(subsamples);
                out.push_back({"floor_map." + name, "frag", compose_floor_shader(v, FloorStage::map_fragment, target)});
                if (subsamples > 1 && target == Target::gl330)  // the host's runs under a loop cap (GL 3.3 only)
                    out.push_back({"floor_map_runs." + name, "frag",
                                   compose_floor_shader(v, FloorStage::map_chunk_fragment, target)});
                if (subsamples == 1) {  // the camera view and the probe draw one sample a fragment
                    out.push_back({"floor_view." + name, "frag", compose_floor_shader(v, FloorStage::view_fragment, target)});
                    out.push_back({"probe." + name, "frag", compose_probe_shader(v, target, 0)});
                }
            }
    // The second round's kinds and lights with a size: polygons and cylinders beside discs and
    // spheres, point and sized lights, one sample a fragment (map, view, probe) under each method.
    struct More {
        const char* name;
        int circles, spheres, polygons, cylinders;
        bool sized;
    };
    const More more[] = {{"p2y1", 0, 0, 2, 1, false}, {"c1s1p2y1.sized", 1, 1, 2, 1, true}, {"s2.sized", 0, 2, 0, 0, true},
                         {"p1.sized", 0, 0, 1, 0, true}};
    for (Method method : {Method::paper, Method::exact})
        for (const More& m : more) {
            FloorVariant v;
            v.method = method;
            v.lights = 2;
            v.circles = m.circles, v.spheres = m.spheres, v.polygons = m.polygons, v.cylinders = m.cylinders;
            v.polygon_patches = method == Method::paper && !m.sized && m.polygons > 0;
            v.sized_lights = m.sized;
            v.subsamples = 1;
            const std::string name = std::string(to_string(method)) + "." + m.name;
            out.push_back({"floor_map." + name, "frag", compose_floor_shader(v, FloorStage::map_fragment, target)});
            out.push_back({"floor_view." + name, "frag", compose_floor_shader(v, FloorStage::view_fragment, target)});
            out.push_back({"probe." + name, "frag", compose_probe_shader(v, target, 0)});
            FloorVariant shadowed = v;  // the camera view's shadows of the direct light
            shadowed.direct_shadows = true;
            out.push_back({"floor_view_shadows." + name, "frag", compose_floor_shader(shadowed, FloorStage::view_fragment, target)});
            if (m.circles > 0 || m.polygons > 0) {  // the filtered edges: the map's one evaluation, the grazing view's strips
                FloorVariant filtered = v;
                filtered.filtered_edges = true;
                out.push_back({"floor_map_filtered." + name, "frag", compose_floor_shader(filtered, FloorStage::map_fragment, target)});
                filtered.footprint_strips = true;
                out.push_back({"floor_view_filtered_strips." + name, "frag",
                               compose_floor_shader(filtered, FloorStage::view_fragment, target)});
            }
        }
    // The third round's cones (the exact form under both methods), beside a disc, one sample a
    // fragment: the map, the camera view's floor and the probe.
    for (Method method : {Method::paper, Method::exact}) {
        FloorVariant v;
        v.method = method;
        v.lights = 2, v.circles = 1, v.cones = 2, v.subsamples = 1;
        const std::string name = std::string(to_string(method)) + ".c1k2";
        out.push_back({"floor_map." + name, "frag", compose_floor_shader(v, FloorStage::map_fragment, target)});
        out.push_back({"floor_view." + name, "frag", compose_floor_shader(v, FloorStage::view_fragment, target)});
        out.push_back({"probe." + name, "frag", compose_probe_shader(v, target, 0)});
        FloorVariant fresnel = v;  // Fresnel's factor on the cones, Schlick's and the complex index
        fresnel.fresnel[4] = true, fresnel.fresnel_schlick = true, fresnel.fresnel_complex = true;
        out.push_back({"floor_map_fresnel." + name, "frag", compose_floor_shader(fresnel, FloorStage::map_fragment, target)});
        out.push_back({"probe_fresnel." + name, "frag", compose_probe_shader(fresnel, target, 0)});
    }
    // The tabulated spheres (gl/sphere_tables.hpp): their floor parts on every target, their fill
    // on GL's (the host's pass).
    FloorVariant tables;
    tables.lights = 3, tables.spheres = 5, tables.subsamples = 1, tables.sphere_table = 256;
    out.push_back({"floor_map.exact.s5l3.table", "frag", compose_floor_shader(tables, FloorStage::map_fragment, target)});
    out.push_back({"floor_view.exact.s5l3.table", "frag", compose_floor_shader(tables, FloorStage::view_fragment, target)});
    if (target == Target::gl330) out.push_back({"sphere_table_fill.s5l3", "frag", compose_sphere_table_fill_shader(tables)});
    // Objects that block each other (docs/physics.md "Occlusion"): every mirror kind tested
    // against every blocker kind, horizontal discs among them; and spheres blocked by discs only.
    for (bool every : {true, false}) {
        FloorVariant v;
        v.lights = 2;
        v.circles = every ? 3 : 1;
        v.horizontal_circles = every ? 1 : 0;
        v.spheres = 2;
        v.polygons = every ? 1 : 0;
        v.cylinders = every ? 2 : 0;
        v.occlusion_mirrors = v.circles + v.spheres + v.polygons + v.cylinders;
        v.blockers = every ? std::array<int, 4>{3, 2, 1, 2} : std::array<int, 4>{1, 0, 0, 0};
        v.tested = every ? std::array<bool, 4>{true, true, true, true} : std::array<bool, 4>{false, true, false, false};
        const std::string name = every ? "exact.occlusion_every" : "exact.occlusion_spheres_by_discs";
        for (int subsamples : {1, 4}) {
            v.subsamples = subsamples;
            out.push_back({"floor_map." + name + ".k" + std::to_string(subsamples), "frag",
                           compose_floor_shader(v, FloorStage::map_fragment, target)});
        }
        out.push_back({"floor_view." + name, "frag", compose_floor_shader(v, FloorStage::view_fragment, target)});
        out.push_back({"probe." + name, "frag", compose_probe_shader(v, target, 0)});
    }
    out.push_back({"floor_map", "vert", compose_floor_shader({}, FloorStage::fullscreen_vertex, target)});
    // Every file of the drop-in library on its own, as a user would include it (glslang checks
    // the functions a main does not call too).
    for (const auto& [file, text] : glsl_sources()) {
        if (file.rfind("lib/", 0) != 0) continue;
        const std::string name = file.substr(4, file.size() - 4 - 5);  // lib/NAME.glsl
        out.push_back({"lib." + name, "frag",
                       compose_shader("", file, target) +
                           "layout(location = 0) out vec4 srefl_check;\nvoid main() { srefl_check = vec4(0.0); }\n"});
    }
    out.push_back({"floor_view", "vert", compose_floor_shader({}, FloorStage::view_vertex, target)});
    out.push_back({"floor_footprint", "vert", compose_floor_shader({}, FloorStage::footprint_vertex, target)});
    {  // the camera view's footprint route (issue 15): its irradiance stage, one variant of each kind
        FloorVariant v;
        v.circles = 2, v.horizontal_circles = 1, v.spheres = 1, v.polygons = 1, v.cylinders = 1, v.subsamples = 1;
        out.push_back({"floor_view_irradiance", "frag", compose_floor_shader(v, FloorStage::view_irradiance_fragment, target)});
    }
    {  // the camera view's rays (view_pass.cpp): every kind, lights with a size, shadows and occlusion
        FloorVariant v;
        v.circles = 2, v.horizontal_circles = 1, v.spheres = 1, v.polygons = 1, v.cylinders = 1, v.subsamples = 1;
        v.sized_lights = true, v.direct_shadows = true;
        out.push_back({"view_trace", "frag", compose_floor_shader(v, FloorStage::view_trace_fragment, target)});
        FloorVariant faces = v;  // cones, and cylinders with their inner faces
        faces.cones = 2, faces.concave_cylinders = true, faces.self_occlusion = true;
        out.push_back({"view_trace_cones_inner_faces", "frag", compose_floor_shader(faces, FloorStage::view_trace_fragment, target)});
        FloorVariant fresnel = v;  // Fresnel's factor at the mirrors: both formulas, two kinds with it
        fresnel.fresnel = {true, false, true, false}, fresnel.fresnel_schlick = true, fresnel.fresnel_complex = true;
        out.push_back({"view_trace_fresnel", "frag", compose_floor_shader(fresnel, FloorStage::view_trace_fragment, target)});
        FloorVariant cones = faces;  // and on the cones
        cones.fresnel = {true, false, true, false, true}, cones.fresnel_schlick = true;
        out.push_back({"view_trace_fresnel_cones", "frag", compose_floor_shader(cones, FloorStage::view_trace_fragment, target)});
        FloorVariant none;  // no object, point lights: the environment and the floor alone
        none.subsamples = 1;
        out.push_back({"view_trace_empty", "frag", compose_floor_shader(none, FloorStage::view_trace_fragment, target)});
    }
    return out;
}

std::vector<CatalogShader> compute_shader_catalog(ComputeTarget target) {
    std::vector<CatalogShader> out;
    for (const auto& [file, text] : glsl_sources()) {
        const std::string suffix = ".comp.glsl";
        if (file.size() <= suffix.size() || file.compare(file.size() - suffix.size(), suffix.size(), suffix) != 0)
            continue;
        std::string name = file.substr(0, file.size() - suffix.size());
        std::replace(name.begin(), name.end(), '/', '.');  // splat/photons -> splat.photons
        out.push_back({name, "comp", compose_compute_shader(file, 64, target)});
        // The photon pass of a light with a size: the same kernel, its origin on the light's surface.
        if (name == "splat.photons")
            out.push_back({name + "_sized_light", "comp", compose_compute_shader(file, 64, target, true)});
    }
    return out;
}

}  // namespace srefl
