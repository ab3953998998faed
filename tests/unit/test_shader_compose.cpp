// Per-scene composition (issue 6): a scene compiles in only the object kinds and the method it
// uses. Checked on the text itself, case-insensitively, comments included: a circle-only shader
// holds no "sphere" anywhere, a sphere-only one no "circle".
#include "compose/shader_compose.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cctype>

namespace {

using namespace srefl;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

const Target kTargets[] = {Target::gl330, Target::es300, Target::vk450};

TEST(ShaderCompose, CircleOnlyHoldsNoSphere) {
    for (Target t : kTargets)
        for (Method m : {Method::paper, Method::exact}) {
            const std::string s = lower(compose_floor_shader({m, 2, 3, 0, 1}, FloorStage::map_fragment, t));
            EXPECT_EQ(s.find("sphere"), std::string::npos) << to_string(t);
            EXPECT_NE(s.find("srefl_circle_irradiance_exact"), std::string::npos);
        }
}

TEST(ShaderCompose, SphereOnlyHoldsNoCircle) {
    for (Target t : kTargets)
        for (Method m : {Method::paper, Method::exact}) {
            const std::string s = lower(compose_floor_shader({m, 1, 0, 2}, FloorStage::map_fragment, t));
            EXPECT_EQ(s.find("circle"), std::string::npos) << to_string(t) << " " << to_string(m);
            EXPECT_NE(s.find(m == Method::paper ? "srefl_sphere_irradiance_paper" : "srefl_sphere_irradiance_exact"),
                      std::string::npos);
        }
}

TEST(ShaderCompose, PaperDiscsUseTheirCharacteristicPoints) {
    // All horizontal: the paper's per-fragment test only, no exact disc code.
    const std::string flat = compose_floor_shader({Method::paper, 2, 3, 0, 3}, FloorStage::map_fragment, Target::gl330);
    EXPECT_NE(flat.find("float srefl_circle_irradiance_patch("), std::string::npos);
    EXPECT_EQ(flat.find("float srefl_circle_irradiance_exact("), std::string::npos);
    // Some tilted: those stay exact.
    const std::string mixed = compose_floor_shader({Method::paper, 2, 3, 0, 1}, FloorStage::map_fragment, Target::gl330);
    EXPECT_NE(mixed.find("float srefl_circle_irradiance_patch("), std::string::npos);
    EXPECT_NE(mixed.find("float srefl_circle_irradiance_exact("), std::string::npos);
    // The exact method too: for horizontal discs the paper's circle is the exact lit region.
    const std::string exact = compose_floor_shader({Method::exact, 2, 3, 0, 3}, FloorStage::map_fragment, Target::gl330);
    EXPECT_NE(exact.find("float srefl_circle_irradiance_patch("), std::string::npos);
    EXPECT_EQ(exact.find("float srefl_circle_irradiance_exact("), std::string::npos);
}

// Lights with a size (issue 11): a scene of point lights compiles none of the size code, in any
// stage, target, method or kind; a sized one takes the sized closed form for every disc
// (horizontal ones too: their penumbra) and declares the radii.
TEST(ShaderCompose, PointLightsHoldNoSizeCode) {
    for (Target t : kTargets)
        for (Method m : {Method::paper, Method::exact})
            for (FloorStage st : {FloorStage::map_fragment, FloorStage::view_fragment}) {
                FloorVariant v{m, 2, 3, 2, 1};
                const std::string s = lower(compose_floor_shader(v, st, t));
                for (const char* word : {"sized", "light_size", "overlap_fraction", "penumbra", "radius rho"})
                    EXPECT_EQ(s.find(word), std::string::npos) << word << " " << to_string(t) << " " << to_string(m);
                v.sized_lights = true;
                const std::string z = compose_floor_shader(v, st, t);
                EXPECT_NE(z.find("float srefl_circle_irradiance_sized("), std::string::npos);
                EXPECT_NE(z.find("srefl_light_size[SREFL_HOST_LIGHT_COUNT]"), std::string::npos);
                EXPECT_EQ(z.find("float srefl_circle_irradiance_patch("), std::string::npos);
                EXPECT_EQ(z.find("float srefl_circle_irradiance_exact("), std::string::npos);
                EXPECT_NE(z.find("#define SREFL_HOST_HORIZONTAL_CIRCLE_COUNT 0"), std::string::npos);
            }
    // Spheres alone: exact, the integral over the mirror's normals with the radii; the paper's
    // method, the point formula at the light's center (no size code); a sphere table, one fetch
    // (its fill holds the size); point lights, none of it.
    FloorVariant spheres{Method::exact, 1, 0, 2, 0};
    for (FloorStage st : {FloorStage::map_fragment, FloorStage::view_fragment}) {
        spheres.sized_lights = false;
        const std::string point = lower(compose_floor_shader(spheres, st, Target::gl330));
        EXPECT_EQ(point.find("sized"), std::string::npos);
        EXPECT_EQ(point.find("light_size"), std::string::npos);
        spheres.sized_lights = true;
        const std::string z = compose_floor_shader(spheres, st, Target::gl330);
        EXPECT_NE(z.find("float srefl_sphere_irradiance_exact_sized("), std::string::npos);
        EXPECT_NE(z.find("srefl_light_size[SREFL_HOST_LIGHT_COUNT]"), std::string::npos);
        EXPECT_EQ(z.find("float srefl_sphere_irradiance_exact("), std::string::npos) << "the point form is not called";
        FloorVariant paper = spheres;
        paper.method = Method::paper;
        EXPECT_EQ(lower(compose_floor_shader(paper, st, Target::gl330)).find("sized"), std::string::npos);
        FloorVariant table = spheres;
        table.sphere_table = 64;
        EXPECT_EQ(lower(compose_floor_shader(table, st, Target::gl330)).find("sized"), std::string::npos);
    }
    // The table's fill: the integral where a light has a size, the point solve where none has.
    FloorVariant fill{Method::exact, 1, 0, 2, 0};
    fill.sphere_table = 64;
    EXPECT_EQ(lower(compose_sphere_table_fill_shader(fill)).find("sized"), std::string::npos);
    fill.sized_lights = true;
    const std::string zf = compose_sphere_table_fill_shader(fill);
    EXPECT_NE(zf.find("float srefl_sphere_irradiance_exact_sized("), std::string::npos);
    EXPECT_NE(zf.find("srefl_light_size[SREFL_HOST_LIGHT_COUNT]"), std::string::npos);
    // The probe: exact, the same integral at its receivers; point lights, none of it.
    FloorVariant probe{Method::exact, 1, 0, 2, 0};
    EXPECT_EQ(lower(compose_probe_shader(probe, Target::gl330, 0)).find("sized"), std::string::npos);
    probe.sized_lights = true;
    const std::string zp = compose_probe_shader(probe, Target::gl330, 0);
    EXPECT_NE(zp.find("srefl_sphere_irradiance_exact_sized(F, N, L, I, srefl_light_size[light].x"), std::string::npos);
}

TEST(ShaderCompose, MethodNotUsedIsLeftOut) {
    const std::string exact = compose_floor_shader({Method::exact, 1, 1, 1}, FloorStage::map_fragment, Target::gl330);
    // Definitions, not mentions: a library comment may name its twin.
    EXPECT_EQ(exact.find("vec3 srefl_circle_patch_paper("), std::string::npos);
    EXPECT_EQ(exact.find("float srefl_sphere_irradiance_paper("), std::string::npos);
    const std::string paper = compose_floor_shader({Method::paper, 1, 1, 1}, FloorStage::map_fragment, Target::gl330);
    EXPECT_EQ(paper.find("float srefl_sphere_irradiance_exact("), std::string::npos);
    EXPECT_NE(paper.find("float srefl_sphere_irradiance_paper("), std::string::npos);
}

// The tabulated spheres (issue 15): only where asked for, and then one fetch a fragment, no solver
// in the floor shader (the fill holds it); the paper's method never tabulates.
TEST(ShaderCompose, SphereTablesOnlyWhereAsked) {
    FloorVariant solved{Method::exact, 2, 0, 3};
    const std::string plain = lower(compose_floor_shader(solved, FloorStage::map_fragment, Target::gl330));
    EXPECT_EQ(plain.find("table"), std::string::npos);
    FloorVariant tables = solved;
    tables.sphere_table = 128;
    for (FloorStage stage : {FloorStage::map_fragment, FloorStage::view_fragment})
        for (Target target : {Target::gl330, Target::es300, Target::vk450}) {
            const std::string s = compose_floor_shader(tables, stage, target);
            EXPECT_NE(s.find("float srefl_floor_sphere_table("), std::string::npos);
            EXPECT_EQ(s.find("float srefl_sphere_irradiance_exact("), std::string::npos);
            EXPECT_EQ(s.find("alhazen"), std::string::npos);
        }
    EXPECT_NE(compose_sphere_table_fill_shader(tables).find("float srefl_sphere_irradiance_exact("), std::string::npos);
    tables.method = Method::paper;
    EXPECT_EQ(lower(compose_floor_shader(tables, FloorStage::map_fragment, Target::gl330)).find("table"), std::string::npos);
}

TEST(ShaderCompose, NothingToDrawHoldsNoObjectCode) {
    const std::string s = lower(compose_floor_shader({Method::exact, 1, 0, 0}, FloorStage::map_fragment, Target::gl330));
    EXPECT_EQ(s.find("circle"), std::string::npos);
    EXPECT_EQ(s.find("sphere"), std::string::npos);
    EXPECT_NE(s.find("srefl_host_object_terms(f, l, i, light) (vec3(0.0))"), std::string::npos);
}

// Polygons and cylinders (issue 12): a scene without them compiles none of their code, and a
// scene of one kind none of the others'.
TEST(ShaderCompose, PolygonsAndCylindersOnlyWhereUsed) {
    for (Target t : kTargets)
        for (Method m : {Method::paper, Method::exact}) {
            const std::string others = lower(compose_floor_shader({m, 2, 3, 2, 1}, FloorStage::map_fragment, t));
            EXPECT_EQ(others.find("polygon"), std::string::npos) << to_string(t) << " " << to_string(m);
            EXPECT_EQ(others.find("cylinder"), std::string::npos) << to_string(t) << " " << to_string(m);
            FloorVariant polygons{m, 2};
            polygons.polygons = 3;
            polygons.polygon_patches = m == Method::paper;
            const std::string p = lower(compose_floor_shader(polygons, FloorStage::map_fragment, t));
            EXPECT_EQ(p.find("cylinder"), std::string::npos);
            EXPECT_EQ(p.find("sphere"), std::string::npos);
            EXPECT_EQ(p.find("circle"), std::string::npos);
            EXPECT_NE(p.find("float srefl_polygon_irradiance_exact("), std::string::npos);  // the fallback
            // The characteristic points (and their block) under the paper's method only.
            EXPECT_EQ(p.find("float srefl_polygon_irradiance_patch(") != std::string::npos, m == Method::paper);
            EXPECT_EQ(p.find("sreflpolygonpairs") != std::string::npos, m == Method::paper);
            FloorVariant cylinders{m, 1};
            cylinders.cylinders = 2;
            const std::string c = lower(compose_floor_shader(cylinders, FloorStage::map_fragment, t));
            EXPECT_EQ(c.find("polygon"), std::string::npos);
            EXPECT_EQ(c.find("circle"), std::string::npos);
            EXPECT_NE(c.find("float srefl_cylinder_irradiance_exact("), std::string::npos);  // both methods
            EXPECT_NE(c.find("srefl_floor_cylinders(f, l, i, light)"), std::string::npos);
        }
}

// The camera view's rays (FloorStage::view_trace_fragment): the cones' trace and shadows only
// where the scene has cones, the inner faces' branch compiled in only where a cylinder mirrors
// on its inside (SREFL_HOST_CONCAVE_CYLINDERS, as floor/cylinders.glsl's).
TEST(ShaderCompose, TraceKindsOnlyWhereUsed) {
    for (Target t : kTargets) {
        FloorVariant discs{Method::exact, 1, 2};
        discs.direct_shadows = true;
        const std::string d = lower(compose_floor_shader(discs, FloorStage::view_trace_fragment, t));
        EXPECT_EQ(d.find("cone"), std::string::npos) << to_string(t);
        EXPECT_EQ(d.find("cylinder"), std::string::npos) << to_string(t);
        FloorVariant tubes{Method::exact, 1};
        tubes.cylinders = 2, tubes.direct_shadows = true;
        const std::string c = lower(compose_floor_shader(tubes, FloorStage::view_trace_fragment, t));
        EXPECT_EQ(c.find("cone"), std::string::npos) << to_string(t);
        EXPECT_NE(c.find("srefl_trace_cylinders(o, d, skip, t0, h);"), std::string::npos);
        EXPECT_EQ(c.find("#define srefl_host_concave_cylinders"), std::string::npos) << "no inner face drawn";
        tubes.concave_cylinders = true;
        const std::string inner = lower(compose_floor_shader(tubes, FloorStage::view_trace_fragment, t));
        EXPECT_NE(inner.find("#define srefl_host_concave_cylinders"), std::string::npos);
        EXPECT_NE(inner.find("bool leaving_inner"), std::string::npos);
        FloorVariant cones{Method::exact, 1};
        cones.cones = 3, cones.direct_shadows = true;
        const std::string k = lower(compose_floor_shader(cones, FloorStage::view_trace_fragment, t));
        EXPECT_NE(k.find("srefl_trace_cones(o, d, skip, t0, h);"), std::string::npos);
        EXPECT_NE(k.find("srefl_view_cones_visibility(f, l)"), std::string::npos);
        cones.direct_shadows = false;
        const std::string unshadowed = lower(compose_floor_shader(cones, FloorStage::view_trace_fragment, t));
        EXPECT_EQ(unshadowed.find("srefl_segment_meets_cone"), std::string::npos);
    }
}

TEST(ShaderCompose, VersionLineFirstAndIncludesResolved) {
    const std::pair<Target, const char*> expected[] = {
        {Target::gl330, "#version 330 core\n"}, {Target::es300, "#version 300 es\n"}, {Target::vk450, "#version 450\n"}};
    for (const auto& [t, version] : expected) {
        const std::string s = compose_floor_shader({Method::exact, 1, 1, 1}, FloorStage::map_fragment, t);
        EXPECT_EQ(s.rfind(version, 0), 0u);
        EXPECT_EQ(s.find("#include"), std::string::npos);
    }
}

}  // namespace

// Filtered edges (issue 11 item 3): only a variant that asks for them, and only where one
// evaluation a pixel draws the edge (the camera view, the map of subsamples 1), compiles the
// footprint code; the floor command's refined means (subsamples 4) hold none of it.
TEST(ShaderCompose, FilteredEdgesOnlyWhereAskedAndOneSampleAPixel) {
    const char* words[] = {"filtered", "footprint", "dfdx"};
    for (Target t : kTargets)
        for (Method m : {Method::paper, Method::exact}) {
            FloorVariant v{m, 2, 3, 2, 1};  // 2 lights, 3 discs (1 horizontal), 2 spheres
            v.polygons = 2;
            for (int subsamples : {1, 4}) {
                v.subsamples = subsamples;
                v.filtered_edges = false;
                const std::string plain = lower(compose_floor_shader(v, FloorStage::map_fragment, t));
                for (const char* w : words) EXPECT_EQ(plain.find(w), std::string::npos) << w << " " << subsamples;
                v.filtered_edges = true;
                const std::string map = compose_floor_shader(v, FloorStage::map_fragment, t);
                if (subsamples == 4) {
                    for (const char* w : words) EXPECT_EQ(lower(map).find(w), std::string::npos) << w << " refined map";
                } else {
                    EXPECT_NE(map.find("float srefl_circle_irradiance_filtered("), std::string::npos);
                    EXPECT_NE(map.find("float srefl_polygon_irradiance_filtered("), std::string::npos);
                    EXPECT_NE(map.find("vec3 srefl_pixel_footprint_x;"), std::string::npos);
                    // every disc filtered: none by its characteristic points, none by the step
                    EXPECT_EQ(map.find("float srefl_circle_irradiance_patch("), std::string::npos);
                    EXPECT_EQ(map.find("float srefl_circle_irradiance_exact("), std::string::npos);
                    EXPECT_EQ(map.find("float srefl_polygon_irradiance_patch("), std::string::npos);
                    // the paper's sphere has the disc's hard edge; the exact one's field falls to 0
                    EXPECT_EQ(map.find("float srefl_sphere_irradiance_paper_filtered(") != std::string::npos,
                              m == Method::paper);
                    // point lights: no radii block
                    EXPECT_EQ(map.find("srefl_light_size"), std::string::npos);
                }
            }
            v.subsamples = 1;
            v.filtered_edges = false;
            const std::string view_plain = lower(compose_floor_shader(v, FloorStage::view_fragment, t));
            for (const char* w : {"filtered", "footprint_"}) EXPECT_EQ(view_plain.find(w), std::string::npos) << w;
            v.filtered_edges = true;
            v.sized_lights = true;
            const std::string view = compose_floor_shader(v, FloorStage::view_fragment, t);
            EXPECT_NE(view.find("srefl_floor_reflected_filtered(F, Fx, Fy, g)"), std::string::npos);
            // The split of long footprints only where the view asks for it (a view that grazes).
            EXPECT_NE(view.find("#define SREFL_HOST_FOOTPRINT_MAX_STRIPS 1\n"), std::string::npos);
            EXPECT_EQ(view.find("#define SREFL_HOST_FOOTPRINT_STRIP_ASPECT"), std::string::npos);
            v.footprint_strips = true;
            const std::string grazing = compose_floor_shader(v, FloorStage::view_fragment, t);
            EXPECT_NE(grazing.find("#define SREFL_HOST_FOOTPRINT_MAX_STRIPS " + std::to_string(kFootprintMaxStrips) + "\n"),
                      std::string::npos);
            EXPECT_NE(grazing.find("#define SREFL_HOST_FOOTPRINT_STRIP_ASPECT 3.000\n"), std::string::npos);
            EXPECT_NE(compose_floor_shader(v, FloorStage::map_fragment, t).find("SREFL_HOST_FOOTPRINT_MAX_STRIPS 1\n"),
                      std::string::npos) << "a map's square cells are never split";
            v.footprint_strips = false;
            EXPECT_NE(view.find("srefl_light_size[light].x"), std::string::npos) << "a sized light's trace joins the pixel's";
        }
}
