// The camera view's shadows of the direct light (render, view), GPU side:
//  - the soft-shadow closed forms in float32 (glsl/lib/sphere_ and disc_light_visibility.glsl)
//    against their double twins (host/reference/light_visibility.hpp) at random configurations
//    (the polygon's form is polygon_irradiance_sized's trace and edge loop, whose float32 the
//    probe's tests measure);
//  - the view pass itself: a sphere (reflectance 0, so only its shadow shows on the floor) beside a
//    point light makes the floor under the centre of its shadow black where the same scene with the
//    sphere out of the light's way is lit, and leaves a point beside the shadow as it was; with a
//    light of a size the geometric shadow's edge is half-lit (a penumbra), not black or full.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "gl/view_pass.hpp"
#include "reference/light_visibility.hpp"
#include "reference/occlusion.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <random>

namespace {

using glm::dvec3;

// Bounds: the measured worst |error| of the visible fraction on llvmpipe (3.1e-6 sphere, 2.4e-6
// disc; printed), rounded up to 2e-5. Neither form takes trigonometry (an angle-based sphere form
// with asin and atan was off by 1e-2: GLSL leaves their precision open).
TEST(DirectShadows_GL, VisibilityFloat32MatchesTheTwins) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0), q(0.01, 0.3);
    std::vector<srefl::test::GlslInput> sphere_in, disc_in;
    std::vector<double> sphere_want, disc_want;
    const dvec3 L(0.0, 2.0, 0.0);
    while (sphere_in.size() < 20000) {
        const double rho = 2.0 * q(rng), r = 0.2 + 0.3 * (u(rng) + 1.0);
        const dvec3 C(0.4 * u(rng), 1.0, 0.4 * u(rng)), F(2.0 * u(rng), 0.0, 2.0 * u(rng));
        const dvec3 n = glm::normalize(dvec3(0.3 * u(rng), 1.0, 0.3 * u(rng)));
        const glm::vec3 f(F), l(L), c(C), nn(n);
        sphere_in.push_back({glm::vec4(f, float(rho)), glm::vec4(l, float(r)), glm::vec4(c, 0.0f), glm::vec4(0.0f)});
        sphere_want.push_back(srefl::ref::sphere_light_visibility(dvec3(f), dvec3(l), double(float(rho)), dvec3(c), double(float(r))));
        disc_in.push_back({glm::vec4(f, float(rho)), glm::vec4(l, float(r)), glm::vec4(c, 0.0f), glm::vec4(nn, 0.0f)});
        disc_want.push_back(srefl::ref::disc_light_visibility(dvec3(f), dvec3(l), double(float(rho)), dvec3(c), dvec3(nn), double(float(r))));
    }
    const auto sg = srefl::test::eval_glsl_at_points("srefl_sphere_light_visibility(in0.xyz, in1.xyz, in0.w, in2.xyz, in1.w)",
                                                     {"lib/sphere_light_visibility.glsl"}, sphere_in);
    const auto dg = srefl::test::eval_glsl_at_points("srefl_disc_light_visibility(in0.xyz, in1.xyz, in0.w, in2.xyz, in3.xyz, in1.w)",
                                                     {"lib/disc_light_visibility.glsl"}, disc_in);
    double sw = 0.0, dw = 0.0;
    int partial = 0;
    for (size_t i = 0; i < sphere_in.size(); ++i) {
        sw = std::max(sw, std::abs(sg[i].x - sphere_want[i]));
        dw = std::max(dw, std::abs(dg[i].x - disc_want[i]));
        partial += sphere_want[i] > 0.0 && sphere_want[i] < 1.0;
    }
    std::printf("float32 visibility worst |error|: sphere %.2e, disc %.2e (%d partial sphere cases)\n", sw, dw, partial);
    EXPECT_GT(partial, 500);
    EXPECT_LE(sw, 2e-5);
    EXPECT_LE(dw, 2e-5);
}

// The floor pixel of world point F in the view's frame (rows top-first, as read_rgb).
std::array<int, 2> pixel_of(const srefl::Scene& scene, dvec3 F, int w, int h) {
    const dvec3 origin = srefl::view_origin(scene);
    const glm::dvec4 c = srefl::view_clip_matrix(scene.camera, origin, w, h) * glm::dvec4(F - origin, 1.0);
    const double x = (c.x / c.w * 0.5 + 0.5) * w, y = (c.y / c.w * 0.5 + 0.5) * h;
    return {int(x), h - 1 - int(y)};
}

int grey(const std::vector<std::uint8_t>& rgb, std::array<int, 2> p, int w) {
    const size_t i = 3 * (size_t(p[1]) * w + p[0]);
    return (rgb[i] + rgb[i + 1] + rgb[i + 2]) / 3;
}

std::vector<std::uint8_t> render(const srefl::Scene& scene, int w, int h) {
    srefl::ViewPass pass(w, h, 1);
    srefl::ViewSettings settings;
    settings.exposure = 1.0;
    pass.draw(scene, settings);
    return pass.read_rgb();
}

TEST(DirectShadows_GL, ViewFloorIsShadowed) {
    SREFL_REQUIRE_CONTEXT();
    const int w = 320, h = 180;
    const char* base = R"({"lights": [{"position": [0, 1.2, 0], "intensity": 4%s}],
        "objects": [{"type": "sphere", "center": [%s], "radius": 0.35, "reflectance": 0}],
        "camera": {"position": [0, 5, 5], "target": [0, 0, 0]}})";
    char json[512];
    auto scene = [&](const char* radius, const char* center) {
        std::snprintf(json, sizeof json, base, radius, center);
        return srefl::parse_scene(json);
    };
    const dvec3 L(0, 1.2, 0), C(1, 0.5, 0);
    const dvec3 umbra = L + (L.y / (L.y - C.y)) * (C - L);  // the floor under the shadow's centre
    // The geometric shadow's far edge along x: where F -> L grazes the sphere (bisection).
    double in = umbra.x, out = umbra.x + 3.0;
    for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (in + out);
        (srefl::ref::segment_meets_sphere({mid, 0, 0}, L, C, 0.35) ? in : out) = mid;
    }
    const dvec3 edge(in, 0, 0), aside(-1.5, 0, 0.5);
    const srefl::Scene point = scene("", "1, 0.5, 0"), away = scene("", "1, 3, 0");
    const std::vector<std::uint8_t> shadowed = render(point, w, h), lit = render(away, w, h);
    const int u = grey(shadowed, pixel_of(point, umbra, w, h), w), v = grey(lit, pixel_of(point, umbra, w, h), w);
    const int a = grey(shadowed, pixel_of(point, aside, w, h), w), b = grey(lit, pixel_of(point, aside, w, h), w);
    std::printf("point light: umbra %d (unshadowed %d), aside %d (%d)\n", u, v, a, b);
    EXPECT_LE(u, 2);
    EXPECT_GE(v, 60);
    EXPECT_NEAR(a, b, 1);
    // A light of a size: the geometric edge sits mid-penumbra, about half lit (the visible
    // fraction there is ~1/2 for a light small against the blocker).
    const srefl::Scene soft = scene(R"(, "radius": 0.15)", "1, 0.5, 0"), soft_away = scene(R"(, "radius": 0.15)", "1, 3, 0");
    const std::vector<std::uint8_t> s1 = render(soft, w, h), s0 = render(soft_away, w, h);
    const int e1 = grey(s1, pixel_of(soft, edge, w, h), w), e0 = grey(s0, pixel_of(soft, edge, w, h), w);
    const int h1 = grey(shadowed, pixel_of(point, edge + dvec3(0.05, 0, 0), w, h), w);
    std::printf("sized light: geometric edge %d (unshadowed %d); point light just outside it %d\n", e1, e0, h1);
    EXPECT_GT(e1, e0 / 5);
    EXPECT_LT(e1, e0 * 4 / 5);
}

}  // namespace
