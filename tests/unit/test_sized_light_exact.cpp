// The exact references for lights with a size (docs/physics.md, "Lights with a size"): route (a),
// the cone quadrature of the disc, against route (b), the point formula integrated over the
// light's surface; both against the point light as rho -> 0; the any-receiver point formulas
// against the floor's; and radius 0 is bit-for-bit the point light's floor map.
#include "reference/circle.hpp"
#include "reference/floor_map.hpp"
#include "reference/sized_light_exact.hpp"
#include "reference/sphere.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>
#include <cstring>

namespace {

using glm::dvec3;
using namespace srefl::ref;
const dvec3 kUp{0, 1, 0};

struct DiscCase {
    dvec3 L, P, n;
    double r;
};

// A horizontal disc with the light below and beside, and a tilted one.
const DiscCase kDiscs[] = {
    {{0.0, 1.0, 0.0}, {0.0, 2.0, 0.0}, {0, -1, 0}, 1.0},
    {{0.5, 1.0, 0.2}, {0.0, 2.0, 0.0}, {0, -1, 0}, 1.5},
    {{0.3, 0.8, 0.0}, {0.0, 2.0, 0.0}, glm::normalize(dvec3(0.3, -1.0, 0.2)), 1.0},
};

// Route (a) against route (b) across the penumbra, the umbra and outside, for rho / |L - P| from
// 0.01 to 0.3. Route (b)'s tensor rule sees the aperture as a step, so its error falls as 1/n:
// measured against 400 x 800 a half (the difference halves with n), 200 x 600 nodes a half leave ~1e-4 of the local E
// at the penumbra, ~1e-7 elsewhere; the tolerance is 3e-4 of the patch's point-light E.
TEST(SizedLightExact, ConeQuadratureMatchesTheSurfaceIntegralOnDiscs) {
    int checked = 0;
    for (const DiscCase& c : kDiscs)
        for (double frac : {0.01, 0.1, 0.3}) {
            const double rho = frac * glm::length(c.L - c.P);
            const dvec3 Lv = mirror_virtual_light(c.L, c.P, c.n);
            const dvec3 spot = Lv + (Lv.y / (Lv.y - c.P.y)) * (c.P - Lv);  // the disc center's image
            const double scale = point_irradiance(dvec3(spot.x, 0.0, spot.z), Lv, 1.0);
            for (double x = -4.0; x <= 4.0; x += 0.37) {
                const dvec3 F{spot.x + x, 0.0, spot.z + 0.3 * x};
                const double a = circle_irradiance_sized_cone(F, kUp, c.L, 1.0, rho, c.P, c.n, c.r, 1.0);
                const double b = circle_irradiance_sized_surface(F, kUp, c.L, 1.0, rho, c.P, c.n, c.r, 1.0, 200, 600);
                EXPECT_NEAR(a, b, 3e-4 * scale) << "frac " << frac << " x " << x;
                ++checked;
            }
        }
    EXPECT_GT(checked, 100);
}

// Where the receiver is tilted (N not up) the two routes still agree: the cosine is N's.
TEST(SizedLightExact, RoutesAgreeForATiltedReceiver) {
    const DiscCase& c = kDiscs[1];
    const dvec3 N = glm::normalize(dvec3(0.4, 1.0, -0.3));
    for (double x : {-3.1, -2.0, -0.7, 0.0, 0.9})
        for (double rho : {0.05, 0.3}) {
            const dvec3 F{x - 1.0, 0.2, 0.1};
            const double a = circle_irradiance_sized_cone(F, N, c.L, 1.0, rho, c.P, c.n, c.r, 1.0);
            const double b = circle_irradiance_sized_surface(F, N, c.L, 1.0, rho, c.P, c.n, c.r, 1.0, 200, 600);
            EXPECT_NEAR(a, b, 3e-4 * std::max(a, 0.05)) << x << " " << rho;
        }
}

// rho -> 0: the cone route is the point formula, at the patch's interior and outside; near the
// rim the penumbra (width ~ 2 rho d/h) is narrower than the points' distance to it.
TEST(SizedLightExact, TinyRadiusIsThePointLight) {
    const DiscCase& c = kDiscs[2];
    for (double x = -3.0; x <= 3.0; x += 0.25) {
        const dvec3 F{x, 0.0, 0.1};
        const double point = circle_irradiance_exact_at(F, kUp, c.L, 1.0, c.P, c.n, c.r, 1.0);
        const double sized = circle_irradiance_sized_cone(F, kUp, c.L, 1.0, 1e-7, c.P, c.n, c.r, 1.0);
        EXPECT_NEAR(sized, point, 1e-6 * std::max(point, 1e-3)) << x;
    }
}

// The any-receiver point formulas with N = up are the floor's (docs/physics.md, "Any receiver").
TEST(SizedLightExact, PointFormulasWithTheFloorNormalAreTheFloors) {
    const dvec3 L{0.4, 1.0, -0.2}, C{0.0, 2.0, 0.0};
    for (double x = -3.0; x <= 3.0; x += 0.3) {
        const dvec3 F{x, 0.0, 0.37 * x};
        EXPECT_EQ(circle_irradiance_exact_at(F, kUp, L, 2.0, C, dvec3(0, -1, 0), 1.0, 0.9),
                  circle_irradiance_exact(F, L, 2.0, C, dvec3(0, -1, 0), 1.0, 0.9));
        const double e = sphere_irradiance_exact(F, L, 2.0, C, 0.5, 0.9);
        EXPECT_NEAR(sphere_irradiance_exact_at(F, kUp, L, 2.0, C, 0.5, 0.9), e, 1e-13 * e);
    }
}

// The sphere's surface integral: 12 x 24 nodes a half (what the floor map uses) against 48 x 96,
// below and beside, at the peak and far out. The visible cap's rim moves with S_x, so the kink
// is not on the split for large rho: measured against 256 x 512, 12 nodes leave up to 2.3e-3 at
// rho/D = 0.3 and 6e-4 at 0.1 (24: 4e-4, 48: 4e-5), hence 3e-3. rho -> 0 is the point formula.
TEST(SizedLightExact, SphereSurfaceIntegralConverges) {
    const dvec3 C{0.0, 2.0, 0.0};
    for (const dvec3 L : {dvec3(0.0, 1.0, 0.0), dvec3(1.2, 1.6, 0.3)})
        for (double rho : {0.01, 0.1, 0.3})
            for (double x : {-2.5, -1.0, 0.3, 2.0}) {
                const dvec3 F{x, 0.0, 0.2};
                const double lo = sphere_irradiance_sized_surface(F, kUp, L, 1.0, rho, C, 0.5, 1.0, 12, 24);
                const double hi = sphere_irradiance_sized_surface(F, kUp, L, 1.0, rho, C, 0.5, 1.0, 48, 96);
                const double point = sphere_irradiance_exact_at(F, kUp, L, 1.0, C, 0.5, 1.0);
                EXPECT_NEAR(lo, hi, 3e-3 * std::max(hi, point)) << L.x << " " << rho << " " << x;
                EXPECT_NEAR(sphere_irradiance_sized_surface(F, kUp, L, 1.0, 1e-7, C, 0.5, 1.0, 12, 24), point, 1e-6 * point);
            }
}

// "radius": 0 is today's behaviour bit for bit: the same floor map as a scene without the key.
TEST(SizedLightExact, RadiusZeroIsBitForBitThePointLight) {
    const char* with = R"({"light": {"position": [0.5, 1, 0], "radius": 0},
        "objects": [{"type": "circle", "center": [-1, 2, 0], "radius": 1.5},
                    {"type": "sphere", "center": [1.5, 2, 0.5], "radius": 0.5}]})";
    const char* without = R"({"light": {"position": [0.5, 1, 0]},
        "objects": [{"type": "circle", "center": [-1, 2, 0], "radius": 1.5},
                    {"type": "sphere", "center": [1.5, 2, 0.5], "radius": 0.5}]})";
    srefl::FloorGrid grid;
    grid.width = grid.height = 24;
    for (srefl::Method m : {srefl::Method::exact, srefl::Method::paper}) {
        const srefl::Image a = floor_map(srefl::parse_scene(with), m, grid);
        const srefl::Image b = floor_map(srefl::parse_scene(without), m, grid);
        ASSERT_EQ(a.pixels.size(), b.pixels.size());
        EXPECT_EQ(std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)), 0);
    }
}

}  // namespace
