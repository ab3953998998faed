// The floor shader's polygons behind a bound test (after glsl/floor/polygons.glsl): the rim's
// forms (a light's trace on the polygon's plane, the pixel's footprint carried onto it) only
// where that blur can reach an edge; elsewhere the point
// formula at L' inside the outline and 0 outside, what those forms return there themselves (no
// edge straddled: a fraction of exactly 1; one edge with the blur wholly outside: 0). The bound on
// the blur's reach from the reflection point Q0 is floor/circle_band.glsl's; t_i, Q0's distance
// inside edge i, against it: all at least the reach, inside; one at most minus the reach, outside.
// Host inputs: SREFL_HOST_POLYGON_BAND(near), the test's use: (near); a cost measurement may
// force it.
#ifndef SREFL_FLOOR_POLYGON_BAND
#define SREFL_FLOOR_POLYGON_BAND
#include "lib/mirror_virtual_light.glsl"
#include "lib/polygon_orientation.glsl"

// E of polygon k (vertices V) at F by the point formula where `near` comes back false; rho the
// light's trace radius (0: a point), Fx, Fy the pixel's steps on the floor (zero: none).
float srefl_floor_polygon_banded(vec3 F, vec3 Fx, vec3 Fy, vec3 L, float I, float rho, int k, vec4 V[16], out bool near) {
    vec3 P = srefl_polygon_plane[k].xyz, n = srefl_polygon_normal[k].xyz;
    int count = int(srefl_polygon_plane[k].w);
    near = false;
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
    float orientation = srefl_polygon_orientation(P, n, V, count);
    float least = 1e30, size = 0.0;
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        int j = i + 1 == count ? 0 : i + 1;
        vec3 m = orientation * cross(n, V[j].xyz - V[i].xyz);
        float t = dot(m * inversesqrt(dot(m, m)), q - (V[i].xyz - P));
        least = min(least, t);
        size = max(size, dot(m, m));
    }
    // The margin covers float32's rounding of t and of the forms' own reach; a NaN (m^2 = 0) is near.
    near = !(abs(least) > 1.001 * reach + 1e-5 * sqrt(size)) || !(m2 > 0.0);
    return least > 0.0 ? srefl_polygon_normal[k].w * I * c / (d2 * sqrt(d2)) : 0.0;
}
#endif
