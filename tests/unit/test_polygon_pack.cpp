// srefl::pack_polygon (host/polygon_pack.hpp), the packing an app feeds the GLSL polygon functions:
// the centroid, the unit normal, the winding as ref::polygon_orientation finds it, the origin taken
// off in double, the scene loader's centroid and normal; and its claim that any point of the plane
// may stand in for the centroid while a point off it may not, checked on the double twins of the
// sized form and of the coverage test (rounding only: bound 1e-9 relative, measured 2.7e-14, for
// points up to 3 polygon sizes away).
#include "polygon_pack.hpp"
#include "reference/polygon.hpp"
#include "reference/sized_light.hpp"
#include "scene_file.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cmath>
#include <random>

namespace {

using glm::dvec3;

TEST(PolygonPack, CentroidNormalAndWinding) {
    const std::vector<dvec3> ccw{{0, 1, 0}, {1, 1, 0}, {1, 1, -1}, {0, 1, -1}};  // counter-clockwise about +y
    srefl::PolygonPack p = srefl::pack_polygon(ccw);
    ASSERT_TRUE(p.ok);
    EXPECT_EQ(p.count, 4);
    EXPECT_EQ(p.P, glm::vec3(0.5f, 1.0f, -0.5f));
    EXPECT_EQ(p.n, glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(p.orientation, 1.0f);
    // The other winding: Newell's normal turns over; asked to face up, the winding is -1.
    const std::vector<dvec3> cw(ccw.rbegin(), ccw.rend());
    EXPECT_EQ(srefl::pack_polygon(cw).n, glm::vec3(0.0f, -1.0f, 0.0f));
    p = srefl::pack_polygon(cw, dvec3(0.0), dvec3(0, 1, 0));
    EXPECT_EQ(p.n, glm::vec3(0.0f, 1.0f, 0.0f));
    EXPECT_EQ(p.orientation, -1.0f);
    // The origin comes off in double before the cast: far from the world's origin the float
    // positions keep their digits.
    std::vector<dvec3> far = ccw;
    for (dvec3& v : far) v += dvec3(1e6, 0.0, -1e6);
    p = srefl::pack_polygon(far, dvec3(1e6, 0.0, -1e6));
    EXPECT_EQ(p.P, glm::vec3(0.5f, 1.0f, -0.5f));
    EXPECT_EQ(p.V[2], glm::vec4(1.0f, 1.0f, -1.0f, 0.0f));
    EXPECT_EQ(p.V[4], glm::vec4(0.0f));
    // No polygon: too few vertices, all on a line.
    EXPECT_FALSE(srefl::pack_polygon({{0, 1, 0}, {1, 1, 0}}).ok);
    EXPECT_FALSE(srefl::pack_polygon({{0, 1, 0}, {1, 1, 0}, {2, 1, 0}}).ok);
}

TEST(PolygonPack, AgreesWithTheLoaderAndTheOrientation) {
    const srefl::Scene scene = srefl::parse_scene(
        R"({"light": {"position": [0, 3, 0]}, "objects": [{"type": "polygon",
            "vertices": [[0.1, 1.03, 0.0], [0.9, 1.28, 0.1], [1.0, 1.38, 0.8], [0.2, 1.15, 0.9]]}]})");
    const srefl::Object& o = scene.objects[0];
    const srefl::PolygonPlane plane = srefl::polygon_plane(o.vertices);
    EXPECT_EQ(plane.centroid, o.center);
    EXPECT_EQ(plane.area / glm::length(plane.area), o.normal);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 200; ++k) {
        const int count = 3 + k % 14;
        const dvec3 n = glm::normalize(dvec3(u(rng), 1.0, u(rng)));
        const dvec3 t1 = glm::normalize(glm::cross(n, dvec3(1, 0, 0))), t2 = glm::cross(n, t1);
        const dvec3 C(u(rng), 1.5, u(rng));
        std::vector<dvec3> V;
        for (int i = 0; i < count; ++i) {
            const double a = 2.0 * M_PI * i / count * (k % 2 ? -1.0 : 1.0);
            V.push_back(C + 0.5 * (std::cos(a) * t1 + std::sin(a) * t2));
        }
        const dvec3 facing = k % 3 ? n : -n;
        const srefl::PolygonPack p = srefl::pack_polygon(V, dvec3(0.0), facing);
        ASSERT_TRUE(p.ok);
        EXPECT_GT(glm::dot(dvec3(p.n), facing), 0.0);
        srefl::ref::PolygonVertices W{};
        for (int i = 0; i < count; ++i) W[i] = dvec3(p.V[i]);
        EXPECT_EQ(double(p.orientation), srefl::ref::polygon_orientation(dvec3(p.P), dvec3(p.n), W, count)) << k;
    }
}

// Any point of the plane for P: the same light to double's rounding; a point off the plane: not.
TEST(PolygonPack, AnyPlanePointStandsInForTheCentroid) {
    const std::vector<dvec3> V{{-0.3, 1.0, -0.2}, {0.4, 1.1, -0.3}, {0.5, 1.3, 0.4}, {-0.2, 1.2, 0.5}};
    const srefl::PolygonPlane plane = srefl::polygon_plane(V);
    const dvec3 n = plane.area / glm::length(plane.area), P = plane.centroid;
    const dvec3 t1 = glm::normalize(glm::cross(n, dvec3(1, 0, 0))), t2 = glm::cross(n, t1);
    srefl::ref::PolygonVertices W{};
    for (size_t i = 0; i < V.size(); ++i) W[i] = V[i];
    const dvec3 L(0.2, 0.5, 0.1), N(0.0, 1.0, 0.0);
    double worst = 0.0, off = 0.0;
    for (const dvec3 Q : {P + 0.7 * t1, P - 2.0 * t1 + 1.5 * t2, P + 0.05 * t2}) {
        for (int i = 0; i <= 60; ++i) {
            const dvec3 F(-1.5 + 3.0 * i / 60.0, 0.0, 0.2 * std::sin(i));
            for (double rho : {0.0, 0.05, 0.3}) {
                const double a = rho > 0.0 ? srefl::ref::polygon_irradiance_sized(F, N, L, 1.0, rho, P, n, W, 4, 1.0)
                                           : srefl::ref::polygon_coverage(F, L, P, n, W, 4);
                const double b = rho > 0.0 ? srefl::ref::polygon_irradiance_sized(F, N, L, 1.0, rho, Q, n, W, 4, 1.0)
                                           : srefl::ref::polygon_coverage(F, L, Q, n, W, 4);
                worst = std::max(worst, std::abs(a - b) / std::max(std::abs(a), 1e-300));
                const double c = rho > 0.0 ? srefl::ref::polygon_irradiance_sized(F, N, L, 1.0, rho, Q + 0.05 * n, n, W, 4, 1.0)
                                           : srefl::ref::polygon_coverage(F, L, Q + 0.05 * n, n, W, 4);
                off = std::max(off, std::abs(a - c) / std::max(std::abs(a), 1e-300));
            }
        }
    }
    std::printf("another plane point for P: worst relative change %.1e; a point 0.05 off the plane: %.1e\n", worst, off);
    EXPECT_LE(worst, 1e-9);
    EXPECT_GE(off, 1e-2);
}

}  // namespace
