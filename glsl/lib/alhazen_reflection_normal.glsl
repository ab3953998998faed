// srefl_alhazen_reflection_normal: the in-plane reflection problem every round mirror's
// cross-section poses (docs/physics.md "Physically exact"; Alhazen's problem): a round mirror of
// radius r around the origin, the light at (a, 0), the receiver at f = b (cos phi, sin phi),
// fy >= 0.
//   a  the light's distance from the center; f the receiver point; r the radius [scene units]
// Returns the unit normal m at the reflection point S = r m, seen from both (a m.x > r and
// f.m > r); vec2(0.0) where there is none (a <= r, |f| <= r, or f in the mirror's shadow:
// phi >= acos(r/a) + acos(r/b)).
//
// Method. The law of reflection as equal tangents of the angles to the normal, divided by a b,
// is a trig-free polynomial in m:
//   g(alpha) = sin(2 alpha - phi) - (r/b) sin(alpha) + (r/a) sin(phi - alpha) = 0.
// Start at the middle of the arc of S seen from both ends (alpha in
// [max(0, phi - acos(r/b)), min(phi, acos(r/a))]), then SREFL_ALHAZEN_REFLECTION_NORMAL_STEPS
// Halley steps, each rotating m by delta as normalize((1 - delta^2/3) m + delta m_perp), a
// rotation exact to O(delta^5). No trigonometry, no branches in the loop. Its effect on E: see
// the callers' headers (the sphere's: 2 steps reach the float32 floor over 1000 random scenes;
// the mirror kinds that call it name no other, so a scene's shader holds no kind it lacks). C++ twin: srefl::ref::alhazen_reflection_normal
// (host/reference/sphere.hpp; an Illinois root there).
// Error: float32 <= 1.1e-6 rad (r = 1, a 1.001 to 100, b 1.001 to 1000, phi over the arc seen from
//   both; 2e4 inputs; 2 Halley steps against the converged root; where both find one); model 0
//   (exact: the root of the law of reflection);
//   measured by HeaderErrors_GL.alhazen_reflection_normal
#ifndef SREFL_ALHAZEN_REFLECTION_NORMAL
#define SREFL_ALHAZEN_REFLECTION_NORMAL
#ifndef SREFL_ALHAZEN_REFLECTION_NORMAL_STEPS
#ifdef SREFL_SPHERE_IRRADIANCE_EXACT_STEPS
#define SREFL_ALHAZEN_REFLECTION_NORMAL_STEPS SREFL_SPHERE_IRRADIANCE_EXACT_STEPS
#else
#define SREFL_ALHAZEN_REFLECTION_NORMAL_STEPS 2
#endif
#endif
vec2 srefl_alhazen_reflection_normal(float a, vec2 f, float r) {
    float b = length(f);
    vec2 u = f / b;                                     // (cos phi, sin phi)
    float ra = r / a, rb = r / b;                       // cosines of the visibility half-angles
    float qa = sqrt(max(1.0 - ra * ra, 0.0)), qb = sqrt(max(1.0 - rb * rb, 0.0));  // their sines
    bool seen = a > r && b > r && u.x > ra * rb - qa * qb;  // cos phi > cos(sum)
    // The visible arc's ends: rotate u back by acos(rb) if that is past 0, and acos(ra) if < phi.
    vec2 m_lo = u.x < rb ? vec2(u.x * rb + u.y * qb, u.y * rb - u.x * qb) : vec2(1.0, 0.0);
    vec2 m_hi = u.x < ra ? vec2(ra, qa) : u;
    vec2 m = m_lo + m_hi;
    m *= inversesqrt(max(dot(m, m), 1e-30));  // zero only in the shadow (not seen)
    for (int i = 0; i < SREFL_ALHAZEN_REFLECTION_NORMAL_STEPS; ++i) {
        float sa = u.y * m.x - u.x * m.y, ca = u.x * m.x + u.y * m.y;  // sin, cos(phi - alpha)
        float p = m.y * ca - m.x * sa, q = m.x * ca + m.y * sa;         // sin, cos(2 alpha - phi)
        float g = p - rb * m.y + ra * sa;
        float g1 = 2.0 * q - rb * m.x - ra * ca;  // dg/dalpha
        // d2g/dalpha2 = -4 p + rb m.y - ra sa = -3 p - g. Halley; the max only keeps 1/0 away.
        float d = -g * g1 / max(g1 * g1 + 0.5 * g * (3.0 * p + g), 1e-30);
        m = normalize((1.0 - d * d / 3.0) * m + d * vec2(-m.y, m.x));
    }
    return seen ? m : vec2(0.0);
}
#endif
