// What the float32 floor pass must not lose to rounding (issue 5; polygons and cylinders, issue
// 12): which side of a disc's or a polygon's plane each light is on, and that each light is outside
// each sphere and each cylinder. Where the light is within
// rounding of a disc's plane (h/d ~ 1e-7) or of a sphere's surface (D - r ~ 1e-7 r), float(L) and
// float(P) (or float(r)) can tie or cross, and the shader then shows no reflection at all where
// the reference shows a full patch. These return the float32 values to upload, moved by a few
// ULP (the size of the rounding itself) where that happens, so the map degrades to the rounding
// error instead of vanishing (docs/stability.md: rel-L1 1.0 -> ~1e-7). Positions relative to the
// pass's origin. Nothing here refuses a scene: a scene valid in double (the loader's checks, exit 2
// otherwise) is drawn, exit 0; the guards only choose the float values it is drawn with.
#pragma once
#include "scene.hpp"

#include <glm/vec3.hpp>
#include <vector>

namespace srefl {

// The disc's float center: float(P), moved along n away from any light whose float side (the
// sign of (L - P).n as the shader computes it, with a margin of 2 ULP of |L - P|) differs from
// its double side. Lights in the plane (a = 0) are left there: they light nothing either way.
glm::vec3 float_disc_center(glm::dvec3 P, glm::dvec3 n, const std::vector<glm::dvec3>& lights);

// The sphere's float radius: float(r), shrunk where needed so that every light's float distance
// to the float center exceeds it by a few ULP (the scene loader guarantees D > r in double).
float float_sphere_radius(glm::dvec3 C, double r, const std::vector<glm::dvec3>& lights);

// A polygon's float plane point and vertices: float(P) moved along n as float_disc_center moves a
// disc's center (the shader's side test is (L - P).n with P the centroid), and every vertex moved
// by the same float offset, so the outline stays in the plane the side test uses.
struct FloatPolygon {
    glm::vec3 center;
    std::vector<glm::vec3> vertices;
};
FloatPolygon float_polygon(glm::dvec3 P, glm::dvec3 n, const std::vector<glm::dvec3>& vertices,
                           const std::vector<glm::dvec3>& lights);

// Whether float32 holds the polygon's outline: the float vertices, relative to the float center as
// the shader takes them, turn strictly one way about n at every vertex. A plate far smaller than
// the rounding of its position (1e-9 wide at 1 from the pass's origin) rounds to one point or a
// segment; every edge test of the shader is then 0 and every point counts as inside it, a mirror
// without end. Such a polygon is packed with a zero normal, so every side test fails and it draws
// nothing (no reflection, no shadow, no occlusion): its patch is below float32's resolution there.
bool float_outline_holds(glm::vec3 center, const std::vector<glm::vec3>& vertices, glm::dvec3 n);

// The cylinder's float radius: float(r), shrunk where needed so that every light the double
// scene has outside the side surface's circle (distance from the axis > r) keeps a float distance
// from the float axis a few ULP over it, as the shader's in-plane solver computes that distance.
// Lights within r of the axis (beyond the caps) are left: they reflect nothing either way.
float float_cylinder_radius(glm::dvec3 C, glm::dvec3 axis, double r, const std::vector<glm::dvec3>& lights);

// Whether the exact method must take the polygons from their characteristic points (the vertices'
// floor images from L', computed in double on the host: glsl/floor/polygon_patches.glsl) instead of
// the per-fragment inverse test, because float32 cannot hold the latter at this map: positions
// relative to the map's center `origin` round by ~eps |X - origin|, and the inverse test's patch
// moves by that much times the plate's magnification, so past kPolygonPatchRounding of the plate's
// size (8 eps max(|L - o|, |P - o|, half the extent's diagonal) > 1e-4 r) the patch route is taken.
// For a flat mirror the two routes light the same set in exact arithmetic (docs/physics.md
// "Polygon"); where a pair's patch is unbounded the shader falls back to the inverse test. The
// light far to the side (docs/stability.md, polygon_grazing_1e4): rel-L1 5.2e-3 -> ~1e-7.
constexpr double kPolygonPatchRounding = 1e-4;
bool polygons_need_host_patches(const std::vector<Light>& lights, const std::vector<Object>& polygons,
                                glm::dvec3 origin, double extent_half_diagonal);

}  // namespace srefl
