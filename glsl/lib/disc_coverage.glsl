// srefl_disc_coverage: is floor point F lit through a planar mirror disc? The exact, inverse test
// (docs/physics.md, "Two ways to evaluate it per fragment", 2.).
//   F  the floor point
//   L  the light's position
//   P  the disc's center, n its unit normal (either orientation), r its radius
// Returns 1.0 when F and L are on the same side of the disc's plane and the segment F -> L'
// crosses the plane at Q with |Q - P| <= r, else 0.0.
// Stability: Q = F + s (L' - F) with s = b/(a + b), a = (L - P).n and b = (F - P).n of the same
// sign: a sum, never a difference, so it stays accurate as the light nears the plane (a -> 0),
// where the paper's forward form divides by h = a.
// Error: float32 <= 3.8e-7 band (96^2 floor maps over the patches, a horizontal disc with the
//   light below and offset, one tilted 30 deg, |L - P| ~ 1, and the light 1e-3 and 1e-2 off the
//   plane); model 0 (exact); measured by HeaderErrors_GL.disc_coverage
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_DISC_COVERAGE
#define SREFL_DISC_COVERAGE
#include "lib/mirror_virtual_light.glsl"
float srefl_disc_coverage(vec3 F, vec3 L, vec3 P, vec3 n, float r) {
    float a = dot(L - P, n);
    float b = dot(F - P, n);
    float s = b / (a + b + (a + b == 0.0 ? 1.0 : 0.0));  // the guard only keeps a = b = 0 finite
    vec3 q = (F - P) + s * (srefl_mirror_virtual_light(L, P, n) - F);  // Q - P
    bool lit = a * b > 0.0 && L.y > 0.0 && dot(q, q) <= r * r && q.y + P.y >= 0.0;
    return lit ? 1.0 : 0.0;
}
#endif
