// Lights with a size: the exact reference's floor map (floor_map, --cpu) against the photon
// tracer emitting from the light sphere's surface, on discs and spheres with radii 0.01 to 0.3 of
// the light-to-object distance. The tolerance is the photon noise itself, measured: two
// independent photon maps differ by sqrt(2) times one map's noise, so a map's rel-L1 from the
// truth should be rel-L1(map1, map2)/sqrt(2); allowed: 1.5 times that, plus 2e-3 for the
// reference map's own pixel quadrature (the sphere's 12 x 24 surface nodes; measured < 1e-4 in
// test_sized_light_exact.cpp) and the float32 pixels.
#include "reference/floor_map.hpp"
#include "reference/photon_tracer.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

double rel_l1(const srefl::Image& a, const srefl::Image& b) {
    double num = 0.0, den = 0.0;
    for (size_t i = 0; i < a.pixels.size(); ++i) num += std::abs(double(a.pixels[i]) - b.pixels[i]), den += std::abs(double(b.pixels[i]));
    return num / den;
}

struct Case {
    const char* name;
    std::string object;
    double Lx, Ly, Dist;  // the light (Lx, Ly, 0); Dist: light-to-object center distance
    double x0, z0, x1, z1;
};

class SizedLightPhotons : public ::testing::TestWithParam<std::tuple<int, double>> {};

const Case kCases[] = {
    {"disc_below", R"({"type": "circle", "center": [0, 2, 0], "radius": 1.0})", 0.0, 1.0, 1.0, -4, -4, 4, 4},
    {"disc_tilted", R"({"type": "circle", "center": [0, 2, 0], "radius": 1.0, "normal": [0.3, -1, 0.2]})", 0.3, 0.8, 1.24, -5, -5, 5, 5},
    {"sphere_below", R"({"type": "sphere", "center": [0, 2, 0], "radius": 0.5})", 0.0, 1.0, 1.0, -3, -3, 3, 3},
    {"sphere_beside", R"({"type": "sphere", "center": [0, 2, 0], "radius": 0.5})", 1.2, 1.6, 1.265, -4, -4, 4, 4},
};

TEST_P(SizedLightPhotons, ReferenceMatchesPhotonsAtTheNoise) {
    const Case& c = kCases[std::get<0>(GetParam())];
    const double frac = std::get<1>(GetParam());
    const double rho = frac * c.Dist;
    char light[160];
    std::snprintf(light, sizeof light, R"({"position": [%.17g, %.17g, 0], "radius": %.17g})", c.Lx, c.Ly, rho);
    const srefl::Scene scene = srefl::parse_scene(std::string(R"({"light": )") + light + R"(, "objects": [)" + c.object + "]}");
    srefl::FloorGrid grid;
    grid.x0 = c.x0, grid.z0 = c.z0, grid.x1 = c.x1, grid.z1 = c.z1, grid.width = grid.height = 12;  // coarse pixels: more photons each, so the noise (~1 %) can show a bias
    const srefl::Image ref = srefl::ref::floor_map(scene, srefl::Method::exact, grid);
    const long long n = 4'000'000;
    const srefl::Image p1 = srefl::ref::trace_photons(scene, grid, n, 1), p2 = srefl::ref::trace_photons(scene, grid, n, 2);
    const double noise = rel_l1(p1, p2) / std::sqrt(2.0);
    const double err = rel_l1(p1, ref);
    std::printf("%s rho/D = %g: rel-L1(photons, reference) = %.2e, photon noise %.2e\n", c.name, frac, err, noise);
    const double tolerance = 1.5 * noise + 2e-3;
    EXPECT_LT(err, tolerance) << c.name << " rho/D " << frac;
    // The test has the power to see the size: at rho/D = 0.3 the point light's map is off by more.
    if (frac == 0.3) {
        srefl::Scene point = scene;
        point.lights[0].radius = 0.0;
        const double point_err = rel_l1(p1, srefl::ref::floor_map(point, srefl::Method::exact, grid));
        std::printf("  the point light's map against the same photons: %.2e\n", point_err);
        EXPECT_GT(point_err, tolerance) << c.name;
    }
}

INSTANTIATE_TEST_SUITE_P(DiscsAndSpheres, SizedLightPhotons,
                         ::testing::Combine(::testing::Values(0, 1, 2, 3), ::testing::Values(0.01, 0.1, 0.3)));

}  // namespace
