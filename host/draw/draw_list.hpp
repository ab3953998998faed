// What a floor shader draws, computed once per pass and consumed by every pass (the map pass, the
// camera view, the bench) and by `srefl shader`: the lights and objects left after culling, sorted
// (horizontal circles first), counted, and the shader variant they compile to. GL-free.
#pragma once
#include "floor_grid.hpp"
#include "draw/floor_variant.hpp"
#include "draw/occlusion_table.hpp"
#include "method.hpp"
#include "scene.hpp"

#include <array>
#include <vector>

namespace srefl {

struct DrawListOptions {
    Method method = Method::exact;
    // Cull to the objects and lights whose reflection can reach the floor with nonzero
    // reflectance and intensity (ref::reflection_reach); false: every object and light.
    bool cull = true;
    // With cull, also drop those whose patch misses this part of the floor (ref::patch_may_touch).
    const FloorGrid* extent = nullptr;
    // Every light is kept (the camera view's and the bench's direct light shine on the floor
    // whatever the objects reflect); objects are still culled.
    bool every_light = false;
    // Objects that block each other (the exact method, the scene's "occlusion" on): the pairs
    // decided over `extent` (every pair without one), or every pair.
    OcclusionPairs occlusion_pairs = OcclusionPairs::decided;
};

struct DrawList {
    std::vector<Light> lights;
    std::vector<Object> circles;  // horizontal ones (|n.y| = 1) first, scene order otherwise
    std::vector<Object> spheres;
    std::vector<Object> polygons;   // scene order
    std::vector<Object> cylinders;  // scene order
    // Cones (scene order): drawn by the floor and probe passes where no object may block another's
    // light (tools/srefl: the double reference otherwise); no part in the occlusion table yet.
    std::vector<Object> cones;
    // --method paper: each light x polygon pair's characteristic points (SreflPolygonPairs), the
    // exact test where the patch is unbounded; exact: the exact test for every polygon.
    bool polygon_patches = false;
    // The first horizontal_circles circles are horizontal: the floor shader evaluates them by
    // their characteristic points (SREFL_HOST_HORIZONTAL_CIRCLE_COUNT; the paper's closed form is
    // exact for them, so under both methods), the rest by the exact inverse test.
    int horizontal_circles = 0;
    // Which blockers each term's paths are tested against (empty: no occlusion code).
    OcclusionTable occlusion;
    // A concave face's own wall blocks its paths (the scene's occlusion, the exact method).
    bool self_occlusion = false;
};

DrawList make_draw_list(const Scene& scene, const DrawListOptions& options);

// Some drawn light has a radius > 0: the variant compiles the size code (FloorVariant::sized_lights).
bool has_sized_light(const DrawList& drawn);

// A light with a size: every disc, horizontal ones too, and every polygon take their sized closed
// forms (no characteristic points, no polygon patches: those draw a sharp edge, a sized light's
// patch has a penumbra). Decided here, once, for every draw list made (make_draw_list, the
// footprint split); the variant, the block counts and the packer read the list as it is.
void apply_light_size_rule(DrawList& drawn);

// A horizontal circle: the characteristic-point path applies.
bool is_horizontal_circle(const Object& o);

// Fresnel (glsl/floor/fresnel.glsl): per kind (circles, spheres, polygons, cylinders, cones)
// whether some drawn object of it has Fresnel, and where each such kind's objects start in
// SreflFresnel (-1 for a kind without).
std::array<bool, kFresnelKinds> fresnel_kinds(const DrawList& drawn);
std::array<int, kFresnelKinds> fresnel_offsets(const DrawList& drawn);
// The drawn objects of Fresnel's kind `kind` (0 to kFresnelKinds - 1).
const std::vector<Object>& fresnel_kind_objects(const DrawList& drawn, int kind);

// The floor shader's variant for a draw list: its counts, the method, and the pass's choices.
FloorVariant variant_of(const DrawList& drawn, Method method, int subsamples = 4, bool direct_light = false,
                        int sphere_steps = 0);

}  // namespace srefl
