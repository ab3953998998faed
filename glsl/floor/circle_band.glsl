// The floor shader's bound test for a disc's rim forms (glsl/floor/circles.glsl runs them through
// SREFL_HOST_CIRCLE_NEAR): they blur the rim by a light's trace on the disc's plane or the pixel's
// footprint carried onto it (docs/physics.md, "Lights with a size", "Any receiver"), and are run
// only where that blur can meet the rim; elsewhere the point formula at L' inside the aperture, 0
// outside: what those forms return there themselves (their fast paths), so the test changes
// which code runs, not the result.
// The bound: the blur's reach from the reflection point Q0 = F + s (L' - F), s = b/(a + b), is at
// most A + |s| rho^2 |v_t|/m^2 + the footprint's (|dQx|^2 + |dQy|^2)/3 under the root (the cone's
// trace: its semi-major axis A = |b| rho sqrt(v_t^2 + m^2)/m^2 and its center's shift from Q0,
// m^2 = v_n^2 - rho^2, v = L' - F; the footprint's widths along any two orthogonal in-plane
// directions, srefl_mirror_footprint_width, are within that root). A GPU wave whose fragments
// all lie farther than the bound from the rim runs none of the rim's code.
// Host inputs: none (floor/circles.glsl's SREFL_HOST_CIRCLE_NEAR calls it).
#ifndef SREFL_FLOOR_CIRCLE_BAND
#define SREFL_FLOOR_CIRCLE_BAND
#include "lib/mirror_virtual_light.glsl"

// Whether the rim's forms must run for the disc (center P, unit normal n, radius r, reflectance
// R) at F, for a light of trace radius rho (0: a point) and the pixel's steps Fx, Fy on the floor
// (zero: none); where not, E is the value they would return.
bool srefl_floor_circle_near(vec3 F, vec3 Fx, vec3 Fy, vec3 L, float I, float rho, vec3 P, vec3 n, float r, float R,
                             out float E) {
    E = 0.0;
    float a = dot(L - P, n);
    float b = dot(F - P, n);
    vec3 v = srefl_mirror_virtual_light(L, P, n) - F;
    float d2 = dot(v, v);
    float c = dot(vec3(0.0, 1.0, 0.0), v);
    if (a * b <= 0.0 || L.y <= 0.0 || c <= 0.0) return false;
    float s = b / (a + b);
    vec3 q = (F - P) + s * v;
    if (q.y + P.y < 0.0) return false;
    float g = a / ((a + b) * (a + b));
    vec3 dQx = (1.0 - s) * Fx + (g * dot(Fx, n)) * v;
    vec3 dQy = (1.0 - s) * Fy + (g * dot(Fy, n)) * v;
    float vn = dot(v, n);
    float vt2 = max(d2 - vn * vn, 0.0);
    float m2 = (abs(vn) - rho) * (abs(vn) + rho);
    float reach = (abs(b) * sqrt(vt2 + m2) + abs(s) * rho * sqrt(vt2)) * rho / m2 +
                  sqrt((dot(dQx, dQx) + dot(dQy, dQy)) / 3.0);
    float dc = length(q);
    E = dc < r ? R * I * c / (d2 * sqrt(d2)) : 0.0;
    // The margin covers float32's rounding of dc and of the forms' own reach; a NaN (m^2 = 0) is near.
    return !(abs(dc - r) > 1.001 * reach + 1e-5 * r) || !(m2 > 0.0);
}
#endif
