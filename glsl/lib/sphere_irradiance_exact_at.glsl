// srefl_sphere_irradiance_exact_at: E at a receiver reflected by a mirror sphere, physically exact
// (docs/physics.md, "Physically exact": Alhazen's problem, then Coddington's equations; "Any
// receiver": E = E_perp max(N.(S - F), 0)/t).
//   F  the receiver point, N its unit normal (its front side; the floor: (0, 1, 0))
//   L  the light, I its intensity [W/sr]
//   C  the sphere's center, r its radius [scene units], R its reflectance in [0, 1]
// Returns E [W/m^2]; 0 (never NaN) where there is no reflection: F in the sphere's geometric
// shadow (phi >= acos(r/a) + acos(r/b)), F or L inside the sphere, the light at or under the
// floor, or the reflection point S behind the receiver (N.(S - F) <= 0; on the floor: S not above
// F). Nothing in the solver assumes F on the floor: the plane of L, C, F, the visibility half-angles
// and the shadow test are the receiver's; the floor enters only through L.y > 0. Pass positions relative to an origin (ox, 0, oz)
// near C (y stays the height over the floor); |F - C| = 1e3 r works (E ~ 1/rho^3 there).
//
// Method. In the plane of L, C, F: C at the origin, L = (a, 0), F = b (cos phi, sin phi),
// S = r m, m = (cos alpha, sin alpha). The law of reflection as equal tangents of the angles to
// the normal, divided by a b, is a trig-free polynomial in m:
//   g(alpha) = sin(2 alpha - phi) - (r/b) sin(alpha) + (r/a) sin(phi - alpha) = 0.
// Start at the middle of the arc of S seen from both L and F (alpha in
// [max(0, phi - acos(r/b)), min(phi, acos(r/a))]), then SREFL_SPHERE_IRRADIANCE_EXACT_STEPS
// Halley steps, each rotating m by delta as normalize((1 - delta^2/3) m + delta m_perp), a
// rotation exact to O(delta^5). No trigonometry, no branches in the loop.
// Error (float32, against the double reference's Illinois root, host/reference/sphere.cpp,
// over 1000 random scenes with the light down to 1.01 r from the sphere and F out to 1e3 r;
// test SphereExactFloat32 in tests/unit/test_sphere_reference.cpp): rel-L1 of E, 2 steps:
// <= 2.4e-6 per scene, 2.5e-7 pooled, 1.7e-7 over 64x64 maps (the float32 floor; 3 steps give
// the same); 1 step: 5.9e-3 per scene. Newton instead of Halley needs 3 steps for the same.
// Through Mesa llvmpipe, a 256x256 map (light (0.3, 0.8, 0.1), r = 0.5 at (0, 2, 0)) matches the
// double reference to 7.3e-8 rel-L1. Cost: each step ~40 flops, one division, one inversesqrt.
// Twin: srefl::ref::sphere_irradiance_exact_at. SREFL_SPHERE_IRRADIANCE_EXACT_STEPS keeps the floor
// form's name: one option for both.
#ifndef SREFL_SPHERE_IRRADIANCE_EXACT_AT
#define SREFL_SPHERE_IRRADIANCE_EXACT_AT
#ifndef SREFL_SPHERE_IRRADIANCE_EXACT_STEPS
#define SREFL_SPHERE_IRRADIANCE_EXACT_STEPS 2
#endif
float srefl_sphere_irradiance_exact_at(vec3 F, vec3 N, vec3 L, float I, vec3 C, float r, float R) {
    vec3 V = L - C, w = F - C;
    float a = length(V), b = length(w);
    vec3 ex = V / a;
    float fx = dot(w, ex);
    vec3 e = w - fx * ex;
    float fy = length(e);
    vec3 ey = e * inversesqrt(max(fy * fy, 1e-30));  // fy = 0: on the axis, alpha = 0, unused
    vec2 u = vec2(fx, fy) / b;                          // (cos phi, sin phi)
    float ra = r / a, rb = r / b;                       // cosines of the visibility half-angles
    float qa = sqrt(max(1.0 - ra * ra, 0.0)), qb = sqrt(max(1.0 - rb * rb, 0.0));  // their sines
    bool lit = a > r && b > r && L.y > 0.0 && u.x > ra * rb - qa * qb;  // cos phi > cos(sum)
    // The visible arc's ends: rotate u back by acos(rb) if that is past 0, and acos(ra) if < phi.
    vec2 m_lo = u.x < rb ? vec2(u.x * rb + u.y * qb, u.y * rb - u.x * qb) : vec2(1.0, 0.0);
    vec2 m_hi = u.x < ra ? vec2(ra, qa) : u;
    vec2 m = m_lo + m_hi;
    m *= inversesqrt(max(dot(m, m), 1e-30));  // zero only in the shadow (not lit)
    for (int i = 0; i < SREFL_SPHERE_IRRADIANCE_EXACT_STEPS; ++i) {
        float sa = u.y * m.x - u.x * m.y, ca = u.x * m.x + u.y * m.y;  // sin, cos(phi - alpha)
        float p = m.y * ca - m.x * sa, q = m.x * ca + m.y * sa;         // sin, cos(2 alpha - phi)
        float g = p - rb * m.y + ra * sa;
        float g1 = 2.0 * q - rb * m.x - ra * ca;  // dg/dalpha
        // d2g/dalpha2 = -4 p + rb m.y - ra sa = -3 p - g. Halley; the max only keeps 1/0 away.
        float d = -g * g1 / max(g1 * g1 + 0.5 * g * (3.0 * p + g), 1e-30);
        m = normalize((1.0 - d * d / 3.0) * m + d * vec2(-m.y, m.x));
    }
    // Coddington (docs/physics.md), s = |S - L|, t = |F - S|, cos_i = m.(L - S)/s:
    // s_t = s r cos_i/(r cos_i + 2s), s_s = s r/(r + 2 s cos_i), both -> 0 (not 1/0) as cos_i -> 0.
    float s = length(vec2(a - r * m.x, -r * m.y));
    float t = length(vec2(fx - r * m.x, fy - r * m.y));
    float cos_i = (a * m.x - r) / s;
    // N.(S - F); with N = (0, 1, 0) the dots are ex.y, ey.y and w.y exactly (the floor form bit for bit)
    float down = r * (m.x * dot(N, ex) + m.y * dot(N, ey)) - dot(N, w);
    float kt = r * cos_i + 2.0 * s, ks = r + 2.0 * s * cos_i;
    float st = s * r * cos_i / kt, ss = s * r / ks;
    // E_perp = R I s_t s_s/(s^2 (s_t + t)(s_s + t)), s_t s_s/s^2 = r^2 cos_i/(kt ks); E = E_perp down/t
    float E = R * I * r * r * cos_i / (kt * ks * (st + t) * (ss + t)) * down / t;
    return lit && cos_i > 0.0 && down > 0.0 ? E : 0.0;
}
#endif
