// The photon tracer (docs/physics.md "Brute force") against the exact closed forms: an independent
// check of both. Tolerances come from the photon noise, computed per test from the reference.
#include "../support/pixel_mean.hpp"
#include "reference/circle.hpp"
#include "reference/photon_tracer.hpp"
#include "reference/sphere.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>

namespace {

using glm::dvec3;
using srefl::FloorGrid;
using srefl::Image;
using srefl::Object;
using srefl::ObjectType;
using srefl::Scene;

double exact_at(const Scene& sc, dvec3 F) {
    double e = 0.0;
    for (const auto& l : sc.lights)
        for (const auto& o : sc.objects)
            e += o.type == ObjectType::sphere
                     ? srefl::ref::sphere_irradiance_exact(F, l.position, l.intensity, o.center,
                                                           o.radius, o.reflectance)
                     : srefl::ref::circle_irradiance_exact(F, l.position, l.intensity, o.center,
                                                           o.normal, o.radius, o.reflectance);
    return e;
}

// Pixel means by k x k midpoint sub-samples (docs/physics.md "Measuring error").
std::vector<double> exact_map(const Scene& sc, const FloorGrid& g, int k) {
    std::vector<double> m(static_cast<size_t>(g.width) * g.height, 0.0);
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i)
            m[static_cast<size_t>(j) * g.width + i] =
                srefl::test::pixel_mean(g, i, j, k, [&](dvec3 F) { return exact_at(sc, F); });
    return m;
}

Scene one_object(dvec3 light, Object o) {
    Scene sc;
    sc.lights.push_back({light, 1.0});
    sc.objects.push_back(o);
    return sc;
}

// Traces n photons and compares with the exact map. The expected rel-L1 of pure photon noise is
// sqrt(2/pi) sum_i sigma_i / sum_i E_i with sigma_i = E_i / sqrt(n_i), n_i = E_i A / w the
// photons expected in pixel i (A its area, w = I Omega R / n a photon's power): it is asserted
// small (< 0.5 %, so that the 1 % bound tests something) and the measured L1 must stay under
// 1 %, which leaves room for about 2x the expected noise plus the reference's sub-sampling bias.
// The total power on the grid must agree within 5 sigma of its Poisson noise plus 0.1 %.
void expect_agreement(const Scene& sc, const FloorGrid& g, long long n, int k, double omega) {
    const Image img = srefl::ref::trace_photons(sc, g, n, 12345);
    const std::vector<double> ref = exact_map(sc, g, k);
    const double area = g.dx() * g.dz();
    const double w = sc.lights[0].intensity * omega * sc.objects[0].reflectance / n;
    double diff = 0.0, sum = 0.0, sigma_sum = 0.0, total = 0.0;
    for (size_t i = 0; i < ref.size(); ++i) {
        ASSERT_TRUE(std::isfinite(img.pixels[i]));
        diff += std::abs(img.pixels[i] - ref[i]);
        sum += ref[i];
        sigma_sum += std::sqrt(ref[i] * w / area);  // E_i / sqrt(E_i A / w)
        total += img.pixels[i];
    }
    ASSERT_GT(sum, 0.0);
    const double l1 = diff / sum, expected = std::sqrt(2.0 / M_PI) * sigma_sum / sum;
    const double photons_on_grid = sum * area / w;
    testing::Test::RecordProperty("rel_l1", std::to_string(l1));
    std::printf("    rel-L1 %.4f %%, expected photon noise %.4f %%, %.3g photons on the grid\n",
                100 * l1, 100 * expected, photons_on_grid);
    EXPECT_LT(expected, 0.005);
    EXPECT_LT(l1, 0.01);
    EXPECT_NEAR(total / sum, 1.0, 5.0 / std::sqrt(photons_on_grid) + 1e-3);
}

double cone_omega(dvec3 L, dvec3 C, double r) {
    const double D = glm::length(L - C);
    return D > r ? 2.0 * M_PI * (1.0 - std::sqrt(1.0 - r * r / (D * D))) : 4.0 * M_PI;
}

Object sphere(dvec3 c, double r, double R) { return {ObjectType::sphere, c, r, R, {0, -1, 0}}; }
Object disc(dvec3 c, double r, double R, dvec3 n) {
    return {ObjectType::circle, c, r, R, glm::normalize(n)};
}

// Under AddressSanitizer (a Debug build runs the tracer ~15x slower) the grids get half the
// resolution and a quarter of the photons: the same photons per pixel, so the same expected
// noise and the same tolerances.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kCoarsen = 2;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kCoarsen = 2;
#else
constexpr int kCoarsen = 1;
#endif
#else
constexpr int kCoarsen = 1;
#endif

FloorGrid grid(double x0, double z0, double x1, double z1, int n) {
    return {x0, z0, x1, z1, n / kCoarsen, n / kCoarsen};
}
long long photons(long long n) { return n / (kCoarsen * kCoarsen); }

// The grids are coarse (16x16) so that ~1e7 photons (0.1-0.5 s on two cores) bring the
// expected noise to ~0.45 %; each covers most of the reflected power (the sphere's tail beyond
// it is not compared). Noise falls as 1/sqrt(photons per pixel): the sphere spreads its power
// wider than a disc, so it needs more photons for the same noise.
constexpr long long kSpherePhotons = 18'000'000, kDiscPhotons = 6'000'000;

TEST(PhotonTracer, SphereLightStraightBelow) {
    const dvec3 L{0, 0.8, 0}, C{0, 2, 0};
    expect_agreement(one_object(L, sphere(C, 0.5, 1.0)), grid(-4, -4, 4, 4, 16), photons(kSpherePhotons), 8,
                     cone_omega(L, C, 0.5));
}

TEST(PhotonTracer, SphereLightOffset) {
    const dvec3 L{0.9, 1.0, 0}, C{0, 2, 0};
    expect_agreement(one_object(L, sphere(C, 0.5, 0.9)), grid(-7, -4, 1, 4, 16), photons(kSpherePhotons), 8,
                     cone_omega(L, C, 0.5));
}

TEST(PhotonTracer, SphereLightOffsetInZ) {
    const dvec3 L{0.4, 1.2, -0.6}, C{0.3, 2.2, 0.2};
    expect_agreement(one_object(L, sphere(C, 0.6, 1.0)), grid(-3, -2, 3, 6, 16), photons(kSpherePhotons), 8,
                     cone_omega(L, C, 0.6));
}

// Sharp edges: 32x32 sub-samples per pixel keep the reference's coverage error at the edge
// pixels (at most ~1/64 of a pixel each, of either sign) well under the photon noise.
TEST(PhotonTracer, CircleHorizontal) {
    const dvec3 L{0.5, 1.0, 0.2}, P{0, 2, 0};
    expect_agreement(one_object(L, disc(P, 0.5, 1.0, {0, -1, 0})), grid(-3.5, -2, 0.5, 2, 16),
                     photons(kDiscPhotons), 32, cone_omega(L, P, 0.5));
}

TEST(PhotonTracer, CircleTilted) {
    const dvec3 L{0.3, 0.9, 0.1}, P{0, 2, 0};
    expect_agreement(one_object(L, disc(P, 0.5, 0.8, {0.3, -1, 0.2})), grid(-4, -3, 2, 3, 16),
                     photons(kDiscPhotons), 32, cone_omega(L, P, 0.5));
}

// The light within r of the disc's center: photons over all directions (Omega = 4 pi), of which
// a quarter hit the disc, over a wide patch: an 8x8 grid keeps the noise down.
TEST(PhotonTracer, CircleLightWithinRadius) {
    const dvec3 L{0.1, 1.7, 0}, P{0, 2, 0};
    expect_agreement(one_object(L, disc(P, 0.5, 1.0, {0, -1, 0})), grid(-3, -3, 3, 3, 8),
                     photons(8'000'000), 32, cone_omega(L, P, 0.5));
}

// Energy: all the reflected power that reaches the floor, tail included (the maps above only
// see their rectangle). One pixel covering +-1e7 against the exact E integrated over rings
// (light straight below: E depends on rho only; log-spaced rings from 1e-4 to 1e6, midpoint
// rule, error < 1e-5; the tail beyond 1e6 carries ~1e-7). Measured: 0.3770 of the
// I Omega = 0.5714 the sphere intercepts; 0.2608 of it lands in the square +-4 (+-8 radii).
TEST(PhotonTracer, SphereTotalPowerOnTheFloor) {
    const dvec3 L{0, 0.8, 0}, C{0, 2, 0};
    const Scene sc = one_object(L, sphere(C, 0.5, 1.0));
    const long long n = photons(4'000'000);
    const FloorGrid all = {-1e7, -1e7, 1e7, 1e7, 1, 1};
    const double traced = srefl::ref::trace_photons(sc, all, n, 99).pixels[0] * all.dx() * all.dz();
    double exact = 0.0;
    const int rings = 4000;
    for (int k = 0; k < rings; ++k) {
        const double r0 = 1e-4 * std::pow(1e10, double(k) / rings);
        const double r1 = 1e-4 * std::pow(1e10, double(k + 1) / rings);
        const double E = srefl::ref::sphere_irradiance_exact({std::sqrt(r0 * r1), 0, 0}, L, 1.0, C,
                                                             0.5, 1.0);
        exact += E * M_PI * (r1 * r1 - r0 * r0);
    }
    const double omega = cone_omega(L, C, 0.5);
    std::printf("    on the floor: exact %.5f, traced %.5f, of I Omega = %.5f\n", exact, traced, omega);
    EXPECT_LT(exact, omega);  // a mirror cannot send more than it intercepts
    // Each photon lands or not: binomial noise sqrt(p (1 - p)/n) relative to the total.
    const double p = exact / omega;
    EXPECT_NEAR(traced / exact, 1.0, 5.0 * std::sqrt((1 - p) / (p * n)) + 1e-5);
}

TEST(PhotonTracer, DeterministicPerSeed) {
    const Scene sc = one_object({0.2, 1, 0}, sphere({0, 2, 0}, 0.5, 1.0));
    const FloorGrid g = grid(-2, -2, 2, 2, 16);
    const Image a = srefl::ref::trace_photons(sc, g, 20000, 7);
    const Image b = srefl::ref::trace_photons(sc, g, 20000, 7);
    const Image c = srefl::ref::trace_photons(sc, g, 20000, 8);
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_NE(a.pixels, c.pixels);
}

// No reflection reaches the floor: light above a disc, light under the floor.
TEST(PhotonTracer, NothingWhereNoReflection) {
    const FloorGrid g = grid(-4, -4, 4, 4, 8);
    for (const Scene& sc : {one_object({0, 3, 0}, disc({0, 2, 0}, 0.5, 1, {0, -1, 0})),
                            one_object({0, -0.5, 0}, sphere({0, 2, 0}, 0.5, 1.0))}) {
        const Image img = srefl::ref::trace_photons(sc, g, 20000, 1);
        for (float v : img.pixels) EXPECT_EQ(v, 0.0f);
    }
}

}  // namespace
