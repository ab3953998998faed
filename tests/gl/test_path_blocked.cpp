// The app's occlusion helpers (glsl/lib/path_blocked_by_*.glsl, srefl_path_legs) in float32 on
// the GL device against their double twins (reference/occlusion.hpp), on random reflected paths
// L -> S -> F around one blocker of each kind; and the twins against ref::term_blocked, the
// reference's own occlusion, on a scene. The inputs are floats, so both see the same geometry;
// they may differ only where float32 rounding decides (a leg within ~1e-6 of a blocker's rim):
// under 1e-3 of the answers, and both answers must occur.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "polygon_pack.hpp"
#include "reference/occlusion.hpp"
#include "scene_file.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

using glm::dvec3;
using glm::dvec4;

// The blockers, as constants both sides share (floats written exactly).
const glm::vec3 kSphereC(0.3f, 1.0f, 0.1f);
const float kSphereR = 0.25f;
const glm::vec3 kDiscP(-0.4f, 1.2f, 0.0f), kDiscN(0.6f, 0.8f, 0.0f);
const float kDiscR = 0.3f;
const glm::vec3 kCylC(0.0f, 0.9f, -0.5f), kCylAxis(0.0f, 0.6f, 0.8f);
const float kCylR = 0.2f, kCylH = 0.6f;

std::string f(float x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", double(x));
    std::string s = b;
    return s.find_first_of(".e") == std::string::npos ? s + ".0" : s;
}
std::string v3(glm::vec3 v) { return "vec3(" + f(v.x) + ", " + f(v.y) + ", " + f(v.z) + ")"; }

TEST(PathBlocked_GL, Float32MatchesTheDoubleTwins) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::PolygonPack poly =
        srefl::pack_polygon({{-0.2, 1.4, 0.4}, {0.4, 1.5, 0.5}, {0.5, 1.6, 1.0}, {-0.1, 1.5, 1.0}});
    ASSERT_TRUE(poly.ok);
    std::string defs = "vec4 kV[16];\nvec4 blocked_at() {\n";
    for (int i = 0; i < 16; ++i) defs += "    kV[" + std::to_string(i) + "] = vec4(" + v3(glm::vec3(poly.V[i])) + ", 0.0);\n";
    defs += "    vec3 L = in0.xyz, F = in2.xyz;\n    vec4 S = in1;\n";
    defs += "    return vec4(srefl_path_blocked_by_sphere(L, S, F, " + v3(kSphereC) + ", " + f(kSphereR) + ") ? 1.0 : 0.0,\n";
    defs += "        srefl_path_blocked_by_disc(L, S, F, " + v3(kDiscP) + ", " + v3(kDiscN) + ", " + f(kDiscR) + ") ? 1.0 : 0.0,\n";
    defs += "        srefl_path_blocked_by_polygon(L, S, F, " + v3(poly.P) + ", " + v3(poly.n) + ", kV, " +
            std::to_string(poly.count) + ") ? 1.0 : 0.0,\n";
    defs += "        srefl_path_blocked_by_cylinder(L, S, F, " + v3(kCylC) + ", " + v3(kCylAxis) + ", " + f(kCylR) + ", " +
            f(kCylH) + ") ? 1.0 : 0.0);\n}\n";
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), unit(0.0f, 1.0f);
    std::vector<srefl::test::GlslInput> in;
    while (in.size() < 20000) {
        const glm::vec3 L(1.2f * u(rng), 2.0f + unit(rng), 1.2f * u(rng));
        const glm::vec3 S(1.0f * u(rng), 0.6f + 1.2f * unit(rng), 1.0f * u(rng));
        const glm::vec3 F(1.5f * u(rng), 0.0f, 1.5f * u(rng));
        in.push_back({glm::vec4(L, 0.0f), glm::vec4(S, in.size() % 20 == 0 ? 0.0f : 1.0f), glm::vec4(F, 0.0f), glm::vec4(0.0f)});
    }
    const std::vector<std::string> lib{"lib/path_blocked_by_sphere.glsl", "lib/path_blocked_by_disc.glsl",
                                       "lib/path_blocked_by_polygon.glsl", "lib/path_blocked_by_cylinder.glsl"};
    const auto got = srefl::test::eval_glsl_at_points("blocked_at()", lib, in, "", defs);
    srefl::ref::PolygonVertices V{};
    for (int i = 0; i < poly.count; ++i) V[i] = dvec3(glm::vec3(poly.V[i]));
    int apart[4] = {0, 0, 0, 0}, blocked[4] = {0, 0, 0, 0};
    for (size_t k = 0; k < in.size(); ++k) {
        const dvec3 L(in[k][0]), F(in[k][2]);
        const dvec4 S(in[k][1]);
        const bool want[4] = {
            srefl::ref::path_blocked_by_sphere(L, S, F, dvec3(kSphereC), kSphereR),
            srefl::ref::path_blocked_by_disc(L, S, F, dvec3(kDiscP), dvec3(kDiscN), kDiscR),
            srefl::ref::path_blocked_by_polygon(L, S, F, dvec3(poly.P), dvec3(poly.n), V, poly.count),
            srefl::ref::path_blocked_by_cylinder(L, S, F, dvec3(kCylC), dvec3(kCylAxis), kCylR, kCylH)};
        for (int j = 0; j < 4; ++j) {
            blocked[j] += want[j];
            apart[j] += want[j] != (got[k][j] > 0.5f);
        }
    }
    std::printf("path blocked, float32 against double (sphere, disc, polygon, cylinder): apart %d %d %d %d, blocked %d %d %d %d "
                "of %zu\n", apart[0], apart[1], apart[2], apart[3], blocked[0], blocked[1], blocked[2],
                blocked[3], in.size());
    for (int j = 0; j < 4; ++j) {
        EXPECT_LE(apart[j], int(in.size() / 1000)) << j;
        EXPECT_GT(blocked[j], 200) << j;
        EXPECT_LT(blocked[j], int(in.size()) - 200) << j;
    }
}

// The twins answer as the reference's own occlusion (ref::term_blocked) on a scene: a disc mirror,
// a sphere between it and the light.
TEST(PathBlocked_GL, TwinsAgreeWithTermBlocked) {
    const srefl::Scene scene = srefl::parse_scene(
        R"({"light": {"position": [0, 1, 0]}, "objects": [
            {"type": "circle", "center": [0, 2.5, 0], "radius": 0.8, "normal": [0, -1, 0]},
            {"type": "sphere", "center": [0.2, 1.8, 0.1], "radius": 0.2}]})");
    const srefl::Object& mirror = scene.objects[0];
    const srefl::Object& ball = scene.objects[1];
    const dvec3 L = scene.lights[0].position;
    int agree = 0, blocked = 0, total = 0;
    for (int i = 0; i <= 40; ++i)
        for (int j = 0; j <= 40; ++j) {
            const dvec3 F(-2.0 + 0.1 * i, 0.0, -2.0 + 0.1 * j);
            const srefl::ref::ReflectionPoint s = srefl::ref::mirror_reflection_point(F, L, mirror.center, mirror.normal);
            const dvec4 S = s.found ? dvec4(s.S, 1.0) : dvec4(0.0);
            const bool twin = srefl::ref::path_blocked_by_sphere(L, S, F, ball.center, ball.radius);
            const bool ref = srefl::ref::term_blocked(scene, 0, L, F);
            agree += twin == ref, blocked += ref, ++total;
        }
    EXPECT_EQ(agree, total);
    EXPECT_GT(blocked, 10);
}

}  // namespace
