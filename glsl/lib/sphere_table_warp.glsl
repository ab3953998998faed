// The warp of a tabulated sphere field (docs/physics.md, "The sphere in one fetch"): a floor
// offset d = F.xz - P from the peak's foot P and the table coordinate uv in (0, 1)^2, per axis
//   uv = 1/2 + atan(d / c)/pi,   d = c tan(pi (uv - 1/2)),
// so a table of any size covers the whole floor (|d| -> infinity at the borders) with its texels
// densest under the peak, and the stored value is E w, w = (1 + |d|^2/c^2)^(3/2): the reflected
// field falls as 1/rho^3, so E w stays O(1) out to the horizon and bilinear filtering in uv is
// second order everywhere (tests/gl/test_sphere_table.cpp measures it).
//   d  the floor offset [scene units]; uv the table coordinate; c > 0 the warp scale [scene
//      units], the sphere center's height (the width of its light's peak)
// Twins: srefl::ref::sphere_table_uv, sphere_table_offset, sphere_table_weight.
#ifndef SREFL_SPHERE_TABLE_WARP
#define SREFL_SPHERE_TABLE_WARP
vec2 srefl_sphere_table_uv(vec2 d, float c) {
    return 0.5 + atan(d / c) * 0.31830988618;
}
vec2 srefl_sphere_table_offset(vec2 uv, float c) {
    return c * tan(3.14159265359 * (uv - 0.5));
}
float srefl_sphere_table_weight(vec2 d, float c) {
    float q = 1.0 + dot(d, d) / (c * c);
    return q * sqrt(q);
}
#endif
