// The warp of a tabulated sphere field (docs/physics.md, "The sphere in one fetch"): the floor
// offset d = F.xz - P from the peak's foot P, in units of the warp scale c (e = d/c), and the
// table coordinate uv in (0, 1)^2, per axis
//   uv = 1/2 + (e / (1 + |e|))/2,   e = s / (1 - |s|) with s = 2 uv - 1,
// so a table of any size covers the whole floor (|d| -> infinity at its borders, as for a tan
// warp, whose tails it resolves as well, at one reciprocal instead of an atan), its texels densest
// under the peak. The stored value is E w, w = (1 + |e|^2)^(3/2): the reflected field falls as
// 1/rho^3, so E w stays O(1) out to the horizon and bilinear filtering in uv is second order
// (tests/gl/test_sphere_table.cpp measures it).
//   e  the floor offset over the warp scale (c > 0: the sphere center's height, the width of its
//      light's peak) [1]; uv the table coordinate [1]
// srefl_sphere_table_uv: the table coordinate uv of the floor offset e.
// srefl_sphere_table_offset: the floor offset e of the table coordinate uv (the inverse).
// srefl_sphere_table_weight_inverse: 1/w at the floor offset e, which takes the stored E w back to E.
// Twins: srefl::ref::sphere_table_uv, sphere_table_offset, sphere_table_weight_inverse.
// Error: float32 <= 1.7e-5 rel (uv absolute, e and 1/w over themselves; uv over [1e-3, 1 - 1e-3]^2
//   at 128^2); model 0 (exact); measured by HeaderErrors_GL.sphere_table_warp
#ifndef SREFL_SPHERE_TABLE_WARP
#define SREFL_SPHERE_TABLE_WARP
vec2 srefl_sphere_table_uv(vec2 e) {
    return 0.5 + 0.5 * e / (1.0 + abs(e));
}
vec2 srefl_sphere_table_offset(vec2 uv) {
    vec2 s = 2.0 * uv - 1.0;
    return s / (1.0 - abs(s));
}
// 1/w = (1 + |e|^2)^(-3/2): one inversesqrt.
float srefl_sphere_table_weight_inverse(vec2 e) {
    float t = inversesqrt(1.0 + dot(e, e));
    return t * t * t;
}
#endif
