// srefl_sphere_irradiance_exact_sized: E at a receiver from a light with a size (a uniform sphere)
// reflected by a mirror sphere, the exact integral (docs/physics.md, "Lights with a size").
//   F  the receiver point, N its unit normal (the floor: (0, 1, 0))
//   L  the light's center, I its intensity [W/sr], rho its radius [scene units] (0: the point light)
//   C  the mirror sphere's center, r its radius [scene units], R its reflectance in [0, 1]
// Returns E [W/m^2], >= 0, never NaN. Precondition: the light sphere does not meet the mirror.
//
// Method. Integrate over the mirror's unit normals n (M = C + r n, omega = (M - F)/|M - F|, the
// reflected direction d = omega - 2 (omega.n) n, radiance Le = I/(pi rho^2)):
//   E = R Le Integral [n seen from F][N.(M - F) > 0][the half-line M + t d meets the light]
//       (N.omega)(-n.omega) r^2/|M - F|^2 dn.
// The set of n is about n0, the normal whose reflection passes the light's center (Alhazen's
// problem, srefl_alhazen_reflection_normal); where F is in the shadow of that center, the
// silhouette's normal on L's side instead (the set, if any, touches the silhouette there). The
// map n -> p (L's offset from the reflected half-line) is linear near n0 with Jacobian J (the
// chain rule through omega, d and t, exact), so the set is nearly the ellipse |J (n - n0)| < rho:
// the azimuths are taken uniform in the image of J (the set's boundary is then nearly a circle,
// and the trapezoid rule in them converges fast), each ray's edge from the linear model, then
// SREFL_SPHERE_SIZED_SECANT_STEPS secant steps on |p|/rho - 1 (none where the set is smaller than
// SREFL_SPHERE_SIZED_LINEAR_ANGLE, 3e-3 rad: there float32 could not resolve |p| - rho, and the
// linear model's error, 0.8 (rho/D)^2 relative, is below 1e-5), clipped in closed form to
// the cap seen from F (n.(F - C) >= r) and to the receiver's horizon. A ray's normals are
// normalize(n0 + tau v) (the gnomonic map, dn = tau dtau dpsi/(1 + tau^2)^(3/2)): no sine or
// cosine per point, and the cap's clip is the tangent of its arc's end, read off the end's
// (cos, sin) up to a factor. Along each ray SREFL_SPHERE_SIZED_GAUSS Gauss-Legendre nodes. In
// these variables the rule divides by rho nowhere: at rho = 0 it is R I h(n0)/|det J|,
// Coddington's point formula (to 4e-16 in double).
// Options: SREFL_SPHERE_SIZED_AZIMUTHS (8, 12 or 16, default 12), SREFL_SPHERE_SIZED_GAUSS (2, 3 or 4;
// default 3: in tau the weight 1/(1 + tau^2)^(3/2) takes one node more than sin(theta) in
// theta), SREFL_SPHERE_SIZED_SECANT_STEPS (default 3; 5 change nothing),
// SREFL_SPHERE_SIZED_LINEAR_ANGLE [rad].
// Error (the double twin, srefl::ref::sphere_irradiance_exact_sized, against the light's surface
// integral ref::sphere_irradiance_sized_surface at 48 x 96 nodes, rel-L1 over 40 floor points on a
// line through the patch, D = |L - C| = 1, r = 0.5; SphereSizedExact.* in
// tests/unit/test_sphere_sized_exact.cpp): below the sphere 1.6e-6 (rho/D 0.01), 7.5e-6 (0.1),
// 2.3e-5 (0.3); beside it, across its shadow's edge, 4.8e-7, 1.0e-4, 7.0e-4. Beside, the error is
// the trapezoid's at the kinks where the visible cap clips the rays (12 azimuths: 7.0e-4, 16:
// 3.1e-4, 32: 9.3e-5 at rho/D 0.3). Float32 adds 2e-7 to 6e-6 rel-L1 (SphereSizedGlsl_GL in
// tests/gl/test_sphere_sized_glsl.cpp; per point up to ~2e-4 near the mirror: |p| - rho from
// O(|L - M|) vectors). GPU floor maps: tests/gl/test_floor_sized.cpp.
// The Error line's maps span the lit part of [-6, 6]^2, far field included, so their rel-L1 is
// below these lines' across the shadow's edge (7.0e-4 at 0.3 beside): a window on the edge alone
// gets the line's figure.
// Cost: one Alhazen solve, the Jacobian (~80 flops), then per azimuth 3 + G mirror points (~35
// flops and two inversesqrt each) and the clips (one sqrt, two divisions; the horizon's atan and
// acos only where it can cut, never on the floor): ~12 x 350 flops at the defaults; the floor
// pass takes ~25x the point formula's time on llvmpipe (srefl bench, rows edge_sphere_sized).
// Twin: srefl::ref::sphere_irradiance_exact_sized (host/reference/sphere_sized_exact.hpp; it takes
// any even number of azimuths as a parameter). Each ray: srefl_sphere_sized_ray.
// Error: float32 <= 6.1e-6 rel-L1 (48^2 floor maps over the lit part of [-6, 6]^2, light below,
//   beside, and 0.1 r off the surface; r 0.5 to 0.6, rho/|L - C| 0.01 to 0.3); model <= 8.5e-5
//   rel-L1 (against the light's surface integral at 32 x 64 nodes, 10^2 maps, light below and
//   beside, rho/|L - C| 0.01 to 0.3, worst at 0.3);
//   measured by HeaderErrors_GL.sphere_irradiance_exact_sized
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_SPHERE_IRRADIANCE_EXACT_SIZED
#define SREFL_SPHERE_IRRADIANCE_EXACT_SIZED
#ifndef SREFL_SPHERE_SIZED_AZIMUTHS
#define SREFL_SPHERE_SIZED_AZIMUTHS 12
#endif
#if SREFL_SPHERE_SIZED_AZIMUTHS != 8 && SREFL_SPHERE_SIZED_AZIMUTHS != 12 && SREFL_SPHERE_SIZED_AZIMUTHS != 16
#error SREFL_SPHERE_SIZED_AZIMUTHS must be 8, 12 or 16
#endif
#ifndef SREFL_SPHERE_SIZED_LINEAR_ANGLE
#define SREFL_SPHERE_SIZED_LINEAR_ANGLE 3e-3
#endif
#include "lib/alhazen_reflection_normal.glsl"
#include "lib/sphere_sized_ray.glsl"
#include "lib/constants.glsl"
float srefl_sphere_irradiance_exact_sized(vec3 F, vec3 N, vec3 L, float I, float rho, vec3 C, float r, float R) {
    vec3 f = F - C, l = L - C;
    float a = length(l), b = length(f);
    vec3 ex = l / a;
    float fx = dot(f, ex);
    vec3 e = f - fx * ex;
    float fy = length(e);
    // fy = 0 (F on the axis): any plane through it
    vec3 ey = fy > 1e-6 * b ? e / fy : normalize(cross(ex, abs(ex.x) < 0.5 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec2 m = srefl_alhazen_reflection_normal(a, vec2(fx, fy), r);
    bool centered = dot(m, m) > 0.0;
    float rb = r / b;
    // In the shadow of the center: u = F's direction turned back towards L by acos(r/b).
    vec2 u = vec2(fx, fy) / b;
    float qb = sqrt(max(1.0 - rb * rb, 0.0));
    if (!centered) m = vec2(u.x * rb + u.y * qb, u.y * rb - u.x * qb);
    vec3 n0 = m.x * ex + m.y * ey, e1 = -m.y * ex + m.x * ey, e2 = cross(ex, ey);
    vec3 g = r * n0 - f;
    float G = length(g);
    vec3 om = g / G;
    float c = dot(om, n0);
    vec3 d = om - 2.0 * c * n0, q = l - r * n0;
    float t = dot(q, d);
    vec3 p0 = q - t * d;
    // J's columns: dp along e1 and e2 at n0.
    vec3 P1, P2;
    for (int i = 0; i < 2; ++i) {
        vec3 et = i == 0 ? e1 : e2;
        vec3 dom = r * (et - om * dot(om, et)) / G;
        float dc = dot(dom, n0) + dot(om, et);
        vec3 dd = dom - 2.0 * (dc * n0 + c * et);
        float dt = -r * dot(et, d) + dot(q, dd);
        vec3 dp = -r * et - dt * d - t * dd;
        if (i == 0) P1 = dp;
        else P2 = dp;
    }
    // J upper triangular in (e1, e2) and (k1, k2), k1 along P1.
    float j11 = length(P1);
    vec3 k1 = P1 / max(j11, 1e-30);
    float j12 = dot(P2, k1);
    vec3 rest = P2 - j12 * k1;
    float j22 = length(rest);
    vec3 k2 = rest / max(j22, 1e-30);
    float det = j11 * j22;
    float irho = 1.0 / max(rho, 1e-30);
    // The light's center's offset in the image plane in units of rho (0 where n0 reflects it).
    vec2 pc = centered ? vec2(0.0) : vec2(dot(p0, k1), dot(p0, k2)) * irho;
    float f0 = centered ? -1.0 : length(p0) * irho - 1.0;
    bool lit = L.y > 0.0 && a > r && b > r && det > 0.0 && f0 < 0.0 && (centered || rho > 0.0);
    float horizon = dot(N, f) / r;
    // The secant for every ray or for none (rays refined and rays not would break the cancellation
    // of the linear model's first-order error between opposite rays); rho |J|_F/det bounds the
    // largest ray's angle.
    bool refine = rho * length(vec3(j11, j12, j22)) > SREFL_SPHERE_SIZED_LINEAR_ANGLE * det;
    // The K rays written out, no loop: llvmpipe caps the iterations of all loops nested in one
    // outermost loop at 65535, and the floor map's 32 x 32 sub-samples of an edge pixel are one
    // such loop (a loop over the azimuths there dropped terms at 2 lights x 2 spheres). (One line:
    // GLSL 3.30 has no line continuation.)
    const float dphi = SREFL_TWO_PI / float(SREFL_SPHERE_SIZED_AZIMUTHS);
#define SREFL_SPHERE_SIZED_RAY(i) srefl_sphere_sized_ray(vec2(cos((float(i) + 0.5) * dphi), sin((float(i) + 0.5) * dphi)), n0, e1, e2, f, l, N, r, b, rb, horizon, rho, irho, vec3(j11, j12, j22), pc, f0, refine)
    float sum = SREFL_SPHERE_SIZED_RAY(0) + SREFL_SPHERE_SIZED_RAY(1) + SREFL_SPHERE_SIZED_RAY(2) + SREFL_SPHERE_SIZED_RAY(3) +
                SREFL_SPHERE_SIZED_RAY(4) + SREFL_SPHERE_SIZED_RAY(5) + SREFL_SPHERE_SIZED_RAY(6) + SREFL_SPHERE_SIZED_RAY(7);
#if SREFL_SPHERE_SIZED_AZIMUTHS >= 12
    sum += SREFL_SPHERE_SIZED_RAY(8) + SREFL_SPHERE_SIZED_RAY(9) + SREFL_SPHERE_SIZED_RAY(10) + SREFL_SPHERE_SIZED_RAY(11);
#endif
#if SREFL_SPHERE_SIZED_AZIMUTHS >= 16
    sum += SREFL_SPHERE_SIZED_RAY(12) + SREFL_SPHERE_SIZED_RAY(13) + SREFL_SPHERE_SIZED_RAY(14) + SREFL_SPHERE_SIZED_RAY(15);
#endif
#undef SREFL_SPHERE_SIZED_RAY
    // R Le dn, Le = I/(pi rho^2); in the gnomonic polar coordinates dn = tau dtau dpsi/(1 +
    // tau^2)^(3/2), and tau dtau dpsi = rho^2 sigma dsigma dphi/det J.
    return lit ? R * I * 2.0 / float(SREFL_SPHERE_SIZED_AZIMUTHS) * sum / det : 0.0;
}
#endif
