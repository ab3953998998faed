// The floor shader's disc term behind a bound test (after the SreflCircles block of
// glsl/floor/circles.glsl): the rim's forms (a light's trace on the disc's plane, the pixel's
// footprint carried onto it: docs/physics.md, "Filtered edges") only where that blur can meet the
// rim; elsewhere the point formula at L' inside the aperture, 0 outside: what those forms return
// there themselves (their fast paths), so the test changes which code runs, not the result.
// The bound: the blur's reach from the reflection point Q0 = F + s (L' - F), s = b/(a + b), is at
// most A + |s| rho^2 |v_t|/m^2 + the footprint's (|dQx|^2 + |dQy|^2)/3 under the root (the cone's
// trace: its semi-major axis A = |b| rho sqrt(v_t^2 + m^2)/m^2 and its center's shift from Q0,
// m^2 = v_n^2 - rho^2, v = L' - F; the footprint's widths along any two orthogonal in-plane
// directions, srefl_mirror_footprint_width, are within that root). A GPU wave whose fragments
// all lie farther than the bound from the rim runs none of the rim's code.
// Host inputs:
//   SREFL_HOST_CIRCLE_RIM_TERM(F, L, I, light, k)  disc k's form near the rim
//   SREFL_HOST_CIRCLE_BAND(near)   the test's use: (near); a cost measurement may force it
#ifndef SREFL_FLOOR_CIRCLE_BAND
#define SREFL_FLOOR_CIRCLE_BAND
#include "lib/mirror_virtual_light.glsl"

// E of disc k at F for a light of radius rho (0: a point), Fx, Fy the pixel's footprint on the
// floor (zero: none).
float srefl_floor_circle_banded(vec3 F, vec3 Fx, vec3 Fy, vec3 L, float I, float rho, int light, int k) {
    vec3 P = srefl_circle_center[k].xyz, n = srefl_circle_normal[k].xyz;
    float r = srefl_circle_center[k].w;
    float a = dot(L - P, n);
    float b = dot(F - P, n);
    vec3 v = srefl_mirror_virtual_light(L, P, n) - F;
    float d2 = dot(v, v);
    float c = dot(vec3(0.0, 1.0, 0.0), v);
    if (a * b <= 0.0 || L.y <= 0.0 || c <= 0.0) return 0.0;
    float s = b / (a + b);
    vec3 q = (F - P) + s * v;
    if (q.y + P.y < 0.0) return 0.0;
    float g = a / ((a + b) * (a + b));
    vec3 dQx = (1.0 - s) * Fx + (g * dot(Fx, n)) * v;
    vec3 dQy = (1.0 - s) * Fy + (g * dot(Fy, n)) * v;
    float vn = dot(v, n);
    float vt2 = max(d2 - vn * vn, 0.0);
    float m2 = (abs(vn) - rho) * (abs(vn) + rho);
    float reach = (abs(b) * sqrt(vt2 + m2) + abs(s) * rho * sqrt(vt2)) * rho / m2 +
                  sqrt((dot(dQx, dQx) + dot(dQy, dQy)) / 3.0);
    float dc = length(q);
    // The margin covers float32's rounding of dc and of the forms' own reach; a NaN (m^2 = 0) is near.
    bool near = !(abs(dc - r) > 1.001 * reach + 1e-5 * r) || !(m2 > 0.0);
    if (SREFL_HOST_CIRCLE_BAND(near)) return SREFL_HOST_CIRCLE_RIM_TERM(F, L, I, light, k);
    return dc < r ? srefl_circle_normal[k].w * I * c / (d2 * sqrt(d2)) : 0.0;
}
#endif
