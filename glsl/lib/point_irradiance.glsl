// srefl_point_irradiance: irradiance on the floor (normal +y) from an isotropic point source.
//   F   the floor point
//   Lv  the source's position (a virtual light, for a reflection)
//   I   its radiant intensity [W/sr]
// Returns I cos(theta)/|F - Lv|^2 [W/m^2], cos(theta) = (Lv.y - F.y)/|Lv - F|; 0 where the source
// is at or below the floor point. inversesqrt (2 ULP) instead of length and a division.
#ifndef SREFL_POINT_IRRADIANCE
#define SREFL_POINT_IRRADIANCE
float srefl_point_irradiance(vec3 F, vec3 Lv, float I) {
    vec3 v = Lv - F;
    float inv_d = inversesqrt(max(dot(v, v), 1e-30));  // max: F == Lv has no direction
    return I * max(v.y, 0.0) * inv_d * inv_d * inv_d;
}
#endif
