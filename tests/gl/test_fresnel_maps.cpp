// Fresnel on the GPU (docs/physics.md "Fresnel"): the GLSL formulas against their double twins
// point by point, and the floor maps and probes of every kind with Fresnel against the double
// reference (the factor per fragment at the reflection point: for point lights the same model, so
// only float32 rounding is left). The reference itself is held against the photon tracer
// (tests/unit/test_fresnel.cpp).
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "colour/channel_scenes.hpp"
#include "gl/map_pass.hpp"
#include "gl/probe_pass.hpp"
#include "reference/floor_map.hpp"
#include "reference/fresnel.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace {

// Bound: float32 of values in [0, 1] through (1 - c)^5: a few ulp of 1; measured 6e-8.
TEST(FresnelTwins_GL, SchlickMatchesItsTwin) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<srefl::test::GlslInput> in;
    std::vector<double> ref;
    for (float r0 : {0.0f, 0.02f, 0.04f, 0.5f, 0.95f, 1.0f})
        for (int i = 0; i <= 400; ++i) {
            const float c = float(i) / 400.0f;
            in.push_back({glm::vec4(r0, c, 0, 0), glm::vec4(0), glm::vec4(0), glm::vec4(0)});
            ref.push_back(srefl::ref::fresnel_schlick(r0, c));
        }
    const auto gpu = srefl::test::eval_glsl_at_points("srefl_fresnel_schlick(in0.x, in0.y)", {"lib/fresnel_schlick.glsl"}, in);
    double worst = 0.0;
    for (size_t i = 0; i < ref.size(); ++i) worst = std::max(worst, std::abs(double(gpu[i].x) - ref[i]));
    std::printf("Schlick: worst |GLSL - twin| %.2e\n", worst);
    EXPECT_LE(worst, 5e-7);
}

// Bound: float32 relative rounding of R over the sums of squares (no cancellation in the form:
// header of glsl/lib/fresnel_complex.glsl), including k up to 1e6; 2e-6 of R leaves 10 ulp-ish.
TEST(FresnelTwins_GL, ComplexMatchesItsTwin) {
    SREFL_REQUIRE_CONTEXT();
    std::vector<srefl::test::GlslInput> in;
    std::vector<double> ref;
    const float indices[][2] = {{1.5f, 0.0f}, {1.33f, 0.0f}, {0.43f, 2.45f}, {0.05f, 4.0f}, {2.4f, 0.0f}, {0.6f, 0.0f},
                                {1.0f, 1e3f}, {1.0f, 1e6f}, {1e6f, 0.0f}, {3.0f, 0.01f}};
    for (const auto& nk : indices)
        for (int i = 0; i <= 400; ++i) {
            const float c = float(i) / 400.0f;
            in.push_back({glm::vec4(nk[0], nk[1], c, 0), glm::vec4(0), glm::vec4(0), glm::vec4(0)});
            ref.push_back(srefl::ref::fresnel_complex(nk[0], nk[1], c));
        }
    const auto gpu =
        srefl::test::eval_glsl_at_points("srefl_fresnel_complex(in0.x, in0.y, in0.z)", {"lib/fresnel_complex.glsl"}, in);
    // worst[1]: an index n < 1 without k, which has a critical angle, sin = n, where R has a
    // square-root kink: there n^2 - s^2 cancels in float32 and its rounding (1e-8) moves a by 1e-4.
    double worst[2] = {0.0, 0.0};
    for (size_t i = 0; i < ref.size(); ++i) {
        ASSERT_TRUE(std::isfinite(gpu[i].x)) << i;
        const bool kink = in[i][0].x < 1.0f && in[i][0].y == 0.0f;
        double& w = worst[kink ? 1 : 0];
        w = std::max(w, std::abs(double(gpu[i].x) - ref[i]) / ref[i]);
    }
    std::printf("complex: worst |GLSL - twin| / R %.2e; n < 1, k = 0 (its critical angle's kink) %.2e\n", worst[0], worst[1]);
    EXPECT_LE(worst[0], 2e-6);
    EXPECT_LE(worst[1], 1e-3);
}

srefl::Scene scene_of(const std::string& light, const std::string& object) {
    return srefl::parse_scene("{" + light + ", \"objects\": [" + object + "]}");
}

struct Case {
    const char* name;
    const char* object;
    double bound;  // rel-L1, GPU against the reference
};

// Point lights: the same factor at the same reflection point on both sides; float32 only: 1e-5.
// Each kind with glass, gold and Schlick (and a colour scene's channels through channel_scene),
// the light low so that theta spans 0 to 80 degrees over the map.
TEST(FresnelMaps_GL, EveryKindMatchesTheReference) {
    SREFL_REQUIRE_CONTEXT();
    const Case cases[] = {
        {"disc, glass", R"({"type": "circle", "center": [0.2, 1.6, 0], "radius": 0.6, "normal": [0.5, -1, 0.2], "fresnel": {"ior": 1.5}})", 1e-5},
        {"horizontal disc, gold", R"({"type": "circle", "center": [0.2, 1.6, 0], "radius": 0.6, "fresnel": {"ior": 0.43, "k": 2.45}})", 1e-5},
        {"polygon, Schlick", R"({"type": "polygon", "vertices": [[-0.6, 1.6, -0.6], [0.6, 1.6, -0.6], [0.6, 1.6, 0.6], [-0.6, 1.6, 0.6]], "reflectance": 0.04, "fresnel": "schlick"})", 1e-5},
        {"sphere, gold", R"({"type": "sphere", "center": [0.6, 1.4, 0], "radius": 0.5, "fresnel": {"ior": 0.43, "k": 2.45}})", 1e-5},
        {"sphere, glass", R"({"type": "sphere", "center": [0.6, 1.4, 0], "radius": 0.5, "reflectance": 0.9, "fresnel": {"ior": 1.5}})", 1e-5},
        {"cylinder, glass", R"({"type": "cylinder", "center": [0.5, 1.2, 0], "axis": [0, 0, 1], "radius": 0.3, "height": 1.5, "fresnel": {"ior": 1.5}})", 1e-5},
        {"cone, glass", R"({"type": "cone", "center": [0.8, 1.5, 0], "axis": [0, 1, 0.3], "radii": [0.2, 0.5], "height": 0.8, "fresnel": {"ior": 1.5}})", 1e-5},
        {"cone, gold", R"({"type": "cone", "center": [0.6, 1.5, 0], "axis": [0, 1, 0.2], "radii": [0.2, 0.6], "height": 0.8, "fresnel": {"ior": 0.43, "k": 2.45}})", 1e-5},
        {"colour disc + sphere", R"({"type": "circle", "center": [-0.8, 1.6, 0], "radius": 0.5, "normal": [-0.3, -1, 0], "reflectance": [0.9, 0.6, 0.3], "fresnel": {"ior": [1.5, 1.6, 1.7], "k": [0, 0.5, 2]}},
            {"type": "sphere", "center": [0.9, 1.5, 0], "radius": 0.4, "fresnel": "schlick", "reflectance": [0.9, 0.5, 0.1]})", 1e-5},
    };
    srefl::FloorGrid grid;
    grid.x0 = -3, grid.z0 = -3, grid.x1 = 5, grid.z1 = 3, grid.width = 32, grid.height = 24;
    for (const Case& c : cases) {
        const bool colour = std::string(c.name).find("colour") != std::string::npos;
        const srefl::Scene scene = scene_of(colour ? R"("light": {"position": [0, 1, 0.1], "color": [1, 0.8, 0.6]})"
                                                   : R"("light": {"position": [0, 1, 0.1]})",
                                            c.object);
        for (const srefl::Scene& s : srefl::channel_scenes(scene)) {
            const srefl::Image ref = srefl::ref::floor_map(s, srefl::Method::exact, grid);
            const srefl::Image gpu = srefl::MapPass(s, srefl::Method::exact, grid).render();
            const srefl::MapError e = srefl::compare_maps(gpu, ref);
            std::printf("%-22s GPU vs reference rel-L1 %.2e max %.2e\n", c.name, e.rel_l1, e.rel_max);
            EXPECT_GT(*std::max_element(ref.pixels.begin(), ref.pixels.end()), 0.0f) << c.name;
            EXPECT_LE(e.rel_l1, c.bound) << c.name;
        }
    }
}

// The probe's receivers with Fresnel: a wall and the floor, every kind; float32 of E: 1e-5 of the
// largest value (the probes' own bound, tests/gl/test_probe_kinds.cpp), the cones' below.
TEST(FresnelMaps_GL, ProbesMatchTheReference) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::Scene scene = scene_of(R"("light": {"position": [0, 1, 0.1]})", R"(
        {"type": "circle", "center": [-1.5, 1.6, 0], "radius": 0.5, "normal": [-0.3, -1, 0], "fresnel": {"ior": 1.5}},
        {"type": "sphere", "center": [0.9, 1.5, 0], "radius": 0.4, "fresnel": {"ior": 0.43, "k": 2.45}},
        {"type": "polygon", "vertices": [[-0.5, 2.2, -0.5], [0.5, 2.2, -0.5], [0.5, 2.2, 0.5], [-0.5, 2.2, 0.5]], "fresnel": "schlick", "reflectance": 0.3},
        {"type": "cylinder", "center": [0, 1.4, -1.2], "axis": [1, 0, 0], "radius": 0.25, "height": 2, "fresnel": {"ior": 1.5}})");
    // Cones (which the GPU passes do not occlude with: occlusion off), glass and gold.
    const srefl::Scene cones = scene_of(R"("light": {"position": [0, 1, 0.1]}, "occlusion": false)", R"(
        {"type": "cone", "center": [0.8, 1.5, 0], "axis": [0, 1, 0.3], "radii": [0.2, 0.5], "height": 0.8, "fresnel": {"ior": 1.5}},
        {"type": "cone", "center": [-1.0, 1.7, 0.5], "axis": [0.2, 1, 0], "radii": [0.6, 0.1], "height": 0.6, "fresnel": {"ior": 0.43, "k": 2.45}})");
    std::vector<srefl::Receiver> receivers;
    for (int i = 0; i < 200; ++i) {
        const double x = -4.0 + 8.0 * (i % 20) / 19.0, z = -3.0 + 6.0 * (i / 20) / 9.0;
        receivers.push_back(i % 2 ? srefl::Receiver{{x, 0.0, z}, {0, 1, 0}} : srefl::Receiver{{4.0, 0.1 + std::abs(z), x}, {-1, 0, 0}});
    }
    for (const srefl::Scene* s : {&scene, &cones}) {
        const std::vector<float> gpu = srefl::ProbePass(*s, srefl::Method::exact, receivers).render();
        double peak = 0.0, worst = 0.0;
        std::vector<double> ref;
        for (const auto& r : receivers) ref.push_back(srefl::ref::receiver_irradiance(*s, srefl::Method::exact, r.point, r.normal));
        for (double v : ref) peak = std::max(peak, v);
        for (size_t i = 0; i < ref.size(); ++i) worst = std::max(worst, std::abs(double(gpu[i]) - ref[i]));
        std::printf("probes with Fresnel (%s): worst |GPU - reference| %.2e of the peak %.3e\n",
                    s == &cones ? "cones" : "the other kinds", worst / peak, peak);
        EXPECT_GT(peak, 0.0);
        // The cones: their float32 term at a wall receiver they light at grazing incidence, the same
        // without Fresnel (6.9e-5 of that receiver's own E; the glass's few percent make the peak
        // small: measured 1.7e-5 of it).
        EXPECT_LE(worst, (s == &cones ? 5e-5 : 1e-5) * peak);
    }
}

}  // namespace
