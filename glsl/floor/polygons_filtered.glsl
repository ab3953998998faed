// The floor shader's polygons with their edges filtered over the pixel's footprint (after
// glsl/floor/polygons.glsl and glsl/floor/pixel_footprint.glsl): the real-time pass's form of
// srefl_floor_polygon_exact (docs/physics.md, "Filtered edges"), behind glsl/floor/polygon_band.glsl's
// bound test.
#include "floor/polygon_band.glsl"

// E of polygon k at the pixel centered on F, for a light of radius rho (0: a point).
float srefl_floor_polygon_filtered(vec3 F, vec3 L, float I, float rho, int k) {
    vec4 V[16];
    for (int i = 0; i < 16; ++i) V[i] = srefl_polygon_vertex[16 * k + i];
    bool near;
    float point = srefl_floor_polygon_banded(F, srefl_pixel_footprint_x, srefl_pixel_footprint_y, L, I, rho, k, V, near);
    if (!SREFL_HOST_POLYGON_BAND(near)) return point;
    return srefl_polygon_irradiance_filtered(F, vec3(0.0, 1.0, 0.0), srefl_pixel_footprint_x, srefl_pixel_footprint_y, L, I,
                                             rho, srefl_polygon_plane[k].xyz, srefl_polygon_normal[k].xyz, V,
                                             int(srefl_polygon_plane[k].w), srefl_polygon_normal[k].w);
}
