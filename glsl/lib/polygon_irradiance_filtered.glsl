// srefl_polygon_irradiance_filtered: a pixel's E at a floor point from a flat convex mirror
// polygon, its edges filtered over the pixel's footprint (docs/physics.md, "Filtered edges").
//   F       the pixel's center on the receiver, N the receiver's unit normal (the floor: (0, 1, 0))
//   Fx, Fy  the pixel's footprint on the floor (srefl_mirror_footprint_width)
//   L       the light's center, I its intensity [W/sr], rho its radius (0: a point)
//   P       a point of the polygon's plane (its centroid), n the plane's unit normal (either side)
//   V       the vertices in order (either winding) in V[0..count).xyz, .w unused; count 3 to 16
//   R       the reflectance in [0, 1]
// Returns [W/m^2] srefl_polygon_irradiance_sized's per-edge coverage with each edge's disc of
// radius h = sqrt(h_light^2 + h_pixel^2): the light's trace towards the edge's normal (0 for a
// point) and the pixel's footprint carried onto the plane (srefl_mirror_footprint_width along the
// edge's normal) in quadrature. As there, near a corner the two losses are counted twice.
// Pass positions relative to P. Twin: srefl::ref::polygon_irradiance_filtered
// (host/reference/filtered_edge.hpp).
#ifndef SREFL_POLYGON_IRRADIANCE_FILTERED
#define SREFL_POLYGON_IRRADIANCE_FILTERED
#include "lib/halfplane_disc_fraction.glsl"
#include "lib/polygon_orientation.glsl"
#include "lib/mirror_footprint_width.glsl"
#include "lib/mirror_virtual_light.glsl"
float srefl_polygon_irradiance_filtered(vec3 F, vec3 N, vec3 Fx, vec3 Fy, vec3 L, float I, float rho, vec3 P, vec3 n,
                                        vec4 V[16], int count, float R) {
    float a = dot(L - P, n);
    float b = dot(F - P, n);
    vec3 v = srefl_mirror_virtual_light(L, P, n) - F;
    float d2 = dot(v, v);
    float c = dot(N, v);
    if (a * b <= 0.0 || L.y <= 0.0 || c <= 0.0) return 0.0;
    float s = b / (a + b);
    vec3 q = (F - P) + s * v;  // Q0 - P, in the plane
    if (q.y + P.y < 0.0) return 0.0;
    float vn = dot(v, n);
    vec3 vt = v - vn * n;
    float k = s * rho * inversesqrt(max(1e-30, 1.0 - rho * rho / d2));
    float orientation = srefl_polygon_orientation(P, n, V, count);
    float lost = 0.0;
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        int j = i + 1 == count ? 0 : i + 1;
        vec3 m = orientation * cross(n, V[j].xyz - V[i].xyz);  // inward, |edge| long
        vec3 u = m * inversesqrt(dot(m, m));
        float t = dot(u, q - (V[i].xyz - P));
        float uvt = dot(u, vt);
        float w = srefl_mirror_footprint_width(Fx, Fy, v, n, a, b, u);
        float h = sqrt(k * k * (1.0 + uvt * uvt / (vn * vn)) + w * w);
        lost += 1.0 - srefl_halfplane_disc_fraction(t, h);
    }
    float fraction = max(0.0, 1.0 - lost);
    return R * I * c / (d2 * sqrt(d2)) * fraction;
}
#endif
