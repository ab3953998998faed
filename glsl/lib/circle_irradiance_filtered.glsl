// srefl_circle_irradiance_filtered: a pixel's E at a floor point from a mirror disc, the disc's
// edge filtered over the pixel's footprint (docs/physics.md, "Filtered edges"): what the
// real-time pass (one evaluation a pixel) draws instead of a staircase.
//   F       the pixel's center on the receiver, N the receiver's unit normal (the floor: (0, 1, 0))
//   Fx, Fy  the pixel's footprint on the floor (srefl_mirror_footprint_width)
//   L       the light's center, I its intensity [W/sr], rho its radius (0: a point)
//   P       the disc's center, n its unit normal, r its radius, R its reflectance in [0, 1]
// Returns [W/m^2] the point formula at L' times srefl_circle_irradiance_sized's weighted fraction
// with the pixel's blur added: in the cone's gnomonic chart (srefl_disc_rim_gnomonic) the light's
// cap (radius tan(beta); 0 for a point) and the pixel's footprint carried into the chart across
// the rim (srefl_mirror_footprint_width towards (nu + t w)/k: a step dX of the mirror's plane moves
// the chart by (dX.(nu + t w))/k along nu) add in quadrature, h^2 = tan^2(beta) + p_n^2; the
// light's weight is diluted by the blur (its slope times tan^2(beta)/h^2, keeping the mean shift;
// its radial term times the square of that share). Anisotropy (grazing views): the blur along the
// rim, h_t^2 = tan^2(beta) + p_t^2, meets a rim that bends away by x^2/(2 rc): to first order the
// disc is then (h_t^2 - h^2)/(8 rc) further off. A point light gets an edge one pixel wide holding
// the covered fraction, a large light its penumbra widened by the pixel. Fast paths: the trace's
// semi-major axis plus the pixel's widths in quadrature from the trace's center. A point light
// or a trace narrower than the pixel across the rim (the pixel dominates: a light 1e-4 off the mirror's plane costs the chart float32's digits), a disc
// wholly in the trace's inscribed circle, a rim point behind the chart: the lens of the trace's
// support circle in the mirror's plane with the pixel in quadrature, the rim taken as straight
// under h = r/50 (srefl_halfplane_disc_fraction; the rim's bulge is off by under h/(3 pi r)).
// Interior pixels are the point formula unchanged. No loops; trigonometry only where the disc
// straddles the rim.
// Measured against the floor map's pixel means (32 x 32 refined edges), tests/gl/test_filtered_edge.cpp.
// Twin: srefl::ref::circle_irradiance_filtered (host/reference/filtered_edge.hpp).
// Error: float32 <= 4.6e-7 rel-L1 (64^2 floor maps over the lit patch and a tenth around, a
//   horizontal disc with the light below and offset, one tilted 30 deg, |L - P| ~ 1, rho/|L - P| 0
//   to 0.3, the map's own pixel); model <= 2.5e-3 rel-L1 (against the pixel's mean of the exact
//   point formula (32^2 sub-samples), 32^2 maps, point lights, a horizontal disc with the light
//   below and offset, one tilted 30 deg, |L - P| ~ 1);
//   measured by HeaderErrors_GL.circle_irradiance_filtered
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_CIRCLE_IRRADIANCE_FILTERED
#define SREFL_CIRCLE_IRRADIANCE_FILTERED
#include "lib/cone_trace_ellipse.glsl"
#include "lib/disc_overlap_fraction.glsl"
#include "lib/disc_rim_fraction.glsl"
#include "lib/disc_rim_gnomonic.glsl"
#include "lib/halfplane_disc_fraction.glsl"
#include "lib/mirror_footprint_width.glsl"
#include "lib/mirror_virtual_light.glsl"
float srefl_circle_irradiance_filtered(vec3 F, vec3 N, vec3 Fx, vec3 Fy, vec3 L, float I, float rho, vec3 P, vec3 n,
                                       float r, float R) {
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
    mat3 e = srefl_cone_trace_ellipse(F, Lv, max(rho, 0.0), P, n);
    vec3 m = P - e[0];
    float dc = length(m);
    float A = length(e[1]);
    float B = length(e[2]);
    // Across the rim: towards P; at P any in-plane direction gives the same overlap.
    vec3 u = dc > 0.0 ? m / dc
           : B > 0.0  ? e[2] / B
                      : normalize(cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0)));
    vec3 tr = cross(n, u);  // along the rim
    float wu = srefl_mirror_footprint_width(Fx, Fy, v, n, a, b, u);
    float wt = srefl_mirror_footprint_width(Fx, Fy, v, n, a, b, tr);
    float reach = A + length(vec2(wu, wt));
    if (dc + reach <= r) return E;
    if (dc - reach >= r) return 0.0;
    float dv = sqrt(d2);
    vec3 w = v / dv;
    float tau = rho > 0.0 ? rho * inversesqrt((dv - rho) * (dv + rho)) : 0.0;
    // A point light or a trace narrower than the pixel (the pixel alone; a light near the mirror's plane would cost the chart its
    // digits), a rim point behind the chart, or a light far larger than the disc: the lens in the
    // mirror's plane, the rim's bend over the blur; under h = r/50 the rim as straight.
    float ue1 = dot(u, e[1]), ue2 = dot(u, e[2]);
    bool light = tau > 0.0 && ue1 * ue1 + ue2 * ue2 >= wu * wu;  // the light's trace outweighs the pixel
    mat3 g = light ? srefl_disc_rim_gnomonic(F, w, P, n, r, u) : mat3(0.0);
    if (!light || !(g[2].y > 0.0) || (B > 0.0 && dc + r <= B) || g[2].x * tau > 1.75) {
        float te1 = dot(tr, e[1]), te2 = dot(tr, e[2]);
        float h2 = ue1 * ue1 + ue2 * ue2 + wu * wu;
        float ht2 = te1 * te1 + te2 * te2 + wt * wt;
        float h = sqrt(h2);
        float fraction = h > 0.02 * r ? srefl_disc_overlap_fraction(dc + (ht2 - h2) / (8.0 * r), h, r)
                       : h > 0.0      ? srefl_halfplane_disc_fraction(r - dc - ht2 / (8.0 * r), h)
                                      : (dc <= r ? 1.0 : 0.0);
        return E * fraction;
    }
    vec3 xi = g[0], nu = g[1];
    float t = -dot(nu, xi);
    vec3 T = cross(w, nu);
    float l = dot(T, xi);
    float pn = srefl_mirror_footprint_width(Fx, Fy, v, n, a, b, (nu + t * w) / g[2].y);
    float pt = srefl_mirror_footprint_width(Fx, Fy, v, n, a, b, (T - l * w) / g[2].y);
    float h2 = tau * tau + pn * pn;
    float ht2 = tau * tau + pt * pt;
    float h = sqrt(h2);
    if (!(h > 0.0)) return t >= 0.0 ? E : 0.0;
    float rc = g[2].x > 1e-6 / h ? 1.0 / g[2].x : 1e6 * h;
    float base = max(rc - t, 0.5 * rc);
    float xx = l * l / (base * base);
    float t_eff = t - base * xx / (sqrt(1.0 + xx) + 1.0);
    vec3 z = normalize(nu + xi / rc);
    float share = tau * tau / h2;
    float slope = tau > 0.0 ? share * clamp(dot(N, z) / dot(N, w), -1.0 / tau, 1.0 / tau) : 0.0;
    float curv = tau > 0.0 ? share * share * min(2.0, 0.5 / (tau * tau)) : 0.0;
    return E * srefl_disc_rim_fraction(t_eff - (ht2 - h2) / (8.0 * rc), h, rc, slope, curv);
}
#endif
