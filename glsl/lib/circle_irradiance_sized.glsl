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
// Error against the exact integral (tests/unit/test_sized_light_closed.cpp, SizedLightClosed.*):
// see SREFL_CIRCLE_IRRADIANCE_SIZED_ERROR below and the twin srefl::ref::circle_irradiance_sized.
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
