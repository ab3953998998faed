// Objects that block each other (docs/physics.md "Occlusion"): in the exact method a term's path
// L -> S -> F (light, reflection point on mirror j, floor point) is dropped where the segment L-S
// or S-F meets another object. One segment test a kind of blocker, in double precision; the
// reflection point S of each kind of mirror; and the term's test over the scene. Twins of
// glsl/lib/segment_meets_*.glsl (same names, srefl_ prefixed, same parameters).
#pragma once
#include "reference/polygon.hpp"
#include "scene.hpp"

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace srefl::ref {

// Whether the segment a-b enters the sphere (C, r): its closest approach to C, within the
// segment, is under r. Touching (distance exactly r) does not block.
bool segment_meets_sphere(glm::dvec3 a, glm::dvec3 b, glm::dvec3 C, double r);

// Whether the segment a-b crosses the disc (P, unit n, r): a and b strictly on opposite sides
// of its plane, the crossing strictly inside the rim.
bool segment_meets_disc(glm::dvec3 a, glm::dvec3 b, glm::dvec3 P, glm::dvec3 n, double r);

// Whether the segment a-b crosses the convex polygon (its plane through P with the unit normal n,
// either side; its count vertices V in order, either winding): opposite sides strictly, the
// crossing inside the outline (on an edge counts as inside, as the tracer's and the coverage test's).
bool segment_meets_polygon(glm::dvec3 a, glm::dvec3 b, glm::dvec3 P, glm::dvec3 n, const PolygonVertices& V, int count);

// Whether the segment a-b meets the cylinder's side surface (axis through C, unit axis, radius
// r) within its height h: a root t in [0, 1] of |(a + t (b - a) - C)_perp| = r whose axial
// coordinate is within h/2. A segment wholly inside the side surface, or through both caps
// only, does not meet it (the caps are open: a cylinder is its side surface).
bool segment_meets_cylinder(glm::dvec3 a, glm::dvec3 b, glm::dvec3 C, glm::dvec3 axis, double r, double h);

// The kind's test for object o.
bool segment_meets_object(glm::dvec3 a, glm::dvec3 b, const Object& o);

// The reflection point S on mirror o of the light at L seen from floor point F. A flat mirror
// (disc, polygon): where F -> L' (L' the mirror image of L in its plane) crosses the plane, found
// whether or not it lies inside the outline (the caller asks only where the term is lit). A
// sphere: sphere_reflection_point; a cylinder: cylinder_reflection_point (the solvers the
// irradiance uses). found is false where the solver has no reflection point.
struct ReflectionPoint {
    bool found;
    glm::dvec3 S;
};

// A flat mirror's S: where the segment F -> L' (L' = mirror_virtual_light(L, P, n)) crosses the
// plane through P with the unit normal n (either side). found is false where F and L' are not
// strictly on opposite sides. Twin of glsl/lib/mirror_reflection_point.glsl.
ReflectionPoint mirror_reflection_point(glm::dvec3 F, glm::dvec3 L, glm::dvec3 P, glm::dvec3 n);
ReflectionPoint object_reflection_point(glm::dvec3 F, glm::dvec3 L, const Object& o);

// Whether the term of light L and mirror scene.objects[mirror] at floor point F is blocked:
// some other object meets L-S or S-F. The floor and the lights block nothing; a mirror does not
// block its own term. Where S is not found the term is not blocked. A light with a size is
// tested from its center (the caller passes its position).
bool term_blocked(const Scene& scene, size_t mirror, glm::dvec3 L, glm::dvec3 F);
// The same for one given path L -> S -> F of that mirror (a concave face has several).
bool path_blocked(const Scene& scene, size_t mirror, glm::dvec3 L, glm::dvec3 S, glm::dvec3 F);

// The legs L-S and S-F are tested short of S by this share of their length, so that a blocker
// meeting the path only at S (the mirror listed twice, an object touching the mirror there) does
// not block by rounding (glsl/lib/path_legs.glsl's SREFL_OCCLUSION_END_TRIM).
constexpr double kOcclusionEndTrim = 1e-4;

// The legs L-Sa and Sb-F of the reflected path L -> S -> F, S given as the GLSL reflection points
// return it, (S, 1) (w = 0: none), each stopped short of S by kOcclusionEndTrim of its length.
struct PathLegs {
    glm::dvec3 Sa, Sb;
};
PathLegs path_legs(glm::dvec3 L, glm::dvec4 S, glm::dvec3 F);

// Whether a blocker of each kind meets one of the legs (its segment_meets_ test); S.w = 0, no
// reflection point, is not blocked. Twins of glsl/lib/path_blocked_by_*.glsl.
bool path_blocked_by_sphere(glm::dvec3 L, glm::dvec4 S, glm::dvec3 F, glm::dvec3 C, double r);
bool path_blocked_by_disc(glm::dvec3 L, glm::dvec4 S, glm::dvec3 F, glm::dvec3 P, glm::dvec3 n, double r);
bool path_blocked_by_polygon(glm::dvec3 L, glm::dvec4 S, glm::dvec3 F, glm::dvec3 P, glm::dvec3 n,
                             const PolygonVertices& V, int count);
bool path_blocked_by_cylinder(glm::dvec3 L, glm::dvec4 S, glm::dvec3 F, glm::dvec3 C, glm::dvec3 axis, double r,
                              double h);

}  // namespace srefl::ref
