// Flat convex polygons (glsl/floor/polygons.glsl): the composition's row of the kind.
#include "compose/mirror_kind.hpp"

#include <string>

namespace srefl::compose {
namespace {

// Paper: the characteristic points (the vertices' floor images from L', computed once per light x
// polygon in double) where the patch is bounded, the exact test where not; exact: the inverse test
// (docs/physics.md "Polygon"). A light with a size: the sized closed form under both methods (the
// characteristic points give a sharp outline; its patch has a penumbra). Filtered edges: the
// per-edge coverage of the pixel's footprint in quadrature with the light's trace, under both methods.
void floor_terms(TermsContext& c) {
    const FloorVariant& v = c.v;
    const bool patches = v.polygon_patches && !c.filtered && !v.sized_lights;
    const bool sized = v.sized_lights && !c.filtered;
    c.text.defines << "#define SREFL_HOST_POLYGON_COUNT " << v.polygons << "\n"
                   << "#define SREFL_HOST_POLYGON_TERM(F, L, I, light, k) "
                   << (c.filtered ? "srefl_floor_polygon_filtered(F, L, I, " + std::string(c.rho) + ", k)"
                       : sized    ? std::string("srefl_floor_polygon_sized(F, L, I, light, k)")
                       : patches  ? std::string("srefl_floor_polygon_paper(F, L, I, light, k)")
                                  : std::string("srefl_floor_polygon_exact(F, L, I, k)"))
                   << "\n";
    c.text.file("lib/polygon_irradiance_exact.glsl");
    if (patches) c.text.file("lib/polygon_irradiance_patch.glsl");
    if (sized) c.text.file("lib/polygon_irradiance_sized.glsl");
    if (c.filtered) c.text.file("lib/polygon_irradiance_filtered.glsl");
    // Both rim forms behind floor/polygon_band.glsl's bound test.
    if (sized || c.filtered) c.text.defines << kPolygonBand;
    c.text.file("floor/polygons.glsl");
    if (patches) c.text.file("floor/polygon_patches.glsl");
    if (sized) c.text.file("floor/polygon_sized.glsl");
    if (c.filtered) c.text.file("floor/polygons_filtered.glsl");
    c.text.file("floor/polygon_sum.glsl");
}

void probe_terms(TermsContext& c) {
    const bool sized = c.v.sized_lights;
    c.text.defines << "#define SREFL_HOST_POLYGON_COUNT " << c.v.polygons << "\n"
                   << "#define SREFL_HOST_PROBE_POLYGON_TERM(F, N, L, I, light, V, k) "
                   << (sized ? "srefl_polygon_irradiance_sized(F, N, L, I, srefl_light_size[light].x, "
                             : "srefl_polygon_irradiance_exact_at(F, N, L, I, ")
                   << "srefl_polygon_plane[k].xyz, srefl_polygon_normal[k].xyz, V, int(srefl_polygon_plane[k].w), "
                      "srefl_polygon_normal[k].w)\n";
    // floor/polygons.glsl's floor form (unused here) needs its function.
    c.text.file("lib/polygon_irradiance_exact.glsl");
    if (sized) c.text.file("lib/polygon_irradiance_sized.glsl");
    c.text.file("floor/polygons.glsl");
}

bool always(const FloorVariant&) { return true; }

}  // namespace

const MirrorKind kPolygons = {
    "polygons", "POLYGON", "polygon", &FloorVariant::polygons, 2,
    "srefl_mirror_reflection_point(F, L, srefl_polygon_plane[k].xyz, srefl_polygon_normal[k].xyz)",
    {"lib/mirror_reflection_point.glsl", nullptr},
    "floor/fresnel_flat.glsl", "srefl_floor_fresnel_flat(%, F, L, srefl_polygon_plane[k].xyz, srefl_polygon_normal[k].xyz",
    "srefl_polygon_plane[k].xyz, srefl_polygon_normal[k].xyz, V, int(srefl_polygon_plane[k].w)", "(F, L, light, V, k)",
    always, true, false, nullptr, floor_terms, probe_terms,
};

}  // namespace srefl::compose
