// srefl_sphere_sized_ray: one ray of srefl_sphere_irradiance_exact_sized's polar rule (its header
// has the method; docs/physics.md, "Lights with a size"): the integral along the great circle of
// normals from n0 whose image under the Jacobian J is the unit vector u, out to the set's edge.
//   u      the ray's direction in J's image plane (unit); n0, e1, e2 the center normal and the
//          tangent basis J is written in; f = F - C, l = L - C [scene units]; N the receiver's normal
//   r, b, rb  the mirror's radius, |f|, r/b; horizon N.f/r; rho, irho the light's radius and 1/rho
//   j      J's upper triangle (j11, j12, j22); pc the light's center's offset in the image plane
//          over rho (0 where n0 reflects it); f0 = |p(n0)|/rho - 1; refine: take the secant steps
// Returns the ray's integral of h sigma dsigma/(1 + tau^2)^(3/2), which the caller weights by
// 2 R I/(K det J). Options: SREFL_SPHERE_SIZED_GAUSS, SREFL_SPHERE_SIZED_SECANT_STEPS (the caller's).
// Twin: srefl::ref::sphere_sized_ray (host/reference/sphere_sized_exact.hpp).
// Error: float32 <= 6.1e-6 rel-L1 (through its caller's maps, those of
//   sphere_irradiance_exact_sized: 48^2 floor maps, light below, beside and 0.1 r off, rho/|L - C|
//   0.01 to 0.3); model 0 (exact: its caller's rule); measured by HeaderErrors_GL.sphere_sized_ray
#ifndef SREFL_SPHERE_SIZED_RAY_GLSL
#define SREFL_SPHERE_SIZED_RAY_GLSL
#ifndef SREFL_SPHERE_SIZED_GAUSS
#define SREFL_SPHERE_SIZED_GAUSS 3
#endif
#ifndef SREFL_SPHERE_SIZED_SECANT_STEPS
#define SREFL_SPHERE_SIZED_SECANT_STEPS 3
#endif
float srefl_sphere_sized_ray(vec2 u_k, vec3 n0, vec3 e1, vec3 e2, vec3 f, vec3 l, vec3 N, float r, float b, float rb,
                             float horizon, float rho, float irho, vec3 j, vec2 pc, float f0, bool refine) {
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
    float j11 = j.x, j12 = j.y, j22 = j.z;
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
    if (!(s_hi > s_lo)) return 0.0;
    float ray = 0.0;
    for (int node = 0; node < SREFL_SPHERE_SIZED_GAUSS; ++node) {
        float s = 0.5 * (s_lo + s_hi) + 0.5 * (s_hi - s_lo) * gx[node];
        float tau = scale * s, w2 = 1.0 / (1.0 + tau * tau);
        vec3 nn = (n0 + tau * v) * sqrt(w2);
        vec3 gn = r * nn - f;
        float G2 = dot(gn, gn);
        vec3 oo = gn * inversesqrt(G2);
        ray += gw[node] * max(dot(N, oo), 0.0) * -dot(oo, nn) * r * r / G2 * s * w2 * sqrt(w2);
    }
    return 0.5 * (s_hi - s_lo) * ray;
}
#endif

