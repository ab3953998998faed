#include "bench/cost_suite.hpp"

#include <cstdio>
#include <map>
#include <stdexcept>

namespace srefl::bench {
namespace {

// The real-time floor with the lights' direct irradiance, one light, one sample a fragment, and
// these objects. One object of a kind, so every loop left in the code (over lights, objects,
// sub-samples) runs once: the fragment's count is then its count per execution.
FloorVariant floor_with(int circles, int horizontal_circles, int spheres, Method method = Method::exact, int steps = 0,
                        bool sized = false) {
    FloorVariant v;
    v.method = method, v.lights = 1, v.circles = circles, v.horizontal_circles = horizontal_circles, v.spheres = spheres;
    v.subsamples = 1, v.direct_light = true, v.sphere_steps = steps, v.sized_lights = sized;
    return v;
}

// The exact sphere read from its table (gl/sphere_tables.hpp) of side n.
FloorVariant floor_with_sphere_table(int n) {
    FloorVariant v = floor_with(0, 0, 1);
    v.sphere_table = n;
    return v;
}

// The same with the flat mirrors' edges filtered over the pixel's footprint (FloorVariant::filtered_edges).
FloorVariant filtered(FloorVariant v) {
    v.filtered_edges = true;
    return v;
}

// The same with the lights' radii (FloorVariant::sized_lights).
FloorVariant sized(FloorVariant v) {
    v.sized_lights = true;
    return v;
}

// The same with one polygon (its pairs under the paper's method) or one cylinder.
FloorVariant floor_with_mirror(int polygons, int cylinders, Method method = Method::exact) {
    FloorVariant v = floor_with(0, 0, 0, method);
    v.polygons = polygons, v.polygon_patches = polygons > 0 && method == Method::paper, v.cylinders = cylinders;
    return v;
}

// The same with one cone (its side, the exact form under both methods and any light).
FloorVariant floor_with_cone() {
    FloorVariant v = floor_with(0, 0, 0);
    v.cones = 1;
    return v;
}

// Objects that block each other (docs/physics.md "Occlusion"): the variant's one mirror tested
// against one blocker of the given kind (0 disc, 1 sphere, ...): the mirror's reflection point and
// the blocker's two segment tests.
FloorVariant occluded(FloorVariant v, int mirror_kind, int blocker_kind) {
    v.occlusion_mirrors = v.circles + v.spheres + v.polygons + v.cylinders;
    v.tested[size_t(mirror_kind)] = true;
    v.blockers[size_t(blocker_kind)] = 1;
    return v;
}

// Fresnel (docs/physics.md "Fresnel") on the variant's objects, the complex index's form: its
// factor at the reflection point (a flat mirror's dot product, a curved one's second solve).
FloorVariant with_fresnel(FloorVariant v) {
    v.fresnel = {v.circles > 0, v.spheres > 0, v.polygons > 0, v.cylinders > 0};
    v.fresnel_complex = true;
    return v;
}

}  // namespace

std::vector<CostCase> cost_cases() {
    return {
        {"floor", "the empty floor: 1 sample, 1 light's direct irradiance, no object", floor_with(0, 0, 0)},
        {"disc_points", "horizontal disc by its characteristic points (both methods)", floor_with(1, 1, 0)},
        {"disc_exact", "tilted disc, the exact inverse test", floor_with(1, 0, 0)},
        {"disc_sized", "disc, a light with a size: the sized closed form (its penumbra's lens area)",
         floor_with(1, 0, 0, Method::exact, 0, true)},
        {"disc_filtered", "disc, point light, its edge filtered over the pixel's footprint (the real-time default)",
         filtered(floor_with(1, 0, 0))},
        {"disc_sized_filtered", "disc, a light with a size, its edge filtered: the footprint and the trace in quadrature",
         filtered(floor_with(1, 0, 0, Method::exact, 0, true))},
        {"sphere_paper", "sphere, the paper's model", floor_with(0, 0, 1, Method::paper)},
        {"sphere_paper_filtered", "sphere, the paper's model, its tangency disc's edge filtered",
         filtered(floor_with(0, 0, 1, Method::paper))},
        {"sphere_exact", "sphere, exact: 2 Halley steps (the default)", floor_with(0, 0, 1)},
        {"sphere_exact_halley_1", "sphere, exact: 1 Halley step", floor_with(0, 0, 1, Method::exact, 1)},
        {"sphere_exact_halley_3", "sphere, exact: 3 Halley steps", floor_with(0, 0, 1, Method::exact, 3)},
        {"sphere_exact_sized", "sphere, exact, a light with a size: the integral over the mirror's normals (12 azimuths)",
         floor_with(0, 0, 1, Method::exact, 0, true)},
        {"sphere_exact_cut_off", "sphere, exact, a fragment past the cutoff (its cheapest path)", floor_with(0, 0, 1),
         CostPath::shortest},
        {"sphere_table", "sphere, exact, read from its table: one bilinear fetch (any table size)",
         floor_with_sphere_table(256)},
        {"sphere_table_sized",
         "sphere, exact, a light with a size, read from its table (the real-time default): the fetch of sphere_table",
         sized(floor_with_sphere_table(256))},
        {"polygon_exact", "polygon (16 vertex slots), the exact inverse test", floor_with_mirror(1, 0)},
        {"polygon_points", "polygon by its characteristic points (paper; the exact test where unbounded)",
         floor_with_mirror(1, 0, Method::paper)},
        {"polygon_filtered", "polygon (16 vertex slots), its edges filtered over the pixel's footprint",
         filtered(floor_with_mirror(1, 0))},
        {"polygon_sized", "polygon, a light with a size: the sized closed form (its trace clipped by the outline)",
         sized(floor_with_mirror(1, 0))},
        {"cylinder_exact", "cylinder's side, exact: 2 Halley steps (both methods)", floor_with_mirror(0, 1)},
        {"cylinder_sized", "cylinder's side, a light with a size: the sized form (the field's 7-point rule, the rims' strip)",
         sized(floor_with_mirror(0, 1))},
        {"cone_exact", "cone's side, exact: the outer arcs' roots by Illinois steps (both methods, any light)",
         floor_with_cone()},
        {"disc_exact_fresnel", "tilted disc, exact, with Fresnel's complex index (theta from the virtual light)",
         with_fresnel(floor_with(1, 0, 0))},
        {"sphere_exact_fresnel", "sphere, exact, with Fresnel's complex index (theta at the solved reflection point)",
         with_fresnel(floor_with(0, 0, 1))},
        {"polygon_exact_fresnel", "polygon, exact, with Fresnel's complex index", with_fresnel(floor_with_mirror(1, 0))},
        {"cylinder_exact_fresnel", "cylinder's side, exact, with Fresnel's complex index (theta at the solved point)",
         with_fresnel(floor_with_mirror(0, 1))},
        {"disc_exact_occluded", "tilted disc, exact, its path tested against one sphere (S: the plane crossing)",
         occluded(floor_with(1, 0, 0), 0, 1)},
        {"sphere_exact_occluded", "sphere, exact, its path tested against one disc (S: a second Alhazen solve)",
         occluded(floor_with(0, 0, 1), 1, 0)},
    };
}

std::vector<CostRow> measure_costs(const std::vector<CostCase>& cases) {
    auto fragment_shader = [](const FloorVariant& v) {
        return compose_floor_shader(v, FloorStage::map_fragment, Target::vk450);
    };
    std::vector<CostRow> rows;
    for (const CostCase& c : cases) {
        CostRow r{c, shader_cost(fragment_shader(c.variant), "frag"), {}, {}};
        r.fragment = c.path == CostPath::all ? r.cost.all : r.cost.shortest_path;
        rows.push_back(r);
    }
    if (rows.empty()) return rows;
    // A term is its row less the empty floor. Where the row's object loop stays a loop (the
    // sphere's, whose `continue` spirv-opt's unroller does not take), the loops around it
    // (lights, sub-samples) stay too: such a row is compared with the empty floor compiled with
    // its loops kept, so that the term holds the control of its own loop only (one trip).
    const SpirvCost empty = rows.front().cost;
    const SpirvCost empty_kept = shader_cost(fragment_shader(cases.front().variant), "frag", Loops::kept);
    for (CostRow& r : rows) {
        const SpirvCost& base = r.cost.loops_left > 0 && empty_kept.loops_left < r.cost.loops_left ? empty_kept : empty;
        r.term = r.fragment - (r.source.path == CostPath::all ? base.all : base.shortest_path);
    }
    return rows;
}

std::vector<CostRow> bench_cost_table(std::string& why_not) {
    why_not = spirv_tools_missing();
    std::vector<CostRow> rows;
    if (why_not.empty()) {
        try {
            rows = measure_costs(cost_cases());
        } catch (const std::exception& e) {
            why_not = e.what();
            rows.clear();
        }
    }
    if (!why_not.empty()) {
        std::fprintf(stderr, "[bench] no instruction counts: %s\n", why_not.c_str());
        return rows;
    }
    for (const CostRow& r : rows)
        std::fprintf(stderr,
                     "[bench] cost %-22s ALU %4d  transcendental %3d  texture %2d  branch %2d  | term: ALU %4d  "
                     "transcendental %3d  texture %2d  branch %2d%s\n",
                     r.source.name.c_str(), r.fragment.alu, r.fragment.transcendental, r.fragment.texture,
                     r.fragment.branch, r.term.alu, r.term.transcendental, r.term.texture, r.term.branch,
                     r.source.path == CostPath::shortest ? "  (cheapest path)" : "");
    return rows;
}

void attach_shader_costs(std::vector<BenchRow>& rows) {
    std::map<FloorVariant, InstructionMix> counted;
    try {
        for (BenchRow& r : rows) {
            if (!r.shader) continue;
            const FloorVariant& v = *r.shader;
            if (v.lights != 1 || v.circles > 1 || v.spheres > 1 || v.subsamples != 1) continue;
            auto it = counted.find(v);
            if (it == counted.end())
                it = counted.emplace(v, shader_cost(compose_floor_shader(v, FloorStage::map_fragment, Target::vk450),
                                                    "frag").all).first;
            r.has_cost = true, r.cost = it->second;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "[bench] no instruction counts on the timed rows: %s\n", e.what());
        for (BenchRow& r : rows) r.has_cost = false;
    }
}

}  // namespace srefl::bench
