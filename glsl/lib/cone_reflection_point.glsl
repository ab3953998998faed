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
// between the rims is returned, as the twin's. The windows' scans, each bracket's refinement and
// its root's check are one flat loop of one residual a trip: the scan stops at a bracket, refines
// it, and goes on past a rejected root (a loop within a loop runs a wave's longest inner trips at
// each outer trip, and a compiler's static estimate weighs it its trips times the outer's).
// Options: SREFL_CONE_REFLECTION_POINT_STEPS (default 16), SREFL_CONE_REFLECTION_POINT_ITERATIONS
// (Illinois iterations at most, default 12), SREFL_CONE_REFLECTION_POINT_TOLERANCE (the Illinois
// step, relative to the bracket, under which its iterate is taken: default 6e-8, float32's
// resolution of the bracket; 0: every iteration).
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
#ifndef SREFL_CONE_REFLECTION_POINT_TOLERANCE
#define SREFL_CONE_REFLECTION_POINT_TOLERANCE 6e-8
#endif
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
    // The windows (lo, hi) about L's azimuth in scan order, the empty ones (lo >= hi) passed over:
    // wa the one scanned, wb the next. F's arc and its copies 2 pi to either side meet L's in at
    // most two: the copy at -2 pi only where delta > 0, the one at +2 pi only where delta < 0.
    vec2 wa = vec2(max(-al, delta - af - 2.0 * pi), min(al, delta + af - 2.0 * pi));
    vec2 wb = vec2(max(-al, delta - af), min(al, delta + af));
    if (!(wa.x < wa.y)) wa = wb, wb = vec2(max(-al, delta - af + 2.0 * pi), min(al, delta + af + 2.0 * pi));
    if (!(wa.x < wa.y)) wa = wb, wb = vec2(0.0);
    if (!(wa.x < wa.y)) return vec4(0.0);
    float step = (wa.y - wa.x) / float(SREFL_CONE_REFLECTION_POINT_STEPS);
    // One loop, one residual a trip (a loop in a loop costs its trips times the outer's): the
    // scan's sample i of the window wa while it < 0; from a step (u0, g0) -> (u1, g1) whose g
    // changes sign, the Illinois iterates x on delta in [0, d1], u(delta) = normalize(u0 + delta t0)
    // (it of them so far), then the check of the root's point; a rejected root lets the scan go on
    // from u1.
    int i = 0, it = -1;
    vec3 u0 = vec3(0.0), u1 = vec3(0.0), t0 = vec3(0.0);
    float g0 = 0.0, g1 = 0.0, xa = 0.0, ga = 0.0, xb = 0.0, gb = 0.0, x = 0.0, tol = 0.0;
    const int trips = 3 * (SREFL_CONE_REFLECTION_POINT_STEPS + 1) * (SREFL_CONE_REFLECTION_POINT_ITERATIONS + 2);
    for (int trip = 0; trip < trips; ++trip) {
        vec3 u;
        if (it < 0) {
            float ph = phl + wa.x + float(i) * step;
            u = cos(ph) * e1 + sin(ph) * e2;
        } else {
            u = normalize(u0 + x * t0);
        }
        // The residual at u: at the point S = P + sigma e of the generator's line where the path
        // L -> S -> F is shortest (the unfolding: sigma = l + (f - l) lp/(lp + fp), l and f the
        // projections of L and F on the line of unit direction e, lp and fp their distances from
        // it), the bisector of the unit directions to L and F across the generator: 0 where it is
        // the normal (the law of reflection). Positions relative to C.
        vec3 P = base + r0 * u, e = (axis + k * u) * cb, n = (u - k * axis) * cb;
        vec3 pl = wl - P, pf = wf - P;
        float l = dot(pl, e), f = dot(pf, e);
        float lp = length(pl - l * e), fp = length(pf - f * e);
        float sigma = l + (f - l) * (lp / (lp + fp));
        vec3 S = sigma * e;
        float g = dot(normalize(pl - S) + normalize(pf - S), cross(n, e));
        bool check = false;
        if (it < 0) {
            if (i > 0 && ((g0 > 0.0) != (g > 0.0) || g0 == 0.0)) {
                t0 = cross(axis, u0);
                xa = 0.0, ga = g0, xb = dot(u, t0) / dot(u, u0), gb = g;
                tol = SREFL_CONE_REFLECTION_POINT_TOLERANCE * abs(xb);
                u1 = u, g1 = g, it = 0;
                if (ga == 0.0 || gb == ga || SREFL_CONE_REFLECTION_POINT_ITERATIONS == 0) {
                    // No iterate (g0 = 0: the root is u0's): the next trip evaluates the end for the check.
                    x = ga == 0.0 ? xa : xb;
                    it = SREFL_CONE_REFLECTION_POINT_ITERATIONS;
                } else {
                    x = xb - gb * (xb - xa) / (gb - ga);
                }
            } else {
                u0 = u, g0 = g, ++i;
            }
        } else if (it < SREFL_CONE_REFLECTION_POINT_ITERATIONS) {
            if ((g > 0.0) == (gb > 0.0)) ga *= 0.5;  // the retained end's weight halves (Illinois)
            else xa = xb, ga = gb;
            xb = x, gb = g, ++it;
            // The last iterate is this trip's u: ga turns 0 only as g1 = 0's end, where x was d1.
            check = it == SREFL_CONE_REFLECTION_POINT_ITERATIONS || ga == 0.0 || gb == ga;
            if (!check) {
                x = xb - gb * (xb - xa) / (gb - ga);
                // A step under float32's resolution of the bracket: this iterate is the root.
                check = abs(x - xb) < tol;
            }
        } else {
            check = true;
        }
        if (check) {
            float along = sigma * cb / h;  // |d| = h/cb
            if (dot(pl, n) > 0.0 && dot(pf, n) > 0.0 && along >= 0.0 && along <= 1.0 && r0 + (r1 - r0) * along > 0.0)
                return vec4(C + (P + S), 1.0);
            u0 = u1, g0 = g1, it = -1, ++i;
        }
        if (i > SREFL_CONE_REFLECTION_POINT_STEPS) {
            wa = wb, wb = vec2(0.0), i = 0;
            if (!(wa.x < wa.y)) break;
            step = (wa.y - wa.x) / float(SREFL_CONE_REFLECTION_POINT_STEPS);
        }
    }
    return vec4(0.0);
}
#endif
