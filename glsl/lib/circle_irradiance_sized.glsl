// srefl_circle_irradiance_sized: E at a receiver from a light with a size, reflected by a mirror
// disc (docs/physics.md, "Lights with a size" and "Any receiver").
//   F  the receiver point, N its unit normal (the floor: (0, 1, 0))
//   L  the light's center, I its intensity [W/sr], rho its radius (> 0; 0 is a point test)
//   P  the disc's center, n its unit normal, r its radius, R its reflectance in [0, 1]
// Returns [W/m^2] the point formula at L' times the fraction of the cone to the virtual sphere
// that passes the aperture: the cone's trace on the mirror's plane (nearly an ellipse about Q0,
// where F -> L' crosses the plane) as the circle of the ellipse's support radius towards the rim,
// overlapped with the disc by srefl_disc_overlap_fraction. No loops; no trigonometry unless the
// trace straddles the rim. Pass positions relative to an origin near P.
// Ignored: the cosine's variation over the cone, the trace's O(beta^2) shift from Q0, N's horizon
// cutting the cone. Twin: srefl::ref::circle_irradiance_sized (host/reference/sized_light.hpp).
// Measured (tests/unit/test_sized_light_closed.cpp, SizedLightClosed.DiscErrorTable: rel-L1 along
// a line across the patch against circle_irradiance_sized_cone / max |error| over the peak):
//   rho/|L - P|               1e-3            1e-2            0.03            0.1             0.3
//   horizontal, light below   2.8e-8/2.0e-5   2.8e-6/2.0e-4   2.5e-5/6.3e-4   2.8e-4/2.3e-3   2.5e-3/8.2e-3
//   horizontal, light offset  3.6e-8/5.4e-6   3.8e-6/5.6e-5   3.6e-5/1.8e-4   5.0e-4/1.3e-3   6.6e-3/1.3e-2
//   tilted 17 deg             3.6e-8/5.7e-5   3.6e-6/5.6e-4   3.2e-5/1.7e-3   3.5e-4/5.6e-3   3.2e-3/1.8e-2
//   tilted 30 deg             4.2e-8/6.4e-5   4.1e-6/6.4e-4   3.8e-5/1.9e-3   4.2e-4/6.7e-3   4.1e-3/2.2e-2
// The rel-L1 grows as (rho/|L - P|)^2 (a penumbra O(rho) wide, wrong by O(rho) in it), the max as
// rho/|L - P| (~0.07 rho/|L - P|). Past 1e-3 (rel-L1 from rho/|L - P| ~ 0.15; the max from ~0.015
// on tilted discs, ~0.05 on horizontal ones) the neglected
// terms grow as beta: the cosine N.omega varies by ~beta across the cone, and the trace's true
// center lies O(beta^2) from Q0 along the tilt (an ellipse of a cone is not centered on the
// axis' crossing), which moves a tilted disc's penumbra.
#ifndef SREFL_CIRCLE_IRRADIANCE_SIZED
#define SREFL_CIRCLE_IRRADIANCE_SIZED
#include "lib/disc_overlap_fraction.glsl"
#include "lib/mirror_virtual_light.glsl"
float srefl_circle_irradiance_sized(vec3 F, vec3 N, vec3 L, float I, float rho, vec3 P, vec3 n, float r, float R) {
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
    float vn = dot(v, n);
    vec3 vt = v - vn * n;
    float k = s * rho * inversesqrt(max(1e-30, 1.0 - rho * rho / d2));
    float qvt = dot(q, vt);
    float uvt2 = q2 > 0.0 ? qvt * qvt / q2 : 0.0;
    float h = k * sqrt(1.0 + uvt2 / (vn * vn));
    float fraction = h > 0.0 ? srefl_disc_overlap_fraction(sqrt(q2), h, r) : (q2 <= r * r ? 1.0 : 0.0);
    return R * I * c / (d2 * sqrt(d2)) * fraction;
}
#endif
