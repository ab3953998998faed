// The floor shader's polygons lit by a light with a size: polygon k's closed form
// (srefl_polygon_irradiance_sized, docs/physics.md "Lights with a size") with the light's radius
// from SreflLightSizes (floor/light_sizes.glsl), under both methods, as the reference's
// (host/reference/floor_map.cpp). Compiled in only when some drawn light has a size; then the
// paper's characteristic points are not used (they give a sharp outline, a sized light's patch
// has a penumbra). Interface: docs/interface.md.
// Behind glsl/floor/polygon_band.glsl's bound test.
// Host inputs: SREFL_HOST_POLYGON_COUNT (>= 1), as floor/polygons.glsl, which comes before this file;
// SREFL_HOST_POLYGON_BAND(near) (floor/polygon_band.glsl).
#include "floor/polygon_band.glsl"

// E of polygon k at F for the light of index `light`.
float srefl_floor_polygon_sized(vec3 F, vec3 L, float I, int light, int k) {
    vec4 V[16];
    for (int i = 0; i < 16; ++i) V[i] = srefl_polygon_vertex[16 * k + i];
    bool near;
    float point = srefl_floor_polygon_banded(F, vec3(0.0), vec3(0.0), L, I, srefl_light_size[light].x, k, V, near);
    if (!SREFL_HOST_POLYGON_BAND(near)) return point;
    return srefl_polygon_irradiance_sized(F, vec3(0.0, 1.0, 0.0), L, I, srefl_light_size[light].x,
                                          srefl_polygon_plane[k].xyz, srefl_polygon_normal[k].xyz, V,
                                          int(srefl_polygon_plane[k].w), srefl_polygon_normal[k].w);
}
