// srefl_polygon_irradiance_patch: E(F) of a flat convex mirror polygon from its characteristic
// points (the paper's forward form, docs/physics.md "Polygon"), computed once per light and
// polygon on the host in double: the floor images of the vertices from the virtual light,
// V_i' = L' + (V_i - L') L'.y/(L'.y - V_i.y) (srefl::ref::polygon_patch_paper), valid while L' is
// above every vertex (the patch is bounded); otherwise pass count = 0 and use
// srefl_polygon_irradiance_exact.
//   F      the floor point
//   corners  the images in corners[0..count).xz (floor points; .y and .w unused), in order
//   count  3 to 16, or 0: no patch (returns 0)
//   Lv     the virtual light srefl_mirror_virtual_light(L, P, n); RI = R I [W/sr]
// Returns R I cos(theta)/|F - L'|^2 [W/m^2] inside the patch polygon (2-D edge functions of one
// sign, either winding), else 0. Exact for a flat mirror where bounded: the same lit set as the
// inverse test (tests/unit/test_mirror_photons.cpp, ForwardPatchEqualsInverseTest, in double).
// It divides by L'.y - V_i.y on the host: as the light nears the plane the patch grows without
// bound and float32 loses it, as for the disc's eq. 2-3. C++ twin: srefl::ref::polygon_irradiance_patch.
// Error: float32 <= 1.4e-7 rel-L1 (64^2 floor maps over the lit patch and a tenth around, the
//   polygons of polygon_irradiance_exact, the corners from the host in double); model 0 (exact where
//   the patch is bounded); measured by HeaderErrors_GL.polygon_irradiance_patch
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POLYGON_IRRADIANCE_PATCH
#define SREFL_POLYGON_IRRADIANCE_PATCH
#include "lib/point_irradiance.glsl"
float srefl_polygon_irradiance_patch(vec3 F, vec4 corners[16], int count, vec3 Lv, float RI) {
    float lo = 0.0, hi = 0.0;
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        int j = i + 1 == count ? 0 : i + 1;
        vec2 p = corners[i].xz, e = corners[j].xz - p, d = F.xz - p;
        float c = e.x * d.y - e.y * d.x;
        lo = min(lo, c);
        hi = max(hi, c);
    }
    return count >= 3 && (lo >= 0.0 || hi <= 0.0) ? srefl_point_irradiance(F, Lv, RI) : 0.0;
}
#endif
