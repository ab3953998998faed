// srefl_sphere_irradiance_exact_sized: E at a receiver from a light with a size (a uniform sphere)
// reflected by a mirror sphere, the exact integral (docs/physics.md, "Lights with a size").
//   F  the receiver point, N its unit normal (the floor: (0, 1, 0))
//   L  the light's center, I its intensity [W/sr], rho its radius [scene units] (0: the point light)
//   C  the mirror sphere's center, r its radius [scene units], R its reflectance in [0, 1]
// Returns E [W/m^2], >= 0, never NaN. Pass positions relative to an origin near C, as for
// srefl_sphere_irradiance_exact_at. Precondition: the light sphere does not meet the mirror.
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
// Options: SREFL_SPHERE_SIZED_AZIMUTHS (even, default 12), SREFL_SPHERE_SIZED_GAUSS (2, 3 or 4;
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
// Cost: one Alhazen solve, the Jacobian (~80 flops), then per azimuth 3 + G mirror points (~35
// flops and two inversesqrt each) and the clips (one sqrt, two divisions; the horizon's atan and
// acos only where it can cut, never on the floor): ~12 x 350 flops at the defaults; the floor
// pass takes ~25x the point formula's time on llvmpipe (srefl bench, rows edge_sphere_sized).
// Twin: srefl::ref::sphere_irradiance_exact_sized (host/reference/sphere_sized_exact.hpp).
#ifndef SREFL_SPHERE_IRRADIANCE_EXACT_SIZED
#define SREFL_SPHERE_IRRADIANCE_EXACT_SIZED
#ifndef SREFL_SPHERE_SIZED_AZIMUTHS
#define SREFL_SPHERE_SIZED_AZIMUTHS 12
#endif
#ifndef SREFL_SPHERE_SIZED_GAUSS
#define SREFL_SPHERE_SIZED_GAUSS 3
#endif
#ifndef SREFL_SPHERE_SIZED_SECANT_STEPS
#define SREFL_SPHERE_SIZED_SECANT_STEPS 3
#endif
#ifndef SREFL_SPHERE_SIZED_LINEAR_ANGLE
#define SREFL_SPHERE_SIZED_LINEAR_ANGLE 3e-3
#endif
#include "lib/alhazen_reflection_normal.glsl"
float srefl_sphere_irradiance_exact_sized(vec3 F, vec3 N, vec3 L, float I, float rho, vec3 C, float r, float R) {
#if SREFL_SPHERE_SIZED_GAUSS == 4
    const float gx[4] = float[4](-0.8611363, -0.3399810, 0.3399810, 0.8611363);
    const float gw[4] = float[4](0.3478548, 0.6521452, 0.6521452, 0.3478548);
#elif SREFL_SPHERE_SIZED_GAUSS == 3
    const float gx[3] = float[3](-0.7745967, 0.0, 0.7745967);
    const float gw[3] = float[3](0.5555556, 0.8888889, 0.5555556);
#else
    const float gx[2] = float[2](-0.5773503, 0.5773503);
    const float gw[2] = float[2](1.0, 1.0);
#endif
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
    float sum = 0.0;
    // The azimuths (k + 1/2) 2 pi/K by rotation (float32 drifts by ~K ulps).
    float dphi = 6.2831853 / float(SREFL_SPHERE_SIZED_AZIMUTHS);
    vec2 turn = vec2(cos(dphi), sin(dphi)), u_k = vec2(cos(0.5 * dphi), sin(0.5 * dphi));
    for (int k = 0; k < SREFL_SPHERE_SIZED_AZIMUTHS; ++k, u_k = vec2(u_k.x * turn.x - u_k.y * turn.y, u_k.x * turn.y + u_k.y * turn.x)) {
        // t = J^-1 u_k: the tangent direction whose image is that unit vector.
        float t2 = u_k.y / j22, t1 = (u_k.x - j12 * t2) / j11;
        float tl = length(vec2(t1, t2));
        vec3 v = (t1 * e1 + t2 * e2) / tl;
        // The ray's normals: normalize(n0 + tau v) (the gnomonic map: no trigonometry), tau = scale sigma.
        float scale = rho * tl;
        // The linear model's edge: |pc + sigma u_k| = 1, sigma = s/rho.
        float bq = dot(pc, u_k), cq = dot(pc, pc) - 1.0;
        float sigma = -bq + sqrt(max(bq * bq - cq, 0.0));
        if (refine) {
            // tau kept below 10 (84 degrees)
            float s0 = 0.0, g0 = f0, s1 = sigma, s_max = 10.0 / scale;
            for (int i = 0; i < SREFL_SPHERE_SIZED_SECANT_STEPS; ++i) {
                vec3 nn = normalize(n0 + scale * s1 * v);
                vec3 oo = normalize(r * nn - f);
                vec3 dn = oo - 2.0 * dot(oo, nn) * nn, qn = l - r * nn;
                float tn = dot(qn, dn);
                float g1 = length(tn > 0.0 ? qn - tn * dn : qn) * irho - 1.0;
                float s2 = g1 != g0 ? s1 - g1 * (s1 - s0) / (g1 - g0) : s1;
                s0 = s1;
                g0 = g1;
                s1 = clamp(s2, 0.0, s_max);
            }
            sigma = s1;
        }
        // Clip to the cap seen from F, n.(F - C)/b >= r/b: along the ray A cos(theta) + B
        // sin(theta) >= c, held on the arc psi +- alpha (alpha < pi/2 as c > 0) whose ends are
        // (cos, sin) ~ (A c -+ B S, B c +- A S), S = sqrt(A^2 + B^2 - c^2): their signs place them,
        // their ratios are tan(theta) = tau, no trigonometry.
        float lo = 0.0, hi = scale * sigma;
        float A = dot(n0, f) / b, B = dot(v, f) / b, S2 = A * A + B * B - rb * rb, S = sqrt(max(S2, 0.0));
        float ex_ = A * rb - B * S, ey_ = B * rb + A * S, px = A * rb + B * S, py = B * rb - A * S;
        if (!(S2 > 0.0) || ey_ < 0.0 || (py >= 0.0 && px <= 0.0)) hi = -1.0;
        if (ex_ > 0.0) hi = min(hi, ey_ / ex_);
        if (py >= 0.0 && px > 0.0) lo = py / px;
        // The receiver's horizon, N.(M - F) > 0 (none on the floor under a sphere above it):
        // A cos(theta) + B sin(theta) >= cc on [psi - alpha, psi + alpha], psi = atan(B, A), alpha =
        // acos(cc/|(A, B)|); cc <= -|(A, B)|: everywhere (the interval would wrap).
        float Ah = dot(n0, N), Bh = dot(v, N), len = length(vec2(Ah, Bh));
        if (horizon >= len) hi = -1.0;
        else if (horizon > -len) {
            float psi = atan(Bh, Ah), alpha = acos(horizon / len);
            if (psi - alpha > 0.0) lo = max(lo, psi - alpha < 1.5707963 ? tan(psi - alpha) : 1e30);
            if (psi + alpha < 1.5707963) hi = min(hi, psi + alpha > 0.0 ? tan(psi + alpha) : -1.0);
        }
        float s_lo = scale > 0.0 ? lo / scale : 0.0;
        float s_hi = scale > 0.0 ? hi / scale : sigma;
        if (!(s_hi > s_lo)) continue;
        float ray = 0.0;
        for (int j = 0; j < SREFL_SPHERE_SIZED_GAUSS; ++j) {
            float s = 0.5 * (s_lo + s_hi) + 0.5 * (s_hi - s_lo) * gx[j];
            float tau = scale * s, w2 = 1.0 / (1.0 + tau * tau);
            vec3 nn = (n0 + tau * v) * sqrt(w2);
            vec3 gn = r * nn - f;
            float G2 = dot(gn, gn);
            vec3 oo = gn * inversesqrt(G2);
            ray += gw[j] * max(dot(N, oo), 0.0) * -dot(oo, nn) * r * r / G2 * s * w2 * sqrt(w2);
        }
        sum += 0.5 * (s_hi - s_lo) * ray;
    }
    // R Le dn, Le = I/(pi rho^2); in the gnomonic polar coordinates dn = tau dtau dpsi/(1 +
    // tau^2)^(3/2), and tau dtau dpsi = rho^2 sigma dsigma dphi/det J.
    return lit ? R * I * 2.0 / float(SREFL_SPHERE_SIZED_AZIMUTHS) * sum / det : 0.0;
}
#endif
