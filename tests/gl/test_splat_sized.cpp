// The GPU photon splat of lights with a size (host/gl/splat_pass.hpp,
// glsl/splat/photons.comp.glsl from the light's surface) against the double exact integral (ref::floor_map,
// Method::exact: the disc by the cone quadrature, the sphere by the integral over the light's
// surface, sized_light_exact.hpp), at the photons' own noise.
//
// Every photon of a sized pair carries the same power R I Omega / N (Omega: the cone of the object's
// sphere grown by the light's radius), so pixel p holds a count c = E / w of photons, w = R I Omega
// / (N dx dz), and expects lambda = E_exact / w of them. c is binomial(N, lambda/N), ~Poisson for
// the small shares here, so (c - lambda)^2 / lambda has mean 1 - lambda/N ~ 1 in every pixel and
// variance 2 + 1/lambda: over M pixels (several seeds of the same map: independent photons), the
// mean of that chi^2 is 1 +- sqrt(2/M). A bias b (relative) in a pixel adds b^2 lambda to its
// chi^2: at lambda ~ 1e3 (the photon counts below), a 3 % error of the weight, the cone or the
// origin's density adds ~1 and fails; the reference's own error (1e-9 for the disc, 6e-4 at
// rho/D = 0.1 for the sphere, and the pixel means' quadrature) adds < 0.01. Checked by breaking the
// origin's density (m = normalize(s + 0.3 d) for d + s): chi^2/M 1.6 and 3.8 on the discs; the
// spheres' counts (a convex mirror blurs the light's disc) hardly see it at 8^2, but the total of
// the sphere beside moves by 0.9 % and fails the check below.
#include "../support/gl_fixture.hpp"
#include "gl/splat_pass.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>

namespace {

struct SizedSplatCase {
    const char* name;
    const char* json;
    srefl::FloorGrid grid;
    long long photons;
};

// The weight of one photon [W/m^2 in a pixel] of a one-light, one-object scene's sized pair.
double sized_photon_weight(const srefl::Scene& s, const srefl::FloorGrid& g, long long n) {
    const srefl::Object& o = s.objects[0];
    const srefl::Light& l = s.lights[0];
    const double D = glm::length(o.center - l.position), reach = o.radius + l.radius;
    const double q = reach * reach / (D * D);
    const double omega = D > reach ? 2.0 * M_PI * q / (1.0 + std::sqrt(1.0 - q)) : 4.0 * M_PI;
    return o.reflectance * l.intensity * omega / (double(n) * g.dx() * g.dz());
}

class SplatSized_GL : public ::testing::TestWithParam<SizedSplatCase> {};

TEST_P(SplatSized_GL, CountsMatchTheExactIntegralAtPhotonNoise) {
    SREFL_REQUIRE_CONTEXT();
    const SizedSplatCase& c = GetParam();
    const srefl::Scene scene = srefl::parse_scene(c.json);
    const srefl::Image exact = srefl::ref::floor_map(scene, srefl::Method::exact, c.grid);
    const double w = sized_photon_weight(scene, c.grid, c.photons);
    double chi2 = 0.0, counted = 0.0, expected = 0.0, lambda_max = 0.0;
    long long m = 0;
    const int seeds = 8;
    for (int seed = 1; seed <= seeds; ++seed) {
        const srefl::Image splat = srefl::SplatPass(scene, c.grid, c.photons, std::uint32_t(seed)).render();
        for (size_t p = 0; p < splat.pixels.size(); ++p) {
            const double count = std::round(splat.pixels[p] / w), lambda = exact.pixels[p] / w;
            counted += count, expected += lambda;
            lambda_max = std::max(lambda_max, lambda);
            if (lambda >= 1.0) {
                chi2 += (count - lambda) * (count - lambda) / lambda;
                ++m;
            }
        }
    }
    const double mean = chi2 / double(m), sd = std::sqrt(2.0 / double(m));
    std::printf("%-22s chi2/M %.3f (M %lld, sd %.3f), counted/expected %.5f, lambda max %.0f\n", c.name, mean, m, sd,
                counted / expected, lambda_max);
    ASSERT_GT(m, 100) << c.name;
    EXPECT_LT(std::abs(mean - 1.0), 5.0 * sd) << c.name;
    // Every photon in the map: the total count within 5 sd of Poisson's (sd sqrt(expected)), plus
    // the reference's own total error: its pixel means (a 5 x 5 trapezoid, 32 x 32 where the term
    // count changes) sum 0.04 % to 0.08 % below those of a 3x finer grid on these maps, and the CPU
    // photon tracer (ref::trace_photons, 1e7 photons) sums 0.05 % (the point light) to 0.25 % above
    // them, as this pass does (measured 0.06 % to 0.17 % over 20 seeds): 3e-3 of the total.
    EXPECT_LT(std::abs(counted - expected), 5.0 * std::sqrt(expected) + 3e-3 * expected) << c.name;
}

// A light of radius 1e-7 is the point light: with the same seed its photons take the same
// directions (the cone grown by 1e-7 of D is the same cone in float32) from origins 1e-7 from the
// center, which float32 positions near 1 do not resolve; only photons within that distance of a
// pixel's border can change pixels. Measured on llvmpipe: 4.3e-7 (the disc: the weight's cone, 4e-7
// larger) and 4.2e-5 (the sphere, whose curvature spreads the origins' 1e-7 into its reflected
// rays); bound 1e-4.
TEST(SplatSizedLight_GL, RadiusOneEMinusSevenIsThePointLight) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::FloorGrid grid{-3, -3, 3, 3, 64, 64};
    for (const char* object : {R"({"type": "circle", "center": [0, 2, 0], "radius": 0.5, "normal": [0.25, -1, 0.15]})",
                               R"({"type": "sphere", "center": [0, 2, 0], "radius": 0.5})"}) {
        const srefl::Scene point = srefl::parse_scene(R"({"light": {"position": [0.3, 0.8, 0.2]}, "objects": [)" + std::string(object) + "]}");
        const srefl::Scene sized =
            srefl::parse_scene(R"({"light": {"position": [0.3, 0.8, 0.2], "radius": 1e-7}, "objects": [)" + std::string(object) + "]}");
        const srefl::Image a = srefl::SplatPass(point, grid, 1'000'000, 5).render();
        const srefl::Image b = srefl::SplatPass(sized, grid, 1'000'000, 5).render();
        double diff = 0.0, sum = 0.0;
        for (size_t p = 0; p < a.pixels.size(); ++p) diff += std::abs(a.pixels[p] - b.pixels[p]), sum += a.pixels[p];
        std::printf("radius 1e-7 against the point: rel-L1 %.2e\n", diff / sum);
        ASSERT_GT(sum, 0.0);
        EXPECT_LE(diff / sum, 1e-4) << object;
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, SplatSized_GL,
    ::testing::Values(
        SizedSplatCase{"disc_below_rho01",
                       R"({"light": {"position": [0, 1, 0], "radius": 0.1}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1}]})",
                       {-3.8, -3.8, 3.8, 3.8, 16, 16}, 1'000'000},
        SizedSplatCase{"disc_tilted_rho03",
                       R"({"light": {"position": [0.3, 1.05, 0], "radius": 0.3}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1, "normal": [0.3, -1, 0.2]}]})",
                       {-6, -5, 4, 5, 16, 16}, 1'000'000},
        SizedSplatCase{"sphere_below_rho01",
                       R"({"light": {"position": [0, 0.8, 0], "radius": 0.1}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
                       {-2, -2, 2, 2, 8, 8}, 1'000'000},
        SizedSplatCase{"sphere_beside_rho03",
                       R"({"light": {"position": [0.5, 0.9, 0.2], "radius": 0.3}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
                       {-3, -2.5, 2, 2.5, 8, 8}, 1'000'000}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
