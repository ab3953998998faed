// srefl_point_irradiance: irradiance on the floor (normal +y) from an isotropic point source.
//   F   the floor point
//   Lv  the source's position (a virtual light, for a reflection)
//   I   its radiant intensity [W/sr]
// Returns I cos(theta)/|F - Lv|^2 [W/m^2], cos(theta) = (Lv.y - F.y)/|Lv - F|; 0 where the source
// is at or below the floor point. The floor's form of srefl_point_irradiance_at (N = (0, 1, 0):
// dot(N, v) is v.y exactly, so the values are those of the receiver form bit for bit).
// Error: float32 <= 6.5e-7 rel (2e4 floor points out to 10 from a source 0.01 to 5 high); model 0
//   (exact); measured by HeaderErrors_GL.point_irradiance
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POINT_IRRADIANCE
#define SREFL_POINT_IRRADIANCE
#include "lib/point_irradiance_at.glsl"
float srefl_point_irradiance(vec3 F, vec3 Lv, float I) {
    return srefl_point_irradiance_at(F, vec3(0.0, 1.0, 0.0), Lv, I);
}
#endif
