// Stiff cases of polygons and cylinders in the double reference (the stability list; the
// GPU catalog entries come with the floor pass): finite, non-negative maps, and invariances that
// a loss of digits would break: a translation in x, z by 1e6 leaves the map unchanged; the
// paper's forward patch and the exact inverse test agree with the light 1e-6 under the plane.
#include "reference/floor_map.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cmath>

namespace {

using namespace srefl;
using glm::dvec3;

Object polygon(std::vector<dvec3> v) {
    Object o;
    o.type = ObjectType::polygon;
    o.vertices = v;
    o.center = dvec3(0.0);
    for (const dvec3& p : v) o.center += p / double(v.size());
    dvec3 area(0.0);
    for (size_t i = 0; i < v.size(); ++i) area += glm::cross(v[i] - o.center, v[(i + 1) % v.size()] - o.center);
    o.normal = glm::normalize(area);
    o.radius = 0.0;
    for (const dvec3& p : v) o.radius = std::max(o.radius, glm::length(p - o.center));
    return o;
}

Object cylinder(dvec3 c, dvec3 axis, double r, double h) {
    Object o;
    o.type = ObjectType::cylinder;
    o.center = c, o.axis = glm::normalize(axis), o.normal = o.axis, o.radius = r, o.height = h;
    return o;
}

Scene one(dvec3 L, const Object& o) {
    Scene s;
    s.lights.push_back({L, 1.0});
    s.objects.push_back(o);
    return s;
}

Scene shifted(Scene s, double dx, double dz) {
    const dvec3 d{dx, 0, dz};
    for (Light& l : s.lights) l.position += d;
    for (Object& o : s.objects) {
        o.center += d;
        for (dvec3& v : o.vertices) v += d;
    }
    return s;
}

double rel_l1(const Image& a, const Image& b) {
    double diff = 0.0, sum = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i) diff += std::abs(double(a.pixels[i]) - b.pixels[i]), sum += b.pixels[i];
    EXPECT_GT(sum, 0.0);  // a comparison of two dark maps would prove nothing
    return sum > 0.0 ? diff / sum : 1.0;
}

void expect_sane(const Image& m, bool lit) {
    double sum = 0.0;
    for (float v : m.pixels) {
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GE(v, 0.0f);
        sum += v;
    }
    if (lit) { EXPECT_GT(sum, 0.0); }
}

const FloorGrid kGrid{-4, -4, 4, 4, 32, 32};

struct Case {
    const char* name;
    Scene scene;
    bool lit;
};

std::vector<Case> cases() {
    const double t = 1e-3;  // nearly edge-on: the plate's normal 1e-3 rad from horizontal
    return {
        {"polygon_nearly_edge_on", one({0.3, 1.0, 0.1}, polygon({{-0.5, 2 - t, -0.5}, {0.5, 2 - t, -0.5}, {0.5, 2 + t, 0.5}, {-0.5, 2 + t, 0.5}})), true},
        {"polygon_edge_on_light", one({0.0, 1.0, 2.0}, polygon({{-0.5, 0.5, 0}, {0.5, 0.5, 0}, {0.5, 3.5, 1e-3}, {-0.5, 3.5, 1e-3}})), true},
        {"polygon_light_1e-6_under", one({0.2, 2.0 - 1e-6, 0.1}, polygon({{-0.5, 2, -0.4}, {0.6, 2, -0.5}, {0.4, 2, 0.6}, {-0.5, 2, 0.5}})), true},
        // A sliver 20:1 (its patch must stay wider than floor_map's sub-sample spacing, 1/16 of a
        // pixel here: a thinner one slips between the lattice's points and maps to 0).
        {"polygon_sliver_triangle", one({0.1, 1.0, 0.0}, polygon({{-1, 2, 0}, {1, 2, 0.05}, {1, 2, 0.15}})), true},
        {"cylinder_axis_almost_vertical", one({0.8, 1.0, 0.0}, cylinder({0, 1.5, 0}, {1e-6, 1, 0}, 0.4, 2.0)), true},
        {"cylinder_light_almost_touching", one({0.0, 1.6 - 1e-7, 0.0}, cylinder({0, 2, 0}, {1, 0, 0}, 0.4, 2.0)), true},
        {"cylinder_grazing_light_beside", one({0.4 + 1e-7, 2.0, 0.0}, cylinder({0, 2, 0}, {0, 0, 1}, 0.4, 2.0)), true},
    };
}

TEST(MirrorStability, FiniteAndNonNegative) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        for (Method m : {Method::exact, Method::paper}) expect_sane(ref::floor_map(c.scene, m, kGrid), c.lit);
    }
}

// Offsets to 1e6: the reference works on differences (polygon: relative to its centroid;
// cylinder: to its center), so the map moves unchanged. Bound: edge pixels may flip a few of their
// 32x32 sub-samples (coordinates carry 1e6 * 1e-16 = 1e-10 of rounding), 1e-6 of rel-L1.
TEST(MirrorStability, OffsetsTo1e6LeaveTheMapUnchanged) {
    for (const Case& c : cases()) {
        SCOPED_TRACE(c.name);
        const Image base = ref::floor_map(c.scene, Method::exact, kGrid);
        for (double off : {1e4, 1e6}) {
            const FloorGrid g{kGrid.x0 + off, kGrid.z0 - off, kGrid.x1 + off, kGrid.z1 - off, kGrid.width, kGrid.height};
            const Image moved = ref::floor_map(shifted(c.scene, off, -off), Method::exact, g);
            const double e = rel_l1(moved, base);
            std::printf("    %-32s offset %.0e: rel-L1 %.2e\n", c.name, off, e);
            EXPECT_LT(e, 1e-6);
        }
    }
}

TEST(MirrorStability, PaperPatchMatchesExactWithTheLightJustUnderThePlane) {
    for (double gap : {1e-2, 1e-4, 1e-6}) {
        const Scene s = one({0.2, 2.0 - gap, 0.1}, polygon({{-0.5, 2, -0.4}, {0.6, 2, -0.5}, {0.4, 2, 0.6}, {-0.5, 2, 0.5}}));
        const FloorGrid g{-2e6 * gap - 4, -2e6 * gap - 4, 2e6 * gap + 4, 2e6 * gap + 4, 32, 32};  // the patch grows as 1/gap
        const double e = rel_l1(ref::floor_map(s, Method::paper, g), ref::floor_map(s, Method::exact, g));
        std::printf("    light %.0e under the plane: paper vs exact rel-L1 %.2e\n", gap, e);
        EXPECT_LT(e, 1e-6);
    }
}

}  // namespace
