// The per-edge clipping of a cone's trace by a flat convex polygon, written once for
// polygon_irradiance_sized, polygon_irradiance_filtered and polygon_light_visibility (docs/physics.md,
// "Lights with a size", "Polygon"). Twins of glsl/lib/polygon_edge_cover.glsl (srefl_<name>), same
// parameters in the same order (the GLSL's out parameters are the returned struct's fields).
#pragma once
#include "reference/cone_trace_ellipse.hpp"
#include "reference/polygon.hpp"

#include <glm/vec3.hpp>

namespace srefl::ref {

// The trace on the plane (P, n) of the cone from F to the ball (S, rho) beyond the plane, relative
// to P (cone_trace_ellipse). A cone that reaches the plane's direction (rho within 1e-6 of
// |n.(S - F)|) has no bounded trace: the ball as a point there.
ConeTraceEllipse polygon_cone_trace(glm::dvec3 F, glm::dvec3 S, double rho, glm::dvec3 P, glm::dvec3 n);

// Whether the receiver (F, N) can see the light's mirror image L' through the plane (P, n): L and F
// on its one side, L over the floor, L' in front of N, Q0 = F + s v (s = b/(a + b)) over the floor;
// v = L' - F, a = n.(L - P), b = n.(F - P), e the trace to the image ball (L', rho).
struct PolygonMirrorLit {
    bool lit = false;
    glm::dvec3 v{0.0};
    double a = 0.0, b = 0.0;
    ConeTraceEllipse e{};
};
PolygonMirrorLit polygon_mirror_lit(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double rho, glm::dvec3 P,
                                    glm::dvec3 n);

// The trace e, blurred in quadrature by a uniform parallelogram of half-sides qx, qy on the plane
// (0, 0: none), against each edge of the polygon V[0..count) (either winding): u the edge's inward
// unit normal, t the trace's center's distance inside it, h = sqrt((u.major)^2 + (u.minor)^2 +
// ((u.qx)^2 + (u.qy)^2)/3) the blur's support towards u. outside where an edge has t <= -h (h = 0:
// a step; no more edges are looked at); else lost = the sum of 1 - halfplane_disc_fraction(t, h),
// straddling = the edges with |t| < h, lone_t, lone_h, lone_u the last of them.
struct PolygonEdgeCover {
    bool outside = false;
    double lost = 0.0;
    int straddling = 0;
    double lone_t = 0.0, lone_h = 0.0;
    glm::dvec3 lone_u{0.0};
};
PolygonEdgeCover polygon_edge_cover(const ConeTraceEllipse& e, glm::dvec3 qx, glm::dvec3 qy, glm::dvec3 P,
                                    glm::dvec3 n, const PolygonVertices& V, int count);

// The share of the trace e inside the polygon under a weight linear about its center,
// 1 + g.(X - X_c), from polygon_edge_cover's c (not outside): 1 without a straddling edge; one:
// its half-plane's share, the moment (2/3)(1 - x^2)^(3/2)/pi along the edge's normal in the unit
// disc's frame ((u.major, u.minor)/h, x = t/h) pulled by (g.major, g.minor); two or more: the
// affine map X_c + major z1 + minor z2 -> z takes the ellipse to the unit disc (lines stay lines,
// the outline convex, areas keep their ratio) and disc_polygon_overlap gives the share f and the
// moment m exactly, f + (g.major, g.minor).m. Not clamped.
double polygon_trace_share(const ConeTraceEllipse& e, glm::dvec3 g, const PolygonEdgeCover& c, glm::dvec3 P,
                           const PolygonVertices& V, int count);

}  // namespace srefl::ref
