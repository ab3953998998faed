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
#include "lib/cone_trace_ellipse.glsl"
#include "lib/disc_polygon_overlap.glsl"
#include "lib/halfplane_disc_fraction.glsl"
#include "lib/polygon_orientation.glsl"
#include "lib/mirror_virtual_light.glsl"
#include "lib/constants.glsl"
float srefl_polygon_irradiance_sized(vec3 F, vec3 N, vec3 L, float I, float rho, vec3 P, vec3 n, vec4 V[16], int count, float R) {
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
    // The cone's trace, exactly: an ellipse about a center moved from Q0 along the tilt. A cone
    // that reaches the plane's direction (the light across the plane, F near it) has no bounded
    // trace: the light as a point there.
    float vn = abs(dot(v, n));
    mat3 e = srefl_cone_trace_ellipse(F - P, Lv - P, vn - rho > 1e-6 * vn ? rho : 0.0, vec3(0.0), n);
    vec3 X = e[0], major = e[1], minor = e[2];  // the center relative to P, the semi-axes
    float orientation = srefl_polygon_orientation(P, n, V, count);
    float lost = 0.0, lone_h = 0.0, lone_t = 0.0;
    vec3 lone_u = vec3(0.0);
    int straddling = 0;
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        int j = i + 1 == count ? 0 : i + 1;
        vec3 m = orientation * cross(n, V[j].xyz - V[i].xyz);  // inward, |edge| long
        vec3 u = m * inversesqrt(dot(m, m));
        float t = dot(u, X - (V[i].xyz - P));  // the trace's center's distance inside the edge
        float um = dot(u, major), uv = dot(u, minor);
        float h = sqrt(um * um + uv * uv);  // the trace's support towards the edge
        if (t <= -h) return 0.0;            // h = 0: a step
        if (abs(t) < h) {
            ++straddling;
            lone_h = h;
            lone_t = t;
            lone_u = u;
        }
        lost += 1.0 - srefl_halfplane_disc_fraction(t, h);
    }
    float fraction = 1.0;
    if (straddling > 0) {
        // The weight per unit area of the plane, (N.D) |n.D|/|D|^4 (D = X - F, |n.D| = |b|), taken
        // linear about the center: w_c (1 + g.(X - X_c)), g = N/(N.D) - 4 D/|D|^2; its mean over the
        // trace is w_c, so the fraction is the share f plus g's pull on the first moment, in the
        // unit disc's frame (X - X_c = major z1 + minor z2) f + (g.major, g.minor).m.
        vec3 D = X - (F - P);
        vec3 g = N / dot(N, D) - (4.0 / dot(D, D)) * D;
        vec2 gz = vec2(dot(g, major), dot(g, minor));
        if (straddling == 1) {
            // One edge: its half-plane (trig-free), the moment (2/3)(1 - x^2)^(3/2)/pi along the
            // edge's normal in the disc's frame, (u.major, u.minor)/h, x = t/h.
            float x = lone_t / lone_h;
            float w2 = max(0.0, (1.0 - x) * (1.0 + x));
            vec2 uz = vec2(dot(lone_u, major), dot(lone_u, minor)) / lone_h;
            fraction = 1.0 - lost + dot(gz, uz) * SREFL_TWO_THIRDS_INV_PI * w2 * sqrt(w2);
        } else {
            // Two edges or more: the trace to the unit disc (lines stay lines, the outline convex).
            float major2 = dot(major, major), minor2 = dot(minor, minor);
            vec2 W[16];
            for (int i = 0; i < 16; ++i) {
                if (i >= count) break;
                vec3 x = (V[i].xyz - P) - X;
                W[i] = vec2(dot(x, major) / major2, dot(x, minor) / minor2);
            }
            vec3 o = srefl_disc_polygon_overlap(W, count);
            fraction = o.x + dot(gz, o.yz);
        }
        // Under 1e-6 (a trace grazing the outline, float rounding ~1e-7): 0, as the exact integral.
        fraction = fraction < 1e-6 ? 0.0 : min(fraction, 1.0);
    }
    return fraction > 0.0 ? R * I * c / (d2 * sqrt(d2)) * fraction : 0.0;
}
#endif
