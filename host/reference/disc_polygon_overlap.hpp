// The overlap of a disc with a convex polygon (docs/physics.md, "Lights with a size", "Polygon"):
// the polygon closed forms' exact corner term. GLSL twin: glsl/lib/disc_polygon_overlap.glsl
// (srefl_disc_polygon_overlap), same parameters in the same order.
#pragma once
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>

namespace srefl::ref {

// The unit disc about the origin against the convex polygon V[0..count) (either winding, 3 <= count
// <= 16, in units of the disc's radius). Returns (f, m): f the fraction of the disc's area inside
// the polygon, m the first moment of the inside part over pi (the integral of x over disc and
// polygon, / pi): under a weight 1 + g.x the inside part holds the share f + g.m of the disc's
// whole weight (pi: the disc's own moment is 0).
// The area is the signed sum over the edges of the disc's overlap with the triangle (origin, V_i,
// V_i+1), counted + where the origin is inside the edge's line: the edge clipped to the disc gives a
// triangle (area d (x1 - x0)/2, d the origin's distance inside the line, x0..x1 the chord's part of
// the edge along it); the parts of the edge outside give sectors, each spanning under pi. A sector's
// half-angle is atan2(s, c) from its unit end vectors a, b: s = |b - a|/2, c = |a + b|/2 >= 0,
// taken as circular_segment(s, c) + s c (no trigonometry; float-stable as a chord's segment). Its
// moment is (1/3)(b_y - a_y, a_x - b_x) (counter-clockwise), a triangle's its area times its
// centroid. d is taken from the edge's nearer end (a corner near the disc keeps its digits
// however far the other vertices lie). Fast paths, exact: an edge with d <= -1 gives 0; no edge with |d| < 1 gives (1, 0);
// one gives the half-plane's share (halfplane_disc_fraction(d, 1), moment (2/3)(1 - d^2)^(3/2)
// along the inward normal).
glm::dvec3 disc_polygon_overlap(const std::array<glm::dvec2, 16>& V, int count);

}  // namespace srefl::ref
