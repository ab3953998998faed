// srefl_cone_reflection_point: the reflection point S on the outer side surface of a mirror
// cone (a frustum) of the light at L seen from F (docs/physics.md "Cones").
//   F     the receiver point; L the light
//   C     the center of the axis, axis its unit direction, h the height; r0 the radius at
//         C - axis h/2, r1 at C + axis h/2 (>= 0, not both 0) [scene units]
// Returns (S, 1); (0, 0) where there is none: no generator whose tangent plane has L and F on its
// outer side with F -> L' meeting the generator between its rims.
//
// Method. Along the generator at azimuth phi (u = cos phi e1 + sin phi e2) the tangent plane and
// its outward normal n = (u - k axis)/sqrt(1 + k^2), k = (r1 - r0)/h, are constant; with L' the
// light mirrored in it, F -> L' meets the generator's line (P = C - axis h/2 + r0 u, unit
// direction e = (axis + k u)/sqrt(1 + k^2)) where the shortest path L -> S -> F with S on the line
// obeys the law of reflection: the bisector of the unit directions from S to L and to F has no
// part across the generator, g(u) = (unit(L - S) + unit(F - S)).(n x e) = 0. This residual stays
// well conditioned at grazing incidence, where the plane crossing F -> L' (a ratio of the two
// small heights over the plane) and the coplanarity's triple product lose float32's digits. A point X is
// on the outer side for the azimuths of an arc about its own, of half-width acos(rho/|X_perp|),
// rho the cone's radius at X's level: the intersection of L's and F's arcs (up to two windows) is
// scanned in SREFL_CONE_REFLECTION_POINT_STEPS equal steps, so a window as narrow as a receiver
// next to the surface sees is sampled as finely as a wide one. A sign change of g is refined by
// the Illinois method on u(delta) = normalize(u_lo + delta axis x u_lo), the tangent of the angle
// from the step's start: the root is found from vectors, not angles, so the steps' sin and cos
// (whose GLSL precision is not guaranteed) only place the samples. The first root whose S lies
// between the rims is returned, as the twin's.
// Options: SREFL_CONE_REFLECTION_POINT_STEPS (default 16), SREFL_CONE_REFLECTION_POINT_ITERATIONS
// (Illinois iterations, default 12).
// Twin: ref::cone_reflection_point (reference/cone.hpp), which scans 64 steps and bisects.
// Error: float32 <= 9.9e-8 of-scene (where both find a point, the cases of cone_irradiance_exact);
//   model 0 (exact); measured by HeaderErrors_GL.cone_reflection_point
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CONE_REFLECTION_POINT
#define SREFL_CONE_REFLECTION_POINT
#ifndef SREFL_CONE_REFLECTION_POINT_STEPS
#define SREFL_CONE_REFLECTION_POINT_STEPS 16
#endif
#ifndef SREFL_CONE_REFLECTION_POINT_ITERATIONS
#define SREFL_CONE_REFLECTION_POINT_ITERATIONS 12
#endif
// The residual at the unit radial direction U (positions relative to C: wl = L - C, wf = F - C,
// base = -axis h/2): at the point S of the generator's line where the path L -> S -> F is
// shortest (the unfolding: S = P + (l + (f - l) lp/(lp + fp)) e, l and f the projections of L and
// F on the line of unit direction e, lp and fp their distances from it), the bisector of the unit
// directions to L and F across the generator: 0 where it is the normal (the law of reflection).
// (one line: GLSL before 4.20 and ESSL 3.00 have no line continuation)
#define SREFL_CONE_G(U, out_g) { vec3 P_ = base + r0 * (U); vec3 e_ = (axis + k * (U)) * cb; vec3 n_ = ((U) - k * axis) * cb; vec3 pl_ = wl - P_, pf_ = wf - P_; float l_ = dot(pl_, e_), f_ = dot(pf_, e_); float lp_ = length(pl_ - l_ * e_), fp_ = length(pf_ - f_ * e_); vec3 S_ = (l_ + (f_ - l_) * (lp_ / (lp_ + fp_))) * e_; out_g = dot(normalize(pl_ - S_) + normalize(pf_ - S_), cross(n_, e_)); }
vec4 srefl_cone_reflection_point(vec3 F, vec3 L, vec3 C, vec3 axis, float r0, float r1, float h) {
    vec3 e1 = normalize(cross(axis, abs(axis.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec3 e2 = cross(axis, e1);
    float k = (r1 - r0) / h, cb = inversesqrt(1.0 + k * k);
    vec3 wl = L - C, wf = F - C, base = -0.5 * h * axis;
    // Each point's outer arc (center, half-width; < 0: none).
    vec2 ql = vec2(dot(wl, e1), dot(wl, e2)), qf = vec2(dot(wf, e1), dot(wf, e2));
    float cl = (r0 + k * (dot(wl, axis) + 0.5 * h)) / max(length(ql), 1e-30);
    float cf = (r0 + k * (dot(wf, axis) + 0.5 * h)) / max(length(qf), 1e-30);
    const float pi = 3.14159265358979;
    // Widened by 1e-4 of a turn for acos' rounding: the root's own sides are checked below.
    float al = cl >= 1.0 ? -1.0 : cl <= -1.0 ? pi : min(acos(cl) + 1e-4, pi);
    float af = cf >= 1.0 ? -1.0 : cf <= -1.0 ? pi : min(acos(cf) + 1e-4, pi);
    if (al < 0.0 || af < 0.0) return vec4(0.0);
    float phl = atan(ql.y, ql.x);
    float delta = atan(qf.y, qf.x) - phl;
    delta -= 2.0 * pi * floor(delta / (2.0 * pi) + 0.5);  // to [-pi, pi]
    for (int m = -1; m <= 1; ++m) {
        float lo = max(-al, delta - af + 2.0 * pi * float(m));
        float hi = min(al, delta + af + 2.0 * pi * float(m));
        if (!(lo < hi)) continue;
        float step = (hi - lo) / float(SREFL_CONE_REFLECTION_POINT_STEPS);
        vec3 u0 = cos(phl + lo) * e1 + sin(phl + lo) * e2;
        float g0;
        SREFL_CONE_G(u0, g0);
        for (int i = 1; i <= SREFL_CONE_REFLECTION_POINT_STEPS; ++i) {
            float ph = phl + lo + float(i) * step;
            vec3 u1 = cos(ph) * e1 + sin(ph) * e2;
            float g1;
            SREFL_CONE_G(u1, g1);
            if ((g0 > 0.0) != (g1 > 0.0) || g0 == 0.0) {
                // Illinois on delta in [0, d1], u(delta) = normalize(u0 + delta t0).
                vec3 t0 = cross(axis, u0);
                float d1 = dot(u1, t0) / dot(u1, u0);
                float xa = 0.0, ga = g0, xb = d1, gb = g1;
                for (int it = 0; it < SREFL_CONE_REFLECTION_POINT_ITERATIONS; ++it) {
                    if (ga == 0.0 || gb == ga) break;
                    float x = xb - gb * (xb - xa) / (gb - ga);
                    float gx;
                    vec3 ux = normalize(u0 + x * t0);
                    SREFL_CONE_G(ux, gx);
                    if ((gx > 0.0) == (gb > 0.0)) ga *= 0.5;  // the retained end's weight halves (Illinois)
                    else xa = xb, ga = gb;
                    xb = x, gb = gx;
                }
                float xr = ga == 0.0 ? xa : xb;  // the last iterate (ga is scaled by the halvings)
                vec3 u = normalize(u0 + xr * t0);
                vec3 P = base + r0 * u, n = (u - k * axis) * cb, e = (axis + k * u) * cb;
                vec3 pl = wl - P, pf = wf - P;
                float a = dot(pl, n), b = dot(pf, n), l = dot(pl, e), f = dot(pf, e);
                float lp = length(pl - l * e), fp = length(pf - f * e);
                float sigma = l + (f - l) * (lp / (lp + fp));  // S = P + sigma e
                vec3 S = P + sigma * e;
                float along = sigma * cb / h;  // |d| = h/cb
                if (a > 0.0 && b > 0.0 && along >= 0.0 && along <= 1.0 && r0 + (r1 - r0) * along > 0.0)
                    return vec4(C + S, 1.0);
            }
            u0 = u1, g0 = g1;
        }
    }
    return vec4(0.0);
}
#undef SREFL_CONE_G
#endif
