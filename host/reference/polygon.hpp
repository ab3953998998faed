// Double-precision reference for the flat convex mirror polygon (docs/physics.md "Polygon").
// Every function here has a GLSL twin of the same name in glsl/lib/ (srefl_<name>), with the
// same parameters in the same order. A polygon is passed as its vertices V[0..count) (3 to 16, in
// order, either winding), a point P of its plane (the centroid, say) and its unit normal n
// (either orientation). Pass positions relative to an origin near P where large coordinates
// would cancel (y must stay the height over the floor).
#pragma once
#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace srefl::ref {

constexpr int kPolygonMaxVertices = 16;
using PolygonVertices = std::array<glm::dvec3, kPolygonMaxVertices>;

// The fixed-size form of a scene polygon's vertices (Object::vertices, at most 16), the rest zero.
PolygonVertices polygon_vertices(const std::vector<glm::dvec3>& vertices);

// The winding of V[0..count) about n, +1 or -1: orientation * cross(n, V[i+1] - V[i]) points into
// the polygon for every edge (the sign of its area vector along n).
double polygon_orientation(glm::dvec3 P, glm::dvec3 n, const PolygonVertices& V, int count);

// The exact, inverse aperture test (the disc's, docs/physics.md "Two ways", 2.): F and L on the
// same side of the plane, and the segment F -> L' crosses the plane at Q inside the polygon: every
// edge function dot((V[i+1] - V[i]) x (Q - V[i]), n) of one sign (either winding). Q is found as
// in disc_coverage, s = b/(a + b) with a = (L - P).n, b = (F - P).n: a sum, never a difference, so
// it stays accurate as the light nears the plane. Returns 1 (lit) or 0.
double polygon_coverage(glm::dvec3 F, glm::dvec3 L, glm::dvec3 P, glm::dvec3 n, const PolygonVertices& V, int count);

// E at the receiver (F, unit normal N) of the polygon, exact: R I max(N.(L' - F), 0)/|L' - F|^3
// where polygon_coverage, else 0 (docs/physics.md, "Any receiver").
double polygon_irradiance_exact_at(glm::dvec3 F, glm::dvec3 N, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                                   const PolygonVertices& V, int count, double R);

// E(F) of the polygon on the floor, exact: R I cos(theta)/|F - L'|^2 where polygon_coverage, else 0.
// polygon_irradiance_exact_at with N = (0, 1, 0).
double polygon_irradiance_exact(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                                const PolygonVertices& V, int count, double R);

// The paper's characteristic points for a polygon: the floor images of its vertices from L',
// V_i' = L' + (V_i - L') L'.y/(L'.y - V_i.y). bounded (count = the polygon's, the patch is their
// convex polygon, exactly the lit region) iff the light is above the floor and off the plane and
// every vertex is at or above the floor and below L'; otherwise some reflected ray never comes
// down (or leaves from under the floor): bounded = false, count = 0, and the paper's form cannot
// hold the patch (the exact test can).
struct PolygonPatch {
    bool bounded = false;
    int count = 0;
    PolygonVertices points{};  // floor points, y = 0
    glm::dvec3 virtual_light{};
};
PolygonPatch polygon_patch_paper(glm::dvec3 L, glm::dvec3 P, glm::dvec3 n, const PolygonVertices& V, int count);

// E(F) from the characteristic points (the paper's forward form, computed once per light x
// polygon): corners = polygon_patch_paper(...).points, count its count (0: none), Lv the virtual
// light, RI = R I. Point-in-convex-polygon on the floor (2-D edge functions in x, z, either
// winding), then R I cos(theta)/|F - L'|^2. ("corners", not "patch": a reserved word in GLSL.)
double polygon_irradiance_patch(glm::dvec3 F, const PolygonVertices& corners, int count, glm::dvec3 Lv, double RI);

// E(F) by the paper's construction: polygon_irradiance_patch of polygon_patch_paper where the
// patch is bounded; where it is not, the paper's form has no patch and the exact form is used.
double polygon_irradiance_paper(glm::dvec3 F, glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n,
                                const PolygonVertices& V, int count, double R);

}  // namespace srefl::ref
