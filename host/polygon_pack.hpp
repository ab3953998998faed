// A flat convex polygon packed as the GLSL library's polygon functions take it (P, n, V[16], count;
// docs/library.md, "Polygons"): header-only, for an app that feeds glsl/lib itself.
//   PolygonPack p = srefl::pack_polygon(vertices, origin, facing);
//   uniforms: p.P, p.n, p.V (16 vec4), p.count
// vertices: 3 to 16 points in order, either winding, in the floor's frame (y the height over the
// floor), in double; origin: the point (ox, 0, oz) the shader's positions are taken relative to,
// subtracted in double before the cast to float (docs/library.md, "Positions"); facing: a
// direction the normal is to point towards (0: Newell's own, the side the vertices wind
// counter-clockwise about).
// P is the centroid, the vertices' mean. Any other point of the plane may stand in for it: every
// polygon function takes P only as a point of the plane (its differences V - P, F - P, L - P; the
// orientation's area vector is the same about any point of the plane), so a result changes only
// by float rounding, which the centroid keeps smallest (the differences no longer than the
// polygon). A point off the plane may not: it moves the plane (tests/unit/test_polygon_pack.cpp).
// n is the unit normal of Newell's area vector (exact for a planar outline, robust for a nearly
// planar one), orientation the winding about n as srefl_polygon_orientation returns it: +1
// counter-clockwise about n (always, unless facing flipped n), -1 clockwise. The scene loader
// (host/scene.cpp) takes its centroid and normal from polygon_plane; it also checks what pack
// does not: planarity, convexity, repeated and collinear vertices.
#pragma once
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <array>
#include <cmath>
#include <vector>

namespace srefl {

// The centroid (the vertices' mean) and Newell's area vector about it (twice the area, along the
// normal the vertices wind counter-clockwise about).
struct PolygonPlane {
    glm::dvec3 centroid{0.0}, area{0.0};
};
inline PolygonPlane polygon_plane(const std::vector<glm::dvec3>& vertices) {
    PolygonPlane p;
    const size_t n = vertices.size();
    if (n == 0) return p;
    for (const glm::dvec3& v : vertices) p.centroid += v / double(n);
    for (size_t i = 0; i < n; ++i) p.area += glm::cross(vertices[i] - p.centroid, vertices[(i + 1) % n] - p.centroid);
    return p;
}

struct PolygonPack {
    bool ok = false;               // false: not 3 to 16 vertices, or no area (one point, one line)
    glm::vec3 P{0.0f};             // the centroid, relative to the origin
    glm::vec3 n{0.0f};             // the plane's unit normal
    float orientation = 0.0f;      // +1: the vertices wind counter-clockwise about n, -1 clockwise
    std::array<glm::vec4, 16> V{};  // the vertices relative to the origin, .w = 0; unused ones 0
    int count = 0;
};

inline PolygonPack pack_polygon(const std::vector<glm::dvec3>& vertices, glm::dvec3 origin = glm::dvec3(0.0),
                                glm::dvec3 facing = glm::dvec3(0.0)) {
    PolygonPack pack;
    if (vertices.size() < 3 || vertices.size() > 16) return pack;
    const PolygonPlane plane = polygon_plane(vertices);
    const double area = glm::length(plane.area);
    if (!(area > 0.0) || !std::isfinite(area)) return pack;
    glm::dvec3 n = plane.area / area;
    pack.orientation = 1.0f;
    if (glm::dot(n, facing) < 0.0) n = -n, pack.orientation = -1.0f;
    pack.ok = true;
    pack.P = glm::vec3(plane.centroid - origin);
    pack.n = glm::vec3(n);
    pack.count = int(vertices.size());
    for (size_t i = 0; i < vertices.size(); ++i) pack.V[i] = glm::vec4(glm::vec3(vertices[i] - origin), 0.0f);
    return pack;
}

}  // namespace srefl
