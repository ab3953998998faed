// srefl_disc_light_visibility: the fraction of a light sphere seen from F that a blocking disc
// leaves visible (a soft shadow of the direct light; docs/physics.md "Occlusion" and "Lights
// with a size").
//   F       the receiver point
//   L, rho  the light's center and radius (> 0)
//   P, n, r the disc's center, unit normal and radius
// The cone from F to the light sphere cuts the disc's plane in (nearly) an ellipse about Q0,
// where F -> L crosses it; as in srefl_circle_irradiance_sized it is replaced by the circle of
// the ellipse's support towards the rim, and 1 - its overlap with the disc is returned
// (srefl_disc_overlap_fraction). 1 where F and L are on the same side of the plane. Ignored: the
// cosine's variation over the cone and the trace's O(beta^2) shift from Q0 (the mirror aperture's
// closed form has the same; its table in glsl/lib/circle_irradiance_sized.glsl). Error against a
// quadrature over the light's visible directions: tests/unit/test_light_visibility.cpp,
// LightVisibility.DiscErrorTable. Twin: srefl::ref::disc_light_visibility.
// Measured (LightVisibility.DiscErrorTable, as the sphere's; r = 0.3):
//   rho/|L - F|   1e-2            3e-2            0.1             0.3
//   horizontal    3.0e-5/6.4e-4   1.9e-4/2.0e-3   9.6e-4/6.9e-3   6.6e-3/2.3e-2
//   tilted 22 deg 4.1e-5/8.5e-4   4.1e-4/5.7e-3   3.3e-3/2.1e-2   1.9e-2/7.5e-2
// (the tilted trace's shift from Q0, O(beta^2), moves the penumbra).
// Error: float32 <= 4.0e-6 abs (of the fraction, 64^2 maps over the shadow, the light 2 over the
//   floor, rho/|L - F| 0.01 to 0.3, a disc of radius 0.3 halfway, horizontal and tilted 22 deg);
//   model <= 8.7e-2 abs (of the fraction against a quadrature over the light's directions, 20^2 maps
//   and a line of 61 points across each through the blocker's foot, the same cases, worst at 0.3
//   tilted); measured by HeaderErrors_GL.disc_light_visibility
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_DISC_LIGHT_VISIBILITY
#define SREFL_DISC_LIGHT_VISIBILITY
#include "lib/disc_overlap_fraction.glsl"
float srefl_disc_light_visibility(vec3 F, vec3 L, float rho, vec3 P, vec3 n, float r) {
    float a = dot(L - P, n), b = dot(F - P, n);
    if (a * b >= 0.0) return 1.0;
    vec3 v = L - F;
    float d2 = dot(v, v);
    float s = b / (b - a);                 // Q0 = F + s v, on the plane
    vec3 q = (F - P) + s * v;              // Q0 - P
    float q2 = dot(q, q);
    float vn = dot(v, n);
    vec3 vt = v - vn * n;
    float k = s * rho * inversesqrt(max(1e-30, 1.0 - rho * rho / d2));
    float qvt = dot(q, vt);
    float uvt2 = q2 > 0.0 ? qvt * qvt / q2 : 0.0;
    float h = k * sqrt(1.0 + uvt2 / (vn * vn));
    return 1.0 - srefl_disc_overlap_fraction(sqrt(q2), h, r);
}
#endif
