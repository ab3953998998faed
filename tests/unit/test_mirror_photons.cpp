// Polygons and cylinders: the double-precision floor maps (ref::floor_map, the pixel means the
// GPU is compared with) against the independent photon tracer (exact ray intersections with the
// polygon's plane and outline, the cylinder's outer side surface), at the photon-noise level.
// And the polygon's two forms (the paper's forward patch, the exact inverse test) against each
// other.
#include "reference/floor_map.hpp"
#include "reference/photon_tracer.hpp"
#include "reference/polygon.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using glm::dvec3;
using srefl::FloorGrid;
using srefl::Image;
using srefl::Method;
using srefl::Object;
using srefl::ObjectType;
using srefl::Scene;

// A polygon as scene loading leaves it: centroid, Newell normal, bounding radius.
Object polygon(std::vector<dvec3> v, double R = 1.0) {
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
    o.reflectance = R;
    return o;
}

// A regular n-gon of circumradius r around c in the plane tilted by `tilt` about the x axis,
// turned by `turn` so that no edge lines up with the pixel grid (docs/physics.md "Measuring").
Object regular(int n, dvec3 c, double r, double tilt, double turn) {
    std::vector<dvec3> v;
    for (int k = 0; k < n; ++k) {
        const double t = turn + 2 * M_PI * k / n;
        const double x = r * std::cos(t), z = r * std::sin(t);
        v.push_back(c + dvec3(x, z * std::sin(tilt), z * std::cos(tilt)));
    }
    return polygon(v);
}

Object cylinder(dvec3 c, dvec3 axis, double r, double h, double R = 1.0) {
    Object o;
    o.type = ObjectType::cylinder;
    o.center = c;
    o.axis = glm::normalize(axis);
    o.normal = o.axis;
    o.radius = r;
    o.height = h;
    o.reflectance = R;
    return o;
}

Scene one_object(dvec3 light, const Object& o) {
    Scene sc;
    sc.lights.push_back({light, 1.0});
    sc.objects.push_back(o);
    return sc;
}

// The tracer's cone: the bounding sphere (photon_tracer.hpp).
double cone_omega(dvec3 L, const Object& o) {
    const double r = o.type == ObjectType::cylinder ? std::hypot(o.radius, 0.5 * o.height) : o.radius;
    const double D = glm::length(L - o.center);
    return D > r ? 2.0 * M_PI * (1.0 - std::sqrt(1.0 - r * r / (D * D))) : 4.0 * M_PI;
}

// As tests/unit/test_photon_tracer.cpp: the expected rel-L1 of pure photon noise is
// sqrt(2/pi) sum_i sigma_i / sum_i E_i, sigma_i = sqrt(E_i w / A) (w a photon's power, A a
// pixel's area); it must be small (< 0.6 %) so the bound tests something, and the measured
// rel-L1 must stay within 1.6x of it plus 0.1 % (the reference's 32x32 pixel means err by ~1e-4
// at the edges). The total power agrees within 5 sigma + 0.1 %.
void expect_agreement(const char* what, const Scene& sc, const FloorGrid& g, long long n) {
    const Image photons = srefl::ref::trace_photons(sc, g, n, 4242);
    // The reference: 32x32 midpoint means of the exact floor_irradiance. (floor_map's own pixel
    // rule, a 5x5 trapezoidal lattice away from edges, is compared too: at these coarse pixels
    // (a cylinder's 1 x 1 units) it is off by up to ~0.5 % where the bright fan bends.)
    const Image quick = srefl::ref::floor_map(sc, Method::exact, g);
    Image ref(g.width, g.height);
    const int k = 32;
    double quad_diff = 0.0, quad_sum = 0.0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            double sum = 0.0;
            for (int b = 0; b < k; ++b)
                for (int a = 0; a < k; ++a) {
                    const glm::dvec2 p = g.at(i + (a + 0.5) / k, j + (b + 0.5) / k);
                    sum += srefl::ref::floor_irradiance(sc, Method::exact, {p.x, 0.0, p.y});
                }
            ref.at(i, j) = float(sum / (k * k));
            quad_diff += std::abs(double(quick.at(i, j)) - ref.at(i, j));
            quad_sum += ref.at(i, j);
        }
    EXPECT_LT(quad_diff / quad_sum, 0.01);
    const double area = g.dx() * g.dz();
    const double w = sc.lights[0].intensity * cone_omega(sc.lights[0].position, sc.objects[0]) *
                     sc.objects[0].reflectance / double(n);
    double diff = 0.0, sum = 0.0, sigma_sum = 0.0, total = 0.0;
    for (size_t i = 0; i < ref.pixels.size(); ++i) {
        ASSERT_TRUE(std::isfinite(photons.pixels[i]));
        diff += std::abs(double(photons.pixels[i]) - ref.pixels[i]);
        sum += ref.pixels[i];
        sigma_sum += std::sqrt(ref.pixels[i] * w / area);
        total += photons.pixels[i];
    }
    ASSERT_GT(sum, 0.0);
    const double l1 = diff / sum, expected = std::sqrt(2.0 / M_PI) * sigma_sum / sum;
    const double on_grid = sum * area / w;
    std::printf("    %-34s rel-L1 %.4f %%, expected photon noise %.4f %%, %.3g photons on the grid; floor_map vs 32x32 %.4f %%\n",
                what, 100 * l1, 100 * expected, on_grid, 100 * quad_diff / quad_sum);
    EXPECT_LT(expected, 0.0065);
    EXPECT_LT(l1, 1.6 * expected + 1e-3);
    EXPECT_NEAR(total / sum, 1.0, 5.0 / std::sqrt(on_grid) + 1e-3);
}

FloorGrid grid(double x0, double z0, double x1, double z1, int n = 16) { return {x0, z0, x1, z1, n, n}; }

// Photons: flat mirrors concentrate their light (16x16 pixels); a cylinder spreads it along a
// wide fan and the bounding sphere's cone wastes most photons, so its grids are 8x8.
constexpr long long kFlat = 6'000'000, kCurved = 20'000'000;

TEST(MirrorPhotons, SquareHorizontal) {
    expect_agreement("square, horizontal", one_object({0.2, 1.0, 0.1}, regular(4, {0, 2, 0}, 0.6, 0.0, 0.3)),
                     grid(-3, -3, 3, 3), kFlat);
}
TEST(MirrorPhotons, TriangleHorizontal) {
    expect_agreement("triangle, horizontal", one_object({-0.3, 0.8, 0.2}, regular(3, {0.1, 1.8, 0}, 0.7, 0.0, 0.2)),
                     grid(-3, -3, 3, 3), kFlat);
}
TEST(MirrorPhotons, HexagonHorizontal) {
    expect_agreement("hexagon, horizontal", one_object({0.0, 1.0, 0.0}, regular(6, {0, 2, 0}, 0.5, 0.0, 0.1)),
                     grid(-3, -3, 3, 3), kFlat);
}
TEST(MirrorPhotons, HexagonTilted) {
    expect_agreement("hexagon, tilted 0.5 rad", one_object({0.1, 1.0, 0.0}, regular(6, {0, 2, 0}, 0.5, 0.5, 0.1)),
                     grid(-2, -5, 3, 2), kFlat);
}
TEST(MirrorPhotons, TriangleTilted) {
    expect_agreement("triangle, tilted 0.9 rad", one_object({0.3, 1.2, 0.4}, regular(3, {0, 2, 0}, 0.6, 0.9, 0.4)),
                     grid(-3, -5, 3, 2), kFlat);
}
TEST(MirrorPhotons, CylinderHorizontalLightBelow) {
    expect_agreement("cylinder, horizontal, light below", one_object({0.1, 1.0, 0.05}, cylinder({0, 2, 0}, {1, 0, 0}, 0.4, 2.0)),
                     grid(-4, -4, 4, 4, 8), kCurved);
}
TEST(MirrorPhotons, CylinderVerticalLightBeside) {
    expect_agreement("cylinder, vertical, light beside", one_object({1.0, 1.2, 0.2}, cylinder({0, 1.5, 0}, {0, 1, 0}, 0.4, 2.0)),
                     grid(-4, -4, 4, 4, 8), kCurved);
}
TEST(MirrorPhotons, CylinderObliqueLightBelow) {
    expect_agreement("cylinder, oblique, light below", one_object({0.2, 0.9, -0.1}, cylinder({0, 2, 0}, {1, 0.6, 0.4}, 0.35, 1.6)),
                     grid(-4, -4, 4, 4, 8), kCurved);
}
TEST(MirrorPhotons, CylinderHorizontalLightBeside) {
    expect_agreement("cylinder, horizontal, light beside", one_object({0.2, 1.9, 0.9}, cylinder({0, 2, 0}, {1, 0, 0.3}, 0.4, 2.0)),
                     grid(-4, -5, 4, 3, 8), kCurved);
}

// The paper's forward form (the patch polygon of the vertices' images) and the exact inverse
// test agree wherever the patch is bounded; they may differ only on the patch's edge, where a
// rounding decides (checked: none of 20000 random points falls that close).
TEST(MirrorPolygon, ForwardPatchEqualsInverseTest) {
    std::mt19937_64 g(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    int bounded = 0, lit = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const int n = 3 + trial % 14;
        const Object o = regular(n, {0.3 * u(g), 2 + 0.2 * u(g), 0.3 * u(g)}, 0.3 + 0.2 * u(g), 0.6 * u(g), 3 * u(g));
        const dvec3 L{0.8 * u(g), 1.0 + 0.4 * u(g), 0.8 * u(g)};
        const auto V = srefl::ref::polygon_vertices(o.vertices);
        const auto patch = srefl::ref::polygon_patch_paper(L, o.center, o.normal, V, n);
        if (!patch.bounded) continue;
        ++bounded;
        for (int k = 0; k < 100; ++k) {
            const dvec3 F{4 * u(g), 0.0, 4 * u(g)};
            const double exact = srefl::ref::polygon_irradiance_exact(F, L, 1.0, o.center, o.normal, V, n, 1.0);
            const double paper = srefl::ref::polygon_irradiance_patch(F, patch.points, patch.count, patch.virtual_light, 1.0);
            ASSERT_EQ(exact, paper) << trial << " " << k;
            lit += exact > 0.0;
        }
    }
    EXPECT_GT(bounded, 150);
    EXPECT_GT(lit, 500);  // 831: the comparisons are not all of unlit points
}

// Where a vertex is at or above L' the patch is unbounded: the paper's form has none and the
// paper method falls back to the exact test (which still lights the floor).
TEST(MirrorPolygon, UnboundedPatchFallsBackToExact) {
    // A steep plate: its high vertex above the virtual light.
    const Object o = polygon({{-0.5, 1.5, 0}, {0.5, 1.5, 0}, {0.5, 3.5, 0.3}, {-0.5, 3.5, 0.3}});
    const dvec3 L{0, 1.0, 2.0};
    const auto V = srefl::ref::polygon_vertices(o.vertices);
    const auto patch = srefl::ref::polygon_patch_paper(L, o.center, o.normal, V, 4);
    ASSERT_FALSE(patch.bounded);
    Scene sc = one_object(L, o);
    // Floor points lit through the plate's lower half (Q on it, F where L' -> Q comes down), and
    // points between them.
    const dvec3 Lv = patch.virtual_light;
    int lit = 0;
    for (int i = 0; i < 200; ++i) {
        const double u = (i % 20) / 19.0, v = (i / 20) / 9.0;
        const dvec3 Q = dvec3(-0.45 + 0.9 * u, 1.55 + 0.1 * v, 0.0075 + 0.015 * v);
        const dvec3 d = Q - Lv;
        const dvec3 F = d.y < 0.0 ? Q + d * (Q.y / -d.y) : dvec3(u, 0, v);
        const double e = srefl::ref::floor_irradiance(sc, Method::exact, F);
        EXPECT_EQ(srefl::ref::floor_irradiance(sc, Method::paper, F), e);
        lit += e > 0.0;
    }
    EXPECT_GT(lit, 0);
}

}  // namespace
