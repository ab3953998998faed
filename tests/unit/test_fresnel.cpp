// Fresnel and colour (docs/physics.md "Fresnel", "Colour"): the formulas' values, the complex
// form against pbrt's FrComplex in complex arithmetic and against physics.md's sums, the scene's
// new fields, a colour scene's channels against grey scenes built by hand (bit for bit, with a
// light of a size and occlusion), the reference's Fresnel maps against the photon tracer (which
// takes the factor per photon, at its own angle), and the error of the centre path (the factor at
// the light's center) against the integral over the light's surface with the factor per point.
#include "colour/channel_scenes.hpp"
#include "reference/floor_map.hpp"
#include "reference/fresnel.hpp"
#include "reference/map_error.hpp"
#include "reference/photon_tracer.hpp"
#include "reference/sized_light_exact.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

namespace {

using srefl::ref::fresnel_complex;
using srefl::ref::fresnel_schlick;

// pbrt-v4's FrComplex, in complex arithmetic: an implementation that shares nothing with the
// real-valued form under test.
double fr_complex_pbrt(double cos_i, std::complex<double> eta) {
    using C = std::complex<double>;
    cos_i = std::clamp(cos_i, 0.0, 1.0);
    const double sin2_i = 1.0 - cos_i * cos_i;
    const C sin2_t = sin2_i / (eta * eta);
    const C cos_t = std::sqrt(1.0 - sin2_t);
    const C r_parl = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    const C r_perp = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    return (std::norm(r_parl) + std::norm(r_perp)) / 2.0;
}

// physics.md's sums as written (t0, a^2 + b^2, a; Rs, Rp without tan).
double fr_complex_sums(double n, double k, double c) {
    const double s2 = 1.0 - c * c;
    const double t0 = n * n - k * k - s2;
    const double ab2 = std::sqrt(t0 * t0 + 4.0 * n * n * k * k);
    const double a = std::sqrt(std::max(0.0, (ab2 + t0) / 2.0));
    const double rs = (ab2 - 2.0 * a * c + c * c) / (ab2 + 2.0 * a * c + c * c);
    const double rp = rs * (ab2 * c * c - 2.0 * a * c * s2 + s2 * s2) / (ab2 * c * c + 2.0 * a * c * s2 + s2 * s2);
    return (rs + rp) / 2.0;
}

TEST(Fresnel, Values) {
    EXPECT_NEAR(fresnel_complex(1.5, 0.0, 1.0), 0.04, 1e-15);  // glass at normal incidence
    const double n = 0.43, k = 2.45;                           // gold at 550 nm
    const double gold0 = ((n - 1) * (n - 1) + k * k) / ((n + 1) * (n + 1) + k * k);
    EXPECT_NEAR(gold0, 0.786, 5e-4);
    EXPECT_NEAR(fresnel_complex(n, k, 1.0), gold0, 1e-14);
    // Grazing incidence: R -> 1 for every index, continuously (1 - R = O(c)).
    for (auto [nn, kk] : {std::pair{1.5, 0.0}, {1.33, 0.0}, {0.43, 2.45}, {0.05, 4.0}, {2.5, 0.5}, {0.6, 0.0}}) {
        EXPECT_NEAR(fresnel_complex(nn, kk, 0.0), 1.0, 1e-15) << nn << " " << kk;
        EXPECT_GT(fresnel_complex(nn, kk, 1e-6), 1.0 - 1e-4) << nn << " " << kk;
        double last = 1.0;  // a dielectric's and these metals' R falls from grazing to the Brewster-like minimum
        for (double c = 0.001; c <= 0.05; c += 0.001) {
            const double r = fresnel_complex(nn, kk, c);
            EXPECT_LT(r, last + 1e-15) << nn << " " << kk << " c " << c;
            last = r;
        }
    }
    EXPECT_EQ(fresnel_schlick(0.04, 1.0), 0.04);
    EXPECT_EQ(fresnel_schlick(0.04, 0.0), 1.0);
    // A perfect conductor's limit: k -> infinity gives R -> 1 at every angle.
    for (double c = 0.0; c <= 1.0; c += 0.05) EXPECT_GT(fresnel_complex(1.0, 1e6, c), 1.0 - 1e-5) << c;
}

// The real form against pbrt's complex one and physics.md's sums over a grid of (n, k, c):
// rounding only (measured 8e-15 against pbrt's; the sums as written lose digits to cancellation,
// a² + b² − 2ac + c² near normal incidence: 1.2e-12, so 1e-11 for them).
TEST(Fresnel, ComplexFormMatchesPbrtAndTheSums) {
    double worst_pbrt = 0.0, worst_sums = 0.0;
    for (double n : {0.05, 0.2, 0.43, 0.9, 1.0, 1.33, 1.5, 2.4, 4.0})
        for (double k : {0.0, 1e-3, 0.1, 1.0, 2.45, 5.0, 30.0})
            for (int i = 0; i <= 200; ++i) {
                const double c = i / 200.0;
                const double r = fresnel_complex(n, k, c);
                worst_pbrt = std::max(worst_pbrt, std::abs(r - fr_complex_pbrt(c, {n, k})));
                worst_sums = std::max(worst_sums, std::abs(r - fr_complex_sums(n, k, c)));
            }
    std::printf("worst |R - pbrt's FrComplex| %.2e, |R - the sums| %.2e\n", worst_pbrt, worst_sums);
    EXPECT_LT(worst_pbrt, 1e-12);
    EXPECT_LT(worst_sums, 1e-11);
}

// Schlick's approximation of glass (R0 = 0.04 for n = 1.5): exact at both ends, within 0.04 of
// the complex form in between (its known error, largest near grazing incidence; measured 3.6e-2).
TEST(Fresnel, SchlickApproximatesGlass) {
    double worst = 0.0;
    for (int i = 0; i <= 1000; ++i) {
        const double c = i / 1000.0;
        worst = std::max(worst, std::abs(fresnel_schlick(0.04, c) - fresnel_complex(1.5, 0.0, c)));
    }
    std::printf("worst |Schlick(0.04) - R(1.5)| %.3e\n", worst);
    EXPECT_LT(worst, 0.04);
    EXPECT_GT(worst, 1e-3);  // an approximation: this would catch the two forms made one
}

TEST(FresnelScene, ParsesTheFields) {
    const srefl::Scene g = srefl::parse_scene(R"({"light": {"position": [0, 1, 0]}, "objects": [
        {"type": "circle", "center": [0, 2, 0], "radius": 0.5, "reflectance": 0.3, "fresnel": "schlick"},
        {"type": "sphere", "center": [2, 2, 0], "radius": 0.5, "reflectance": 0.5, "fresnel": {"ior": 0.43, "k": 2.45}},
        {"type": "polygon", "vertices": [[0, 3, 0], [1, 3, 0], [0, 3, 1]], "fresnel": {"ior": 1.5}},
        {"type": "cylinder", "center": [-2, 2, 0], "axis": [1, 0, 0], "radius": 0.3, "height": 1}]})");
    EXPECT_FALSE(g.colour);
    EXPECT_EQ(g.objects[0].fresnel.kind, srefl::FresnelKind::schlick);
    EXPECT_EQ(g.objects[0].fresnel.r0, 0.3);
    EXPECT_EQ(g.objects[0].reflectance, 1.0);  // Schlick's R0 is the reflectance: no factor besides
    EXPECT_EQ(g.objects[1].fresnel.kind, srefl::FresnelKind::complex);
    EXPECT_EQ(g.objects[1].fresnel.n, 0.43);
    EXPECT_EQ(g.objects[1].fresnel.k, 2.45);
    EXPECT_EQ(g.objects[1].reflectance, 0.5);
    EXPECT_EQ(g.objects[2].fresnel.k, 0.0);
    EXPECT_EQ(g.objects[2].reflectance, 1.0);
    EXPECT_EQ(g.objects[3].fresnel.kind, srefl::FresnelKind::none);
    const srefl::Scene c = srefl::parse_scene(R"({"light": {"position": [0, 1, 0], "color": [1, 0.5, 0]},
        "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})");
    EXPECT_TRUE(c.colour);
    EXPECT_EQ(srefl::channel_scene(c, 1).lights[0].intensity, 0.5);
    EXPECT_TRUE(srefl::parse_scene(R"({"light": {"position": [0, 1, 0]}, "floor": {"albedo": [0.1, 0.2, 0.3]},
        "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})").colour);
}

// A colour scene's channel c is the grey scene of that channel built by hand, bit for bit: a
// disc and a plate under a point light and a light of a size (the disc with the complex index, the
// plate with Schlick's), and a disc that blocks part of a sphere's light (occlusion) under a point
// light (the sphere's integral over a sized light costs ~600 solves a point: left out here).
TEST(ColourChannels, EachChannelIsTheGreySceneByHand) {
    const double I0[3] = {2.0, 1.0, 0.5}, R[3] = {0.9, 0.5, 0.25}, n[3] = {1.5, 1.6, 1.7}, k[3] = {0, 0.5, 2}, r0[3] = {1, 0.5, 0};
    const char* lights_colour = R"("lights": [{"position": [0.2, 0.9, 0.1], "intensity": 2, "color": [1, 0.5, 0.25]},
        {"position": [0.8, 1.0, -0.3], "radius": 0.1, "intensity": 1}])";
    const char* lights_grey = R"("lights": [{"position": [0.2, 0.9, 0.1], "intensity": %.17g},
        {"position": [0.8, 1.0, -0.3], "radius": 0.1, "intensity": 1}])";
    const char* light_colour = R"("light": {"position": [0.2, 0.9, 0.1], "intensity": 2, "color": [1, 0.5, 0.25]})";
    const char* light_grey = R"("light": {"position": [0.2, 0.9, 0.1], "intensity": %.17g})";
    const char* flat_colour = R"(
        {"type": "circle", "center": [0, 1.6, 0], "radius": 0.4, "normal": [0.2, -1, 0], "reflectance": [0.9, 0.5, 0.25],
         "fresnel": {"ior": [1.5, 1.6, 1.7], "k": [0, 0.5, 2]}},
        {"type": "polygon", "vertices": [[1, 2, -0.4], [1.8, 2, -0.4], [1.8, 2, 0.4]], "reflectance": [1, 0.5, 0], "fresnel": "schlick"})";
    const char* flat_grey = R"(
        {"type": "circle", "center": [0, 1.6, 0], "radius": 0.4, "normal": [0.2, -1, 0], "reflectance": %.17g,
         "fresnel": {"ior": %.17g, "k": %.17g}},
        {"type": "polygon", "vertices": [[1, 2, -0.4], [1.8, 2, -0.4], [1.8, 2, 0.4]], "reflectance": %.17g, "fresnel": "schlick"})";
    const char* blocked_colour = R"(
        {"type": "circle", "center": [0.5, 1.2, 0], "radius": 0.3, "normal": [0.2, -1, 0], "reflectance": [0.9, 0.5, 0.25],
         "fresnel": {"ior": [1.5, 1.6, 1.7], "k": [0, 0.5, 2]}},
        {"type": "sphere", "center": [0.9, 2.2, 0], "radius": 0.5, "reflectance": [1, 0.5, 0], "fresnel": "schlick"})";
    const char* blocked_grey = R"(
        {"type": "circle", "center": [0.5, 1.2, 0], "radius": 0.3, "normal": [0.2, -1, 0], "reflectance": %.17g,
         "fresnel": {"ior": %.17g, "k": %.17g}},
        {"type": "sphere", "center": [0.9, 2.2, 0], "radius": 0.5, "reflectance": %.17g, "fresnel": "schlick"})";
    struct {
        const char *lights_colour, *lights_grey, *objects_colour, *objects_grey;
    } scenes[] = {{lights_colour, lights_grey, flat_colour, flat_grey}, {light_colour, light_grey, blocked_colour, blocked_grey}};
    srefl::FloorGrid grid;
    grid.x0 = -1.5, grid.z0 = -1.5, grid.x1 = 2.5, grid.z1 = 1.5, grid.width = 8, grid.height = 6;
    for (const auto& sc : scenes) {
        const srefl::Scene scene =
            srefl::parse_scene(std::string("{") + sc.lights_colour + ", \"objects\": [" + sc.objects_colour + "]}");
        ASSERT_TRUE(scene.colour);
        for (int c = 0; c < 3; ++c) {
            char lights[400], objects[1200];
            std::snprintf(lights, sizeof lights, sc.lights_grey, I0[c]);
            std::snprintf(objects, sizeof objects, sc.objects_grey, R[c], n[c], k[c], r0[c]);
            const srefl::Scene by_hand = srefl::parse_scene(std::string("{") + lights + ", \"objects\": [" + objects + "]}");
            const srefl::Image a = srefl::ref::floor_map(srefl::channel_scene(scene, c), srefl::Method::exact, grid);
            const srefl::Image b = srefl::ref::floor_map(by_hand, srefl::Method::exact, grid);
            EXPECT_EQ(a.pixels, b.pixels) << "channel " << c;
            double sum = 0.0;
            for (float v : a.pixels) sum += v;
            EXPECT_GT(sum, 0.0) << "channel " << c;
        }
        EXPECT_EQ(srefl::channel_scenes(srefl::channel_scene(scene, 0)).size(), 1u);  // a grey scene is its own channel
    }
}

double map_sum(const srefl::Image& m) {
    double s = 0.0;
    for (float v : m.pixels) s += v;
    return s;
}

// The reference's Fresnel map against the photon tracer, which weighs each photon by F at its own
// angle of incidence: a check of the reflection point's angle on every kind. The tolerance is the
// photon noise, which falls as 1/sqrt(N) (the cylinder's map, whose light spreads widest: 4.4e-2
// at 4e6 photons, 1.4e-2 at 4e7, measured; the same at 4e6 without Fresnel: 2.9e-2): at 1.2e7,
// 3.5e-2; the map without Fresnel (scaled to the same total) is at least twice as far.
TEST(FresnelReference, MatchesThePhotonTracerOnEveryKind) {
    const char* objects[] = {
        R"({"type": "circle", "center": [0.2, 1.6, 0], "radius": 0.6, "normal": [0.5, -1, 0.2], "fresnel": {"ior": 1.5}})",
        R"({"type": "polygon", "vertices": [[-0.5, 1.5, -0.5], [0.6, 1.9, -0.5], [0.6, 1.9, 0.5], [-0.5, 1.5, 0.5]], "fresnel": {"ior": 1.5}})",
        R"({"type": "sphere", "center": [0.6, 1.4, 0], "radius": 0.5, "fresnel": {"ior": 1.5}})",
        R"({"type": "cylinder", "center": [0.5, 1.2, 0], "axis": [0, 0, 1], "radius": 0.3, "height": 1.5, "fresnel": {"ior": 1.5}})",
        R"({"type": "cone", "center": [0.8, 1.5, 0], "axis": [0, 1, 0.3], "radii": [0.2, 0.5], "height": 0.8, "fresnel": {"ior": 1.5}})",
        // A ring's inner face, each path at its own angle (its own wall blocking, the default occlusion).
        R"({"type": "cylinder", "center": [1.0, 0.25, 0], "axis": [0, 1, 0], "radius": 1.0, "height": 0.5, "side": "inner", "fresnel": {"ior": 1.5}})"};
    srefl::FloorGrid grid;
    grid.x0 = -3, grid.z0 = -3, grid.x1 = 5, grid.z1 = 3, grid.width = 32, grid.height = 24;
    for (const char* o : objects) {
        const std::string fresnel = std::string(R"({"light": {"position": [0, 1, 0]}, "objects": [)") + o + "]}";
        const srefl::Scene scene = srefl::parse_scene(fresnel);
        srefl::Scene constant = scene;
        constant.objects[0].fresnel = {};
        const srefl::Image ref = srefl::ref::floor_map(scene, srefl::Method::exact, grid);
        const srefl::Image photons = srefl::ref::trace_photons(scene, grid, 12'000'000, 7);
        srefl::Image flat = srefl::ref::floor_map(constant, srefl::Method::exact, grid);
        const double scale = map_sum(ref) / map_sum(flat);
        for (float& v : flat.pixels) v = float(v * scale);
        const double e = srefl::compare_maps(photons, ref).rel_l1, e_flat = srefl::compare_maps(flat, ref).rel_l1;
        std::printf("%s%s: photons against the reference %.3e, the constant R (same total) %.3e\n",
                    srefl::to_string(scene.objects[0].type), srefl::has_inner_face(scene.objects[0]) ? " (inner face)" : "",
                    e, e_flat);
        EXPECT_LT(e, 3.5e-2) << o;
        EXPECT_GT(e_flat, 2.0 * e) << o;
    }
}

// The centre path's error for a light with a size (docs/physics.md "Fresnel"): the factor at the
// light's center times the integral over the light's surface, against the integral with the
// factor per light point (object_irradiance_sized_fresnel), both by the same rule, so the rule's
// own error cancels and what is left is the model's. Over the lit points of a whole map, for each
// kind, glass and gold, light radius rho with rho/d = 0.05 and 0.15 (d the light's distance to the
// mirror's nearest point). The error grows about as (rho/d)^2 and is the glass's (whose R varies
// fastest with theta; metals' stay under 6e-5 at 0.15). Measured on 24 x 24 points: worst at
// rho/d = 0.05 1.6e-3 (glass cylinder; sphere 2.8e-4, plate 1.0e-4), at 0.15 7.9e-3 (glass
// cylinder; sphere 2.6e-3, plate 1.1e-3); on this test's 16 x 16 points 2.0e-3 and 6.0e-3 (the
// glass cylinder). Bounds: 2.5e-3 at 0.05, 1e-2 at 0.15.
TEST(FresnelSized, CentrePathAgainstThePerPointIntegral) {
    const char* kinds[] = {
        R"({"type": "circle", "center": [0.2, 1.8, 0], "radius": 0.6, "normal": [0.5, -1, 0.2]})",
        R"({"type": "polygon", "vertices": [[-0.5, 1.7, -0.5], [0.6, 2.1, -0.5], [0.6, 2.1, 0.5], [-0.5, 1.7, 0.5]]})",
        R"({"type": "sphere", "center": [0.6, 1.8, 0], "radius": 0.5})",
        R"({"type": "cylinder", "center": [0.6, 1.6, 0], "axis": [0, 0, 1], "radius": 0.3, "height": 1.5})"};
    const srefl::Fresnel glass{srefl::FresnelKind::complex, 0.0, 1.5, 0.0}, gold{srefl::FresnelKind::complex, 0.0, 0.43, 2.45};
    double worst[2] = {0.0, 0.0};
    for (const char* o : kinds)
        for (const srefl::Fresnel& f : {glass, gold})
            for (double ratio : {0.05, 0.15}) {
                srefl::Scene scene = srefl::parse_scene(std::string(R"({"light": {"position": [0, 1, 0]}, "objects": [)") + o + "]}");
                srefl::Object fresnel = scene.objects[0], constant = scene.objects[0];
                fresnel.fresnel = f;
                const glm::dvec3 L = scene.lights[0].position;
                const double rho = ratio * srefl::light_object_distance(L, constant);
                double diff = 0.0, sum = 0.0;
                for (int j = 0; j < 16; ++j)
                    for (int i = 0; i < 16; ++i) {
                        const glm::dvec3 F(-3.0 + 8.0 * (i + 0.5) / 16, 0.0, -3.0 + 6.0 * (j + 0.5) / 16), N(0, 1, 0);
                        const double exact = srefl::ref::object_irradiance_sized_fresnel(fresnel, F, N, L, 1.0, rho, 12, 24);
                        const double plain = srefl::ref::object_irradiance_sized_fresnel(constant, F, N, L, 1.0, rho, 12, 24);
                        diff += std::abs(plain * srefl::ref::object_fresnel(fresnel, L, F) - exact);
                        sum += exact;
                    }
                ASSERT_GT(sum, 0.0) << o;
                std::printf("%-8s n %.2f k %.2f rho/d %.2f: centre path rel-L1 %.2e\n", srefl::to_string(constant.type), f.n,
                            f.k, ratio, diff / sum);
                double& w = worst[ratio > 0.1 ? 1 : 0];
                w = std::max(w, diff / sum);
            }
    std::printf("worst centre path rel-L1: %.2e at rho/d = 0.05, %.2e at 0.15\n", worst[0], worst[1]);
    EXPECT_LT(worst[0], 2.5e-3);
    EXPECT_LT(worst[1], 1e-2);
}

}  // namespace
