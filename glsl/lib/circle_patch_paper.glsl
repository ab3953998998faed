// srefl_circle_patch_paper: the paper's closed form of a horizontal disc's floor patch
// (paper eq. 2-3, generalized to any disc center and light z; docs/physics.md, "Circle").
//   L  the light's position, 0 < L.y < P.y
//   P  the disc's center (P.y = d, its height over the floor), r its radius
// Returns (xs, zs, r1): h = d - yl, xs = xp - d (xl - xp)/h, zs = zp - d (zl - zp)/h,
// r1 = r (2d - yl)/h; r1 = -1.0 (the sentinel) when no reflection reaches the floor.
// Caution: it divides by h, so center and radius lose all float32 precision as h -> 0+;
// srefl_disc_coverage is the stable per-fragment form.
// Error: float32 <= 1.6e-6 rel (of r1; 2e4 random lights 0.05 d to 0.95 d under a horizontal disc,
//   r 0.1 to 1); model 0 (exact); measured by HeaderErrors_GL.circle_patch_paper
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CIRCLE_PATCH_PAPER
#define SREFL_CIRCLE_PATCH_PAPER
vec3 srefl_circle_patch_paper(vec3 L, vec3 P, float r) {
    float d = P.y;
    float h = d - L.y;  // docs/physics.md errata: eq. (4) and (5) disagree on the sign of h
    if (h <= 0.0 || L.y <= 0.0) return vec3(0.0, 0.0, -1.0);
    return vec3(P.xz - d * (L.xz - P.xz) / h, r * (2.0 * d - L.y) / h);
}
#endif
