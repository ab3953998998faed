// srefl_circle_irradiance_sized: E at a receiver from a light with a size, reflected by a mirror
// disc (docs/physics.md, "Lights with a size" and "Any receiver").
//   F  the receiver point, N its unit normal (the floor: (0, 1, 0))
//   L  the light's center, I its intensity [W/sr], rho its radius (> 0; 0 is a point test)
//   P  the disc's center, n its unit normal, r its radius, R its reflectance in [0, 1]
// Returns [W/m^2] the point formula at L' times the share of the cone to the virtual light that
// passes the aperture, weighted by N.omega (exact when it all passes: a uniform ball wholly above
// N's horizon gives the point formula at its center). Fast paths, exact: the cone's trace on the
// plane (srefl_cone_trace_ellipse) lies within its semi-major axis A of its center C, so
// |C - P| + A <= r gives the point formula and |C - P| - A >= r gives 0. Across the rim, in the
// cone's gnomonic chart (srefl_disc_rim_gnomonic at the rim point nearest C): there the cone is
// the circle of radius tan(beta) about the origin exactly, N.omega d omega is (N.w)(1 + N.xi/(N.w))
// (1 + |xi|^2)^-2 d xi, and the rim's image is taken as its osculating circle; srefl_disc_rim_fraction
// integrates the weight (1 + slope x)(1 - 2 |xi|^2) over the lens. No loops; no trigonometry unless
// the cap straddles the rim.
// Ignored: the osculating circle's departure from the rim's image across the cap, the weight's
// cubic terms, N's horizon cutting the cone (grazing receivers).
// Twin: srefl::ref::circle_irradiance_sized (host/reference/sized_light.hpp).
// Along one line across the patch (tests/unit/test_sized_light_closed.cpp,
// SizedLightClosed.DiscErrorTable: rel-L1 against circle_irradiance_sized_cone / max |error| over
// the peak; the twin in double, the cone quadrature to ~1e-9; a line along the light's offset,
// where the error is smallest, so these understate the whole map's):
//   rho/|L - P|               1e-3            1e-2            0.03            0.1             0.3
//   horizontal, light below   1.0e-15/3.0e-12 5.5e-12/3.7e-10 4.2e-10/1.0e-08 5.1e-08/4.0e-07 3.9e-06/1.2e-05
//   horizontal, light offset  4.6e-15/1.4e-11 1.2e-11/4.8e-10 2.0e-09/3.6e-08 6.0e-07/3.6e-06 1.6e-04/3.7e-04
//   tilted 17 deg             1.7e-15/3.9e-12 2.4e-11/1.6e-08 1.1e-09/4.0e-08 1.3e-07/1.6e-06 1.1e-05/5.3e-05
//   tilted 30 deg             4.3e-13/6.7e-10 4.3e-10/6.7e-08 1.1e-08/6.2e-07 3.9e-07/6.9e-06 9.5e-06/5.8e-05
// Over whole maps (HeaderErrors_GL, rel-L1 at rho/|L - P| 0.01, 0.03, 0.1, 0.3): below 7.5e-11,
// 1.6e-8, 2.3e-6, 2.0e-4; offset 2.0e-8, 5.7e-7, 2.3e-5, 7.7e-4; tilted 30 deg 7.9e-9, 2.9e-7,
// 1.3e-5, 4.6e-4: it grows as about (rho/|L - P|)^3 (the dropped terms are third order in beta,
// in a penumbra O(beta) wide). Float32 adds at most 3.9e-7 at every size.
// Error: float32 <= 5.0e-7 rel-L1 (64^2 floor maps over the lit patch and a tenth around, a
//   horizontal disc with the light below and offset, one tilted 30 deg, |L - P| ~ 1, rho/|L - P|
//   0.01 to 0.3); model <= 8.1e-4 rel-L1 (against the cone quadrature, 32^2 maps, the same scenes
//   and rho/|L - P| 0.01 to 0.3, worst at 0.3 offset);
//   measured by HeaderErrors_GL.circle_irradiance_sized
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CIRCLE_IRRADIANCE_SIZED
#define SREFL_CIRCLE_IRRADIANCE_SIZED
#include "lib/cone_trace_ellipse.glsl"
#include "lib/disc_overlap_fraction.glsl"
#include "lib/disc_rim_fraction.glsl"
#include "lib/disc_rim_gnomonic.glsl"
#include "lib/mirror_virtual_light.glsl"
float srefl_circle_irradiance_sized(vec3 F, vec3 N, vec3 L, float I, float rho, vec3 P, vec3 n, float r, float R) {
    float a = dot(L - P, n);
    float b = dot(F - P, n);
    vec3 Lv = srefl_mirror_virtual_light(L, P, n);
    vec3 v = Lv - F;
    float d2 = dot(v, v);
    float c = dot(N, v);
    if (a * b <= 0.0 || L.y <= 0.0 || c <= 0.0) return 0.0;
    float s = b / (a + b);
    vec3 q = (F - P) + s * v;  // Q0 - P, in the plane
    if (q.y + P.y < 0.0) return 0.0;
    float E = R * I * c / (d2 * sqrt(d2));
    if (!(rho > 0.0)) return dot(q, q) <= r * r ? E : 0.0;
    mat3 e = srefl_cone_trace_ellipse(F, Lv, rho, P, n);
    vec3 m = P - e[0];
    float dc = length(m);
    float A = length(e[1]);
    if (dc + A <= r) return E;
    if (dc - A >= r) return 0.0;
    float dv = sqrt(d2);
    vec3 w = v / dv;
    float tau = rho * inversesqrt((dv - rho) * (dv + rho));  // tan(beta): the cone in the chart
    vec3 u = dc > 0.0 ? m / dc : normalize(e[2]);
    mat3 g = srefl_disc_rim_gnomonic(F, w, P, n, r, u);
    vec3 xi = g[0], nu = g[1];
    // A rim point behind the chart, or a light far larger than the disc (the disc inside the trace's
    // inscribed circle, or the cap wider than 1.75 osculating radii): the lens of the trace's
    // support circle, in the mirror's plane.
    if (!(g[2].y > 0.0) || dc + r <= length(e[2]) || g[2].x * tau > 1.75)
        return E * srefl_disc_overlap_fraction(dc, length(vec2(dot(u, e[1]), dot(u, e[2]))), r);
    // The origin's distance t inside the rim's tangent and l along it; the osculating circle's
    // center xi + nu rc, its distance from the origin rc - t_eff without cancellation.
    float t = -dot(nu, xi);
    float l = length(xi + t * nu);
    float rc = g[2].x > 1e-6 / tau ? 1.0 / g[2].x : 1e6 * tau;  // past 1e6 tau: straight
    float base = max(rc - t, 0.5 * rc);
    float xx = l * l / (base * base);
    float t_eff = t - base * xx / (sqrt(1.0 + xx) + 1.0);
    vec3 z = normalize(nu + xi / rc);
    float slope = clamp(dot(N, z) / dot(N, w), -1.0 / tau, 1.0 / tau);
    float curv = min(2.0, 0.5 / (tau * tau));
    return E * srefl_disc_rim_fraction(t_eff, tau, rc, slope, curv);
}
#endif
