// The key of a floor shader: what a pass draws, decided by the packing layer (make_draw_list,
// variant_of) and read by the composition (host/compose/shader_compose.hpp), which writes only the
// code it names.
#pragma once
#include "method.hpp"

#include <array>

namespace srefl {

// The mirror kinds Fresnel's factor takes, in the order of SreflFresnel and of FloorVariant::fresnel:
// circles, spheres, polygons, cylinders, cones.
constexpr int kFresnelKinds = 5;

// What a floor shader is compiled for: the key of its cache.
struct FloorVariant {
    Method method = Method::exact;  // paper or exact (splat has its own passes)
    int lights = 1;                 // >= 1
    int circles = 0;                // objects of each kind drawn (after culling)
    int spheres = 0;
    // How many of the circles (sorted first) are horizontal (SREFL_HOST_HORIZONTAL_CIRCLE_COUNT,
    // DrawList::horizontal_circles): those are evaluated by their precomputed characteristic
    // points (glsl/floor/circle_patches.glsl), the rest by the exact inverse test; under both
    // methods, as the closed form is exact for horizontal circles.
    int horizontal_circles = 0;
    int polygons = 0;   // flat convex polygons (glsl/floor/polygons.glsl)
    // The polygons by their characteristic points where bounded (DrawList::polygon_patches:
    // --method paper), the exact test otherwise; false: the exact test for all.
    bool polygon_patches = false;
    int cylinders = 0;  // cylinders' side surfaces, exact under both methods (glsl/floor/cylinders.glsl)
    int cones = 0;      // cones' side surfaces, exact under both methods (glsl/floor/cones.glsl)
    // Sub-samples per pixel side of the map pass: ref::kBaseSubsamples with edge refinement (the
    // floor command's pixel means), or 1: one evaluation at the pixel's center, no refinement
    // (what a real-time floor pass pays per fragment).
    int subsamples = 4;
    // Adds the lights' direct irradiance I cos/d^2 to the map: the floor pass an app draws anyway,
    // as the baseline the reflection's cost is measured against (srefl bench), not the contract's map.
    bool direct_light = false;
    // The exact sphere's Halley steps (SREFL_SPHERE_IRRADIANCE_EXACT_STEPS); 0: the library's
    // default (2). srefl bench measures 1 and 3 beside it: the solver's error against its time.
    int sphere_steps = 0;
    // Some light has a radius > 0: discs take srefl_circle_irradiance_sized (under either
    // method) with the light's radius from SreflLightSizes; spheres keep the point formula at the
    // light's center (their closed form, host/reference/sized_light.hpp). false: none of the size code.
    bool sized_lights = false;
    // The camera view's floor (FloorStage::view_fragment) shadows the lights' direct light: per
    // light, the visibility of the light from F through every object drawn (a point light: the
    // segment tests F -> L, glsl/lib/segment_meets_*.glsl; a light with a size: the soft-shadow
    // closed forms glsl/lib/*_light_visibility.glsl, cylinders hard from the light's center).
    // Set by the view pass where some object may shadow the visible floor (draw/shadow_pairs.hpp);
    // false: none of the shadow code. No part in the map and probe stages.
    bool direct_shadows = false;
    // Some drawn cylinder mirrors on its inner face (docs/physics.md "Concave faces"):
    // srefl_cylinder_inner_paths per cylinder whose side says so (SreflCylinders' side), and the
    // number of lit paths in the edge test (the caustic's folds). self_occlusion: their own walls
    // block their paths (the scene's occlusion, the exact method). false: none of that code.
    bool concave_cylinders = false;
    bool self_occlusion = false;
    // The exact spheres tabulated: the side n of each light x sphere's table (host/gl/sphere_tables.hpp,
    // glsl/floor/sphere_tables.glsl), one fetch a fragment instead of the solve; 0: the solve (the
    // default, and what every map takes). Ignored under the paper's method.
    int sphere_table = 0;
    // The flat mirrors' patch edges (discs, polygons, the paper's sphere) filtered over the pixel's
    // footprint on the floor, in quadrature with the light's own trace (docs/physics.md, "Filtered
    // edges"): the real-time passes' form, where one evaluation a pixel would draw a staircase. Takes
    // effect in the camera view and in the map pass of subsamples 1 (the grid cell as footprint);
    // the floor command's refined means need none. false: none of its code. Every disc then takes
    // srefl_circle_irradiance_filtered (horizontal ones too: their closed form has no edge to blur).
    bool filtered_edges = false;
    // With filtered_edges, in the camera view: a pixel's footprint longer than
    // kFootprintStripAspect times its width is split into strips (at most kFootprintMaxStrips: host/compose/shader_compose.hpp),
    // each filtered (glsl/floor/pixel_footprint.glsl). Set by the view pass where some pixel of
    // the visible floor has such a footprint (view_footprint_aspect); false: one evaluation a
    // pixel, none of the split's code (a map's square cells, a view from above).
    bool footprint_strips = false;
    // The camera view's shading samples per pixel (srefl render --samples N): the reflected term at
    // N points of the pixel's parallelogram on the floor, each filtered over its share when
    // filtered_edges. >= 1; the map pass ignores it.
    int view_samples = 1;
    // Objects that block each other (docs/physics.md "Occlusion", glsl/floor/occlusion.glsl; the
    // draw list's OcclusionTable): the terms per light of SreflOcclusion's masks, 0 for none (then
    // no occlusion code at all); per blocker kind (circles, spheres, polygons, cylinders) how
    // many blockers the block holds (0: that kind's segment test is not compiled); per mirror
    // kind whether its terms' paths are tested (false: its loop keeps today's code).
    int occlusion_mirrors = 0;
    std::array<int, 4> blockers{};
    std::array<bool, 4> tested{};
    // Fresnel (docs/physics.md "Fresnel", glsl/floor/fresnel.glsl): per mirror kind (circles,
    // spheres, polygons, cylinders, cones) whether some drawn object of it has Fresnel (its hook scales
    // its terms), and which formulas the scene uses; all false: none of the Fresnel code.
    std::array<bool, kFresnelKinds> fresnel{};
    bool fresnel_schlick = false;
    bool fresnel_complex = false;
    bool operator<(const FloorVariant& o) const;
};

}  // namespace srefl
