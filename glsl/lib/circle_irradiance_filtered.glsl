// srefl_circle_irradiance_filtered: a pixel's E at a floor point from a mirror disc, the disc's
// edge filtered over the pixel's footprint (docs/physics.md, "Filtered edges"): what the
// real-time pass (one evaluation a pixel) draws instead of a staircase.
//   F       the pixel's center on the receiver, N the receiver's unit normal (the floor: (0, 1, 0))
//   Fx, Fy  the pixel's footprint on the floor (srefl_mirror_footprint_width)
//   L       the light's center, I its intensity [W/sr], rho its radius (0: a point)
//   P       the disc's center, n its unit normal, r its radius, R its reflectance in [0, 1]
// Returns [W/m^2] the point formula at L' times the fraction of a disc about Q0 (where F -> L'
// crosses the plane) that lies in the mirror disc (srefl_disc_overlap_fraction): its radius
// h = sqrt(h_light^2 + h_pixel^2), the light's trace (the ellipse's support radius towards the
// rim about Q0: the model srefl_circle_irradiance_sized had before its gnomonic chart; 0 for a point) and the pixel's footprint carried onto the plane
// (srefl_mirror_footprint_width towards the rim), in quadrature. A point light gets an edge one
// pixel wide holding the covered fraction, a large light its penumbra widened by the pixel.
// Anisotropy (grazing views, the light's elliptic trace): the blur along the rim, of radius h_t,
// meets a rim that bends away by x^2/(2 r): to first order the disc is then h_t^2/(8 r) further
// off (the mean bend over the blur's variance h_t^2/4 along the rim), beyond the lens's own h^2/(8 r).
// Interior pixels (h away from the rim) are the point formula unchanged. A disc under 1/50 of r
// takes the rim as straight (srefl_halfplane_disc_fraction of the distance r - |Q0 - P|; the
// rim's bulge is off by under h/(3 pi r) < 2e-3 of the pixel): the lens's segment of the mirror
// disc, r^2 (acos c - c sqrt(1 - c^2)) with c -> 1, is a difference of two near-equal terms whose
// float rounding (and llvmpipe's acos: a 2048^2 map's edge 18 % off, measured) swamps the tiny
// area h^2. No loops; trigonometry only where the disc straddles the rim. Pass positions
// relative to an origin near P.
// Measured against the floor map's pixel means (32 x 32 refined edges), tests/gl/test_filtered_edge.cpp.
// Twin: srefl::ref::circle_irradiance_filtered (host/reference/filtered_edge.hpp).
#ifndef SREFL_CIRCLE_IRRADIANCE_FILTERED
#define SREFL_CIRCLE_IRRADIANCE_FILTERED
#include "lib/disc_overlap_fraction.glsl"
#include "lib/halfplane_disc_fraction.glsl"
#include "lib/mirror_footprint_width.glsl"
#include "lib/mirror_virtual_light.glsl"
float srefl_circle_irradiance_filtered(vec3 F, vec3 N, vec3 Fx, vec3 Fy, vec3 L, float I, float rho, vec3 P, vec3 n,
                                       float r, float R) {
    float a = dot(L - P, n);
    float b = dot(F - P, n);
    vec3 v = srefl_mirror_virtual_light(L, P, n) - F;
    float d2 = dot(v, v);
    float c = dot(N, v);
    if (a * b <= 0.0 || L.y <= 0.0 || c <= 0.0) return 0.0;
    float s = b / (a + b);
    vec3 q = (F - P) + s * v;  // Q0 - P, in the plane
    float q2 = dot(q, q);
    if (q.y + P.y < 0.0) return 0.0;
    // Across the rim: radially; at the center any in-plane direction gives the same overlap.
    vec3 u = q2 > 0.0 ? q * inversesqrt(q2) : normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec3 t = cross(n, u);  // along the rim
    float vn = dot(v, n);
    float uvt = dot(u, v - vn * n);
    float tvt = dot(t, v - vn * n);
    float k = s * rho * inversesqrt(max(1e-30, 1.0 - rho * rho / d2));
    float wu = srefl_mirror_footprint_width(Fx, Fy, v, n, a, b, u);
    float wt = srefl_mirror_footprint_width(Fx, Fy, v, n, a, b, t);
    float h2 = k * k * (1.0 + uvt * uvt / (vn * vn)) + wu * wu;
    float ht2 = k * k * (1.0 + tvt * tvt / (vn * vn)) + wt * wt;
    float h = sqrt(h2);
    // The rim bends away by x^2/(2 r) at x along it: over a blur of variance ht2/4 along the rim
    // the disc is as if ht2/(8 r) further off. The lens counts its own disc's part (h2/4).
    float d = sqrt(q2);
    float fraction = h > 0.02 * r ? srefl_disc_overlap_fraction(d + (ht2 - h2) / (8.0 * r), h, r)
                   : h > 0.0      ? srefl_halfplane_disc_fraction(r - d - ht2 / (8.0 * r), h)
                                  : (q2 <= r * r ? 1.0 : 0.0);
    return R * I * c / (d2 * sqrt(d2)) * fraction;
}
#endif
