// The brute force on the GPU (host/gl/splat_pass.hpp) against the double-precision exact map
// (srefl::ref::floor_map) and against the CPU photon tracer (srefl::ref::trace_photons), which
// shares no code with it. Both checks are statistical, with the noise predicted, not fitted:
// a pixel that expects lambda photons gets a Poisson count (N is fixed per pair, but each pixel
// takes a small share of it: multinomial ~ Poisson), so
//  - its mean absolute deviation is ~ sqrt(2 lambda / pi) (normal limit; lambda >= 50 here), and
//    rel-L1 = sum sqrt(2 lambda/pi) / sum lambda, lambda from the reference map; the measured
//    rel-L1 must sit within [0.8, 1.2] of that prediction (a bias, a wrong weight or a lost
//    photon moves it out; the prediction's own spread over 9216 pixels is ~1 %);
//  - for two independent maps, given a + b = n photons in a pixel, a ~ Binomial(n, 1/2), so
//    (a - b)^2 / (a + b) has expectation exactly 1 in every pixel with a + b > 0: its mean over
//    ~9000 pixels is 1 +- 0.015 (sd sqrt(2/M)); we accept [0.9, 1.1].
#include "../support/gl_fixture.hpp"
#include "gl/splat_pass.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "reference/photon_tracer.hpp"
#include "scene_file.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cmath>

namespace {

struct Case {
    const char* name;
    const char* json;
    srefl::FloorGrid grid;
};

const Case kCases[] = {
    {"circle_below",
     R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})",
     {-1.6, -1.6, 1.6, 1.6, 96, 96}},
    {"circle_tilted",
     R"({"light": {"position": [0.3, 0.8, 0.2]},
         "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5, "normal": [0.25, -1, 0.15],
                      "reflectance": 0.7}]})",
     {-3, -3, 3, 3, 96, 96}},
    {"sphere_below",
     R"({"light": {"position": [0, 0.8, 0]}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
     {-2, -2, 2, 2, 96, 96}},
    {"sphere_offset",
     R"({"light": {"position": [0.6, 1.1, -0.2], "intensity": 2},
         "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5, "reflectance": 0.9}]})",
     {-3, -2.5, 2, 2.5, 96, 96}},
};

// The power [W/m^2 per photon] of one photon in a pixel, for a one-light, one-object scene
// (the splat's and the tracer's weight: R I Omega / (N dx dz), Omega the cone's solid angle).
double photon_weight(const srefl::Scene& s, const srefl::FloorGrid& g, long long n) {
    const srefl::Object& o = s.objects[0];
    const double D = glm::length(o.center - s.lights[0].position);
    const double q = o.radius * o.radius / (D * D);
    const double omega = 2.0 * M_PI * q / (1.0 + std::sqrt(1.0 - q));
    return o.reflectance * s.lights[0].intensity * omega / (double(n) * g.dx() * g.dz());
}

double predicted_rel_l1(const srefl::Image& ref, double weight) {
    double dev = 0.0, sum = 0.0;
    for (float E : ref.pixels) {
        const double lambda = E / weight;
        dev += std::sqrt(2.0 * lambda / M_PI);
        sum += lambda;
    }
    return dev / sum;
}

class SplatPixels_GL : public ::testing::TestWithParam<Case> {};

TEST_P(SplatPixels_GL, NoiseFallsAsInverseSqrtNToTheExactMap) {
    SREFL_REQUIRE_CONTEXT();
    const Case& c = GetParam();
    const srefl::Scene scene = srefl::parse_scene(c.json);
    const srefl::Image exact = srefl::ref::floor_map(scene, srefl::Method::exact, c.grid);
    double previous = 0.0;
    for (long long n : {10'000ll, 100'000ll, 1'000'000ll, 10'000'000ll}) {
        const srefl::Image splat = srefl::SplatPass(scene, c.grid, n).render();
        const srefl::MapError e = srefl::compare_maps(splat, exact);
        ASSERT_TRUE(e.finite);
        const double predicted = predicted_rel_l1(exact, photon_weight(scene, c.grid, n));
        if (n >= 1'000'000) {  // lambda >= 50 in the lit pixels that carry the sum: the normal limit
            EXPECT_GE(e.rel_l1, 0.8 * predicted) << c.name << " N=" << n;
            EXPECT_LE(e.rel_l1, 1.2 * predicted) << c.name << " N=" << n;
        }
        // 10x the photons: 1/sqrt(10) = 0.32 of the error; [0.2, 0.45] allows the low-count
        // regime at N = 1e4 (where a Poisson count's deviation is not yet sqrt(lambda)).
        if (previous > 0.0) {
            EXPECT_GT(e.rel_l1 / previous, 0.2) << c.name << " N=" << n;
            EXPECT_LT(e.rel_l1 / previous, 0.45) << c.name << " N=" << n;
        }
        // At 1e6 photons the prediction is 0.07 (disc) to 0.14 (sphere: much of the cone's light
        // lands outside the map) on these 96x96 grids: an absolute guard on the same check.
        if (n == 1'000'000) {
            EXPECT_LT(e.rel_l1, 0.17) << c.name;
        }
        previous = e.rel_l1;
    }
}

TEST_P(SplatPixels_GL, AgreesWithTheCpuPhotonTracer) {
    SREFL_REQUIRE_CONTEXT();
    const Case& c = GetParam();
    const srefl::Scene scene = srefl::parse_scene(c.json);
    const long long n = 2'000'000;
    const double w = photon_weight(scene, c.grid, n);
    const srefl::Image gpu = srefl::SplatPass(scene, c.grid, n, 7).render();
    const srefl::Image cpu = srefl::ref::trace_photons(scene, c.grid, n, 7);
    double chi2 = 0.0, total_gpu = 0.0, total_cpu = 0.0;
    long long pixels = 0;
    for (size_t p = 0; p < gpu.pixels.size(); ++p) {
        const double a = std::round(gpu.pixels[p] / w), b = std::round(cpu.pixels[p] / w);  // counts
        total_gpu += a, total_cpu += b;
        if (a + b > 0) {
            chi2 += (a - b) * (a - b) / (a + b);
            ++pixels;
        }
    }
    ASSERT_GT(pixels, 1000) << c.name;
    EXPECT_GT(chi2 / pixels, 0.9) << c.name;
    EXPECT_LT(chi2 / pixels, 1.1) << c.name;
    // Photons landing in the map: equal within 5 sd of a binomial count (sd <= sqrt(2 total)).
    EXPECT_LT(std::abs(total_gpu - total_cpu), 5.0 * std::sqrt(total_gpu + total_cpu)) << c.name;
}

INSTANTIATE_TEST_SUITE_P(Scenes, SplatPixels_GL, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
