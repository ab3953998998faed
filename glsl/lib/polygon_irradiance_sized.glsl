// srefl_polygon_irradiance_sized: E at a receiver from a light with a size, reflected by a flat
// convex mirror polygon (docs/physics.md, "Lights with a size", "Polygon" and "Any receiver").
//   F  the receiver point, N its unit normal (the floor: (0, 1, 0))
//   L  the light's center, I its intensity [W/sr], rho its radius (0: a point)
//   P  a point of the polygon's plane (its centroid), n the plane's unit normal (either side)
//   V  the vertices in order (either winding) in V[0..count).xyz, .w unused (as srefl_polygon_coverage)
//   count 3 to 16; R the reflectance in [0, 1]
// Returns [W/m^2] the point formula at L' times the fraction of the cone to the light's mirror
// image that passes the aperture, weighted as the integral weights it. The cone's trace on the
// plane is an ellipse (srefl_cone_trace_ellipse: center X_c off Q0 along the tilt, semi-axes
// major, minor); its support towards an edge's inward normal u is h = sqrt((u.major)^2 +
// (u.minor)^2), t X_c's distance inside the edge. An edge with t <= -h gives 0; none with |t| < h
// gives 1; one gives its half-plane's share (srefl_halfplane_disc_fraction(t, h): an ellipse
// against a line is the disc of radius h), all without trigonometry. Two edges or more (a corner
// within the trace, or a sliver): the affine map X_c + major z1 + minor z2 -> z takes the ellipse
// to the unit disc and the outline to a convex polygon, areas keeping their ratio, and
// srefl_disc_polygon_overlap gives the share and its first moment exactly. The weight per unit
// area of the plane, (N.D)|n.D|/|D|^4 (D = X - F), is taken linear about X_c, w_c (1 + g.(X - X_c)),
// g = N/(N.D) - 4 D/|D|^2: the whole trace weighs w_c times its area (its moment about X_c is 0:
// the point formula), the part inside adds g's pull on the moment.
// Twin: srefl::ref::polygon_irradiance_sized (host/reference/sized_light.hpp). Error against the
// exact cone integral (tests/unit/test_sized_light_closed.cpp, SizedLightClosed.PolygonErrorTable:
// rel-L1 along a line across the patch, and along one from its center out through a vertex's
// image, against polygon_irradiance_sized_cone / max |error| over the peak):
//   rho/|L - P|            1e-3            1e-2            0.03            0.1             0.3
//   square, horizontal     1.2e-11/6.8e-9  1.2e-8/6.8e-7   3.3e-7/6.2e-6   1.2e-5/7.3e-5   3.5e-4/8.6e-4
//   square, at a corner    3.4e-9/4.1e-5   7.2e-8/7.6e-5   7.3e-7/1.9e-4   1.0e-5/9.3e-5   3.5e-4/9.0e-4
//   triangle, tilted       2.0e-11/1.4e-8  2.0e-8/1.4e-6   5.5e-7/1.3e-5   2.1e-5/1.7e-4   5.9e-4/2.2e-3
//   triangle, at a corner  1.3e-11/1.9e-8  1.3e-8/1.9e-6   3.5e-7/1.7e-5   1.5e-5/1.9e-4   6.1e-4/2.0e-3
// (the corner's max at 1e-3 and 1e-2 is the cone quadrature's: where the trace barely reaches
// past a vertex its azimuth samples miss the thin wedge, 0 where a Monte Carlo of the cone finds
// the closed form's share, 8.6e-5 against 8.4e-5.) Before: the per-edge losses summed about Q0
// (a corner's overlap counted twice) 1.1e-3/0.13 at a corner at 1e-2; the trace as its support
// circle about Q0 with a uniform weight 6.4e-4 at 0.1, 5.7e-3 at 0.3. What is left is the weight's
// curvature over the trace, growing as (rho/|L - P|)^3. Over whole floor maps (HeaderErrors_GL,
// rel-L1 at rho/|L - P| 0.03, 0.1, 0.3): square 6.9e-7, 2.3e-5, 9.5e-4; triangle tilted 7.0e-7,
// 2.2e-5, 9.3e-4; hexagon tilted 1.6e-7, 1.4e-5, 1.2e-3 (the aim, 2e-3 to rho/D = 0.3, holds).
// The tables above run along lines and understate the maps' figures.
// Error: float32 <= 4.4e-7 rel-L1 (64^2 floor maps over the lit patch and a tenth around, a
//   square, a tilted triangle and a tilted hexagon, rho/|L - P| 0.01 to 0.3); model <= 1.3e-3 rel-L1
//   (against the cone quadrature, 32^2 maps, the same polygons and rho/|L - P| 0.01 to 0.3, worst at
//   0.3); measured by HeaderErrors_GL.polygon_irradiance_sized
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POLYGON_IRRADIANCE_SIZED
#define SREFL_POLYGON_IRRADIANCE_SIZED
#include "lib/polygon_edge_cover.glsl"
float srefl_polygon_irradiance_sized(vec3 F, vec3 N, vec3 L, float I, float rho, vec3 P, vec3 n, vec4 V[16], int count, float R) {
    vec3 v;
    float a, b;
    mat3 e;  // the cone's trace: its center relative to P, the semi-axes
    if (!srefl_polygon_mirror_lit(F, N, L, rho, P, n, v, a, b, e)) return 0.0;
    float lost, lone_t, lone_h;
    int straddling;
    vec3 lone_u;
    if (!srefl_polygon_edge_cover(e, vec3(0.0), vec3(0.0), P, n, V, count, lost, straddling, lone_t, lone_h, lone_u))
        return 0.0;
    float fraction = 1.0;
    if (straddling > 0) {
        // The weight per unit area of the plane, (N.D) |n.D|/|D|^4 (D = X - F, |n.D| = |b|), taken
        // linear about the center: w_c (1 + g.(X - X_c)), g = N/(N.D) - 4 D/|D|^2; its mean over the
        // trace is w_c, so the fraction is the weighted share inside.
        vec3 D = e[0] - (F - P);
        vec3 g = N / dot(N, D) - (4.0 / dot(D, D)) * D;
        fraction = srefl_polygon_trace_share(e, g, lost, straddling, lone_t, lone_h, lone_u, P, V, count);
        // Under 1e-6 (a trace grazing the outline, float rounding ~1e-7): 0, as the exact integral.
        fraction = fraction < 1e-6 ? 0.0 : min(fraction, 1.0);
    }
    float d2 = dot(v, v);
    return fraction > 0.0 ? R * I * dot(N, v) / (d2 * sqrt(d2)) * fraction : 0.0;
}
#endif
