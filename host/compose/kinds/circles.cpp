// Discs (glsl/floor/circles.glsl): the composition's row of the kind.
#include "compose/mirror_kind.hpp"

#include <algorithm>

namespace srefl::compose {
namespace {

const char* const kDisc = "srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz, srefl_circle_center[k].w, "
                          "srefl_circle_normal[k].w)";
// Both rim forms behind the bound test of floor/circle_band.glsl (SREFL_HOST_CIRCLE_NEAR): a wave
// away from every rim runs the point formula only (the forms' own fast paths, decided before their cost).
const char* const kDiscNear = "srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz, srefl_circle_center[k].w, "
                              "srefl_circle_normal[k].w, e)";

// Horizontal discs (sorted first) are summed by their characteristic points, computed once per
// light x disc in double on the host: for them the paper's closed form IS the exact lit region
// (docs/physics.md: the projection from L' is a homothety), one distance test a fragment, and
// precise where float32 cannot hold the disc and the light (a patch 4e4 away). Tilted discs,
// which have no closed form, take the exact inverse test.
// A light with a size: every disc (the draw list then counts no horizontal one) takes the sized
// closed form, the point formula times the fraction of the cone to the virtual sphere that passes
// the aperture. Filtered edges: every disc takes that fraction with the pixel's footprint added
// to the trace.
void floor_terms(TermsContext& c) {
    const FloorVariant& v = c.v;
    std::ostringstream& defines = c.text.defines;
    const int horizontal = (v.sized_lights || c.filtered) ? 0 : std::clamp(v.horizontal_circles, 0, v.circles);
    defines << "#define SREFL_HOST_CIRCLE_COUNT " << v.circles << "\n"
            << "#define SREFL_HOST_HORIZONTAL_CIRCLE_COUNT " << horizontal << "\n"
            << "#define SREFL_HOST_CIRCLE_PATCH_TERMS(F, L, light) "
            << (horizontal > 0 ? "srefl_floor_circle_patches(F, L, light)" : "vec3(0.0)") << "\n";
    if (horizontal > 0) {
        c.text.file("lib/circle_irradiance_patch.glsl");
        c.text.file("floor/circle_patches.glsl");
    }
    if (c.filtered) {
        defines << "#define SREFL_HOST_CIRCLE_TERM(F, L, I, light, k) srefl_circle_irradiance_filtered(F, "
                   "vec3(0.0, 1.0, 0.0), srefl_pixel_footprint_x, srefl_pixel_footprint_y, L, I, " << c.rho << ", "
                << kDisc << "\n"
                << "#define SREFL_HOST_CIRCLE_NEAR(F, L, I, light, k, e) srefl_floor_circle_near(F, "
                   "srefl_pixel_footprint_x, srefl_pixel_footprint_y, L, I, " << c.rho << ", " << kDiscNear << "\n"
                << kCircleBand;
        c.text.file("lib/circle_irradiance_filtered.glsl");
        c.text.file("floor/circle_band.glsl");
    } else if (v.sized_lights) {
        defines << "#define SREFL_HOST_CIRCLE_TERM(F, L, I, light, k) srefl_circle_irradiance_sized(F, "
                   "vec3(0.0, 1.0, 0.0), L, I, srefl_light_size[light].x, " << kDisc << "\n"
                << "#define SREFL_HOST_CIRCLE_NEAR(F, L, I, light, k, e) srefl_floor_circle_near(F, vec3(0.0), "
                   "vec3(0.0), L, I, srefl_light_size[light].x, " << kDiscNear << "\n"
                << kCircleBand;
        c.text.file("lib/circle_irradiance_sized.glsl");
        c.text.file("floor/circle_band.glsl");
    } else if (horizontal < v.circles) {
        defines << "#define SREFL_HOST_CIRCLE_TERM(F, L, I, light, k) srefl_circle_irradiance_exact(F, L, I, " << kDisc << "\n";
        c.text.file("lib/circle_irradiance_exact.glsl");
    }
}

// The probe takes every disc by the inverse test (no characteristic points: a receiver of any
// orientation); the floor's sum goes in unused, for its block.
void probe_terms(TermsContext& c) {
    const bool sized = c.v.sized_lights;
    c.text.defines << "#define SREFL_HOST_CIRCLE_COUNT " << c.v.circles << "\n"
                   << "#define SREFL_HOST_HORIZONTAL_CIRCLE_COUNT 0\n"
                   << "#define SREFL_HOST_CIRCLE_PATCH_TERMS(F, L, light) vec3(0.0)\n"
                   << "#define SREFL_HOST_CIRCLE_TERM(F, L, I, light, k) 0.0\n"
                   << "#define SREFL_HOST_PROBE_CIRCLE_TERM(F, N, L, I, light, k) "
                   << (sized ? "srefl_circle_irradiance_sized(F, N, L, I, srefl_light_size[light].x, "
                             : "srefl_circle_irradiance_exact_at(F, N, L, I, ")
                   << kDisc << "\n";
    c.text.file(sized ? "lib/circle_irradiance_sized.glsl" : "lib/circle_irradiance_exact_at.glsl");
    c.text.file("floor/circles.glsl");
}

// Horizontal discs by their characteristic points: the plane is the one L and L' mirror each
// other in (its block is declared after them).
void more_hooks(const FloorVariant& v, std::ostringstream& defines) {
    defines << unblocked_hook(v, kCircles, "CIRCLE_PATCH", "srefl_floor_patch_reflection_point(F, L, Lv)",
                              "(F, L, Lv, light, k, e)", "srefl_floor_fresnel_virtual(%, F, Lv, vec3(0.0, 1.0, 0.0)");
}

bool always(const FloorVariant&) { return true; }

}  // namespace

const MirrorKind kCircles = {
    "circles", "CIRCLE", "disc", &FloorVariant::circles, 0,
    "srefl_mirror_reflection_point(F, L, srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz)",
    {"lib/mirror_reflection_point.glsl", "floor/patch_reflection_point.glsl"},
    "floor/fresnel_flat.glsl", "srefl_floor_fresnel_flat(%, F, L, srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz",
    "srefl_circle_center[k].xyz, srefl_circle_normal[k].xyz, srefl_circle_center[k].w", "(F, L, light, k)",
    always, true, false, more_hooks, floor_terms, probe_terms,
};

}  // namespace srefl::compose
