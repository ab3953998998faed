// srefl_polygon_light_visibility: the fraction of a light sphere seen from F that a blocking
// flat convex polygon leaves visible (a soft shadow of the direct light; docs/physics.md
// "Occlusion" and "Lights with a size").
//   F          the receiver point
//   L, rho     the light's center and radius (> 0)
//   P, n       a point of the polygon's plane (its centroid) and the plane's unit normal
//   V, count   the vertices (xyz) in order, either winding, 3 to 16
// The cone's trace about Q0 (as srefl_disc_light_visibility) is covered by the polygon as in
// srefl_polygon_irradiance_sized: per edge the support circle loses the part beyond the edge's
// line (srefl_halfplane_disc_fraction), losses summed, coverage 1 - that clamped at 0; returns 1 -
// coverage. Near a corner the losses overlap (counted twice): the shadow's corner is too light
// there. 1 where F and L are on the same side of the plane. Error: tests/unit/test_light_visibility.cpp,
// LightVisibility.PolygonErrorTable. Twin: srefl::ref::polygon_light_visibility.
// Measured (LightVisibility.PolygonErrorTable, a square of side 0.6 halfway, along a line through
// an edge's middle): rho/|L - F| 1e-2: 2.9e-5/6.0e-4, 3e-2: 2.1e-4/1.9e-3, 0.1: 1.1e-3/7.1e-3.
// Error: float32 <= 5.1e-6 abs (of the fraction, 64^2 maps over the shadow, the light 2 over the
//   floor, rho/|L - F| 0.01 to 0.3, a square of side 0.6 and a tilted triangle halfway); model <=
//   2.4e-1 abs (of the fraction against a quadrature over the light's directions, 20^2 maps and a
//   line of 61 points across each through the blocker's foot, the same cases, worst at 0.3);
//   measured by HeaderErrors_GL.polygon_light_visibility
// Positions: relative to (ox, 0, oz), a point on the floor near the fragment; y = height over the floor.
#ifndef SREFL_POLYGON_LIGHT_VISIBILITY
#define SREFL_POLYGON_LIGHT_VISIBILITY
#include "lib/halfplane_disc_fraction.glsl"
#include "lib/polygon_orientation.glsl"
float srefl_polygon_light_visibility(vec3 F, vec3 L, float rho, vec3 P, vec3 n, vec4 V[16], int count) {
    float a = dot(L - P, n), b = dot(F - P, n);
    if (a * b >= 0.0) return 1.0;
    vec3 v = L - F;
    float d2 = dot(v, v);
    float s = b / (b - a);
    vec3 q = (F - P) + s * v;
    float vn = dot(v, n);
    vec3 vt = v - vn * n;
    float k = s * rho * inversesqrt(max(1e-30, 1.0 - rho * rho / d2));
    float orientation = srefl_polygon_orientation(P, n, V, count);
    float lost = 0.0;
    for (int i = 0; i < 16; ++i) {
        if (i >= count) break;
        int j = i + 1 == count ? 0 : i + 1;
        vec3 m = orientation * cross(n, V[j].xyz - V[i].xyz);  // inward, |edge| long
        float inv_len = inversesqrt(dot(m, m));
        float t = dot(m, q - (V[i].xyz - P)) * inv_len;
        float mvt = dot(m, vt) * inv_len;
        float h = k * sqrt(1.0 + mvt * mvt / (vn * vn));
        lost += 1.0 - srefl_halfplane_disc_fraction(t, h);
    }
    return 1.0 - max(0.0, 1.0 - lost);
}
#endif
