// srefl_point_irradiance_at: irradiance on a receiver (point F, unit normal N) from an isotropic
// point source (docs/physics.md, "Any receiver").
//   F   the receiver point; N its unit normal (its front side; the floor: (0, 1, 0))
//   Lv  the source's position (a virtual light, for a reflection)
//   I   its radiant intensity [W/sr]
// Returns I max(N.(Lv - F), 0)/|Lv - F|^3 [W/m^2]: 0 where the source is behind the receiver.
// inversesqrt (2 ULP) instead of length and a division. Twin: srefl::ref::point_irradiance_at.
// Error: float32 <= 3.8e-6 rel (2e4 receivers of any normal, the source 0.01 to 10 away and in
//   front); model 0 (exact); measured by HeaderErrors_GL.point_irradiance_at
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POINT_IRRADIANCE_AT
#define SREFL_POINT_IRRADIANCE_AT
float srefl_point_irradiance_at(vec3 F, vec3 N, vec3 Lv, float I) {
    vec3 v = Lv - F;
    float inv_d = inversesqrt(max(dot(v, v), 1e-30));  // max: F == Lv has no direction
    return I * max(dot(N, v), 0.0) * inv_d * inv_d * inv_d;
}
#endif
