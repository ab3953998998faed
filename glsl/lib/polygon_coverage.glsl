// srefl_polygon_coverage: is floor point F lit through a flat convex mirror polygon? The exact,
// inverse test (docs/physics.md "Polygon"; the disc's srefl_disc_coverage with another outline).
//   F      the floor point
//   L      the light's position
//   P      a point of the polygon's plane (its centroid), n the plane's unit normal (either side)
//   V      the vertices in order (either winding) in V[0..count).xyz; .w unused. An array of
//          vec4 so that it can sit in a std140 block unchanged (GLSL 330, ES 300, Vulkan 450)
//   count  3 to 16
// Returns 1.0 where F and L are on the same side of the plane and the segment F -> L' crosses the
// plane at Q inside the polygon (every edge function dot((V[j] - V[i]) x (Q - V[i]), n) of one
// sign), else 0.0. Q = F + s (L' - F), s = b/(a + b) with a = (L - P).n, b = (F - P).n of one sign:
// a sum, never a difference, so it stays accurate as the light nears the plane.
// C++ twin: srefl::ref::polygon_coverage (host/reference/polygon.hpp).
// Error: float32 <= 3.8e-7 band (96^2 floor maps over the patches, a square, a tilted triangle and
//   a tilted hexagon, |L - P| ~ 1); model 0 (exact); measured by HeaderErrors_GL.polygon_coverage
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POLYGON_COVERAGE
#define SREFL_POLYGON_COVERAGE
#include "lib/mirror_virtual_light.glsl"
float srefl_polygon_coverage(vec3 F, vec3 L, vec3 P, vec3 n, vec4 V[16], int count) {
    float a = dot(L - P, n);
    float b = dot(F - P, n);
    float s = b / (a + b + (a + b == 0.0 ? 1.0 : 0.0));  // the guard only keeps a = b = 0 finite
    vec3 q = (F - P) + s * (srefl_mirror_virtual_light(L, P, n) - F);  // Q - P
    float lo = 0.0, hi = 0.0;
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        int j = i + 1 == count ? 0 : i + 1;
        vec3 vi = V[i].xyz - P;
        float e = dot(cross(V[j].xyz - V[i].xyz, q - vi), n);
        lo = min(lo, e);
        hi = max(hi, e);
    }
    bool lit = a * b > 0.0 && L.y > 0.0 && q.y + P.y >= 0.0 && (lo >= 0.0 || hi <= 0.0);
    return lit ? 1.0 : 0.0;
}
#endif
