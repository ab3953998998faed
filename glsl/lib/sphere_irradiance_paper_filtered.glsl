// srefl_sphere_irradiance_paper_filtered: a pixel's E at a floor point from a mirror sphere by
// the paper's model (the tangency disc as a planar mirror, srefl_sphere_irradiance_paper), the
// disc's edge filtered over the pixel's footprint (docs/physics.md, "Filtered edges"): the
// model's patch has the flat disc's hard edge, so it takes the flat disc's filter.
//   F       the pixel's center on the floor; Fx, Fy its footprint (srefl_mirror_footprint_width)
//   L       the light's center, outside the sphere, I its intensity [W/sr], rho its radius (0: a point)
//   C       the sphere's center, r its radius, R its reflectance in [0, 1]
// Returns [W/m^2] srefl_circle_irradiance_filtered for the tangency disc (center Ct, unit normal
// (L - C)/|L - C|, radius rt).
// Twin: srefl::ref::sphere_irradiance_paper_filtered (host/reference/filtered_edge.hpp).
// Error: float32 <= 1.8e-6 rel-L1 (64^2 floor maps over the lit part of [-6, 6]^2, light below and
//   beside, rho/|L - C| 0 to 0.3, the map's own pixel); model <= 2.5 rel-L1 (against the pixel's
//   mean of the exact sphere (16^2 sub-samples), 32^2 maps, point lights below and beside: the
//   paper's model); measured by HeaderErrors_GL.sphere_irradiance_paper_filtered
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SPHERE_IRRADIANCE_PAPER_FILTERED
#define SREFL_SPHERE_IRRADIANCE_PAPER_FILTERED
#include "lib/sphere_tangency.glsl"
#include "lib/circle_irradiance_filtered.glsl"
float srefl_sphere_irradiance_paper_filtered(vec3 F, vec3 Fx, vec3 Fy, vec3 L, float I, float rho, vec3 C, float r,
                                             float R) {
    vec4 t = srefl_sphere_tangency(L, C, r);
    return srefl_circle_irradiance_filtered(F, vec3(0.0, 1.0, 0.0), Fx, Fy, L, I, rho, t.xyz, normalize(L - C), t.w, R);
}
#endif
