// Objects that block each other on the GPU (docs/physics.md "Occlusion"): the floor map pass, the
// probe pass and the camera view's floor drop a term where its path L -> S -> F meets another
// object, and the maps match the double reference (ref::floor_map, ref::receiver_irradiance,
// which the photon tracer checks in tests/unit/test_occlusion.cpp).
//
// Tolerances. Maps: rel-L1 <= 1e-4 and IoU >= 0.999 (issue 13). Unoccluded, the float32 floor
// pass sits at ~1e-7 (tests/gl/test_floor_pixels_multi.cpp); occlusion adds sharp shadow edges
// where float32 may put a sub-sample on either side, which costs some 1e-7 more. The test also
// requires that occlusion matters in each "on" scene (on and off differ by > 1 %), so a pass that
// ignored it would fail. Probes: 1e-5 relative, as tests/gl/test_probe_pass.cpp, receivers within
// float32 rounding of an edge (a shadow's too) counted apart and required to be few.
#include "../support/gl_fixture.hpp"
#include "draw/draw_list.hpp"
#include "gl/gl_program.hpp"
#include "gl/map_pass.hpp"
#include "gl/probe_pass.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <cstdio>
#include <random>
#include <string>

namespace {

using glm::dvec3;
using srefl::Method;
using srefl::Object;
using srefl::ObjectType;
using srefl::Scene;

Object disc(dvec3 c, dvec3 n, double r) {
    Object o;
    o.type = ObjectType::circle;
    o.center = c;
    o.normal = glm::normalize(n);
    o.radius = r;
    return o;
}
Object sphere(dvec3 c, double r) {
    Object o;
    o.type = ObjectType::sphere;
    o.center = c;
    o.radius = r;
    return o;
}

Scene load(const std::string& name, bool on) {
    Scene s = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/occlusion/" + name + ".json");
    s.occlusion = on;
    return s;
}

struct Case {
    std::string name;
    Scene scene;
    srefl::FloorGrid grid;
};

// The issue's hidden-style scenes, occlusion on and off, and two more: a tilted disc (the exact
// inverse test's hook rather than the characteristic points') half behind a sphere under two
// lights, and a sphere lit past a disc that shades part of its reflection.
std::vector<Case> cases() {
    std::vector<Case> out;
    const struct {
        const char* name;
        srefl::FloorGrid grid;
    } files[] = {{"sphere_under_disc_beam", {-3, -3, 3, 3, 96, 96}},
                 {"two_spheres_lit_from_between", {-4, -4, 4, 4, 96, 96}},
                 {"disc_partly_behind_sphere", {-3, -3, 4, 3, 96, 96}},
                 {"polygon_over_cylinder", {-3, -3, 3, 3, 96, 96}}};
    for (const auto& f : files)
        for (bool on : {true, false}) out.push_back({std::string(f.name) + (on ? " on" : " off"), load(f.name, on), f.grid});
    Scene tilted;
    tilted.lights = {{{0.0, 1.0, 0.0}, 1.0}, {{0.4, 0.8, -0.3}, 0.7}};
    tilted.objects = {sphere({0.2, 1.5, 0.05}, 0.2), disc({0.5, 2.2, 0}, {0.3, -1, 0.1}, 0.6)};
    out.push_back({"tilted disc behind a sphere, two lights", tilted, {-3, -3, 4, 3, 96, 96}});
    Scene past;
    past.lights = {{{0.0, 1.0, 0.0}, 1.0}};
    past.objects = {sphere({1.0, 1.2, 0.0}, 0.35), disc({1.7, 0.6, 0.1}, {0, 1, 0}, 0.5)};
    out.push_back({"sphere's light shaded by a disc", past, {-3, -3, 5, 3, 96, 96}});
    return out;
}

TEST(FloorOcclusion_GL, MapsMatchTheReference) {
    SREFL_REQUIRE_CONTEXT();
    for (const Case& c : cases()) {
        const srefl::Image ref = srefl::ref::floor_map(c.scene, Method::exact, c.grid);
        srefl::MapPass pass(c.scene, Method::exact, c.grid);
        const srefl::MapError e = srefl::compare_maps(pass.render(), ref);
        Scene other = c.scene;
        other.occlusion = !c.scene.occlusion;
        const double effect = srefl::compare_maps(srefl::ref::floor_map(other, Method::exact, c.grid), ref).rel_l1;
        std::printf("%-42s rel-L1 %.2e  max %.2e  IoU %.6f  (on vs off %.2f %%; occlusion code %s)\n", c.name.c_str(),
                    e.rel_l1, e.rel_max, e.iou, 100 * effect, pass.variant().occlusion_mirrors > 0 ? "in" : "none");
        ASSERT_TRUE(e.finite) << c.name;
        EXPECT_LE(e.rel_l1, 1e-4) << c.name;
        EXPECT_GE(e.iou, 0.999) << c.name;
        EXPECT_GT(effect, 1e-2) << c.name << ": occlusion must matter in this scene";
        // Occlusion off, or nothing that can block: none of its code (the text is checked in
        // tests/unit/test_occlusion_compose.cpp).
        EXPECT_EQ(pass.variant().occlusion_mirrors > 0, c.scene.occlusion) << c.name;
    }
}

// All pairs compiled in (the bench's comparison) draws the same map as the pairs decided on the
// host: the decision leaves out only pairs that cannot block (bit for bit, the same terms are
// dropped), and it does leave some out in these scenes.
TEST(FloorOcclusion_GL, DecidedPairsDrawWhatEveryPairDraws) {
    SREFL_REQUIRE_CONTEXT();
    int fewer = 0;
    for (const Case& c : cases()) {
        if (!c.scene.occlusion) continue;
        srefl::DrawListOptions every;
        every.extent = &c.grid;
        every.occlusion_pairs = srefl::OcclusionPairs::every;
        const srefl::DrawList all = srefl::make_draw_list(c.scene, every);
        srefl::DrawListOptions decided;
        decided.extent = &c.grid;
        const srefl::DrawList some = srefl::make_draw_list(c.scene, decided);
        int bits_all = 0, bits_some = 0;
        for (const auto& m : all.occlusion.masks)
            for (auto w : m) bits_all += __builtin_popcount(w);
        for (const auto& m : some.occlusion.masks)
            for (auto w : m) bits_some += __builtin_popcount(w);
        fewer += bits_some < bits_all;
        const srefl::Image a = srefl::MapPass(c.scene, Method::exact, c.grid).render();
        srefl::MapPassOptions options;
        options.occlusion_pairs = srefl::OcclusionPairs::every;
        const srefl::Image b = srefl::MapPass(c.scene, Method::exact, c.grid, options).render();
        EXPECT_EQ(a.pixels, b.pixels) << c.name;
    }
    EXPECT_GT(fewer, 0);
}

// The paper's method never occludes (its additive model), as the reference: the GPU's paper map
// with occlusion on is the one with it off, bit for bit, and compiles none of its code.
TEST(FloorOcclusion_GL, PaperNeverOccludes) {
    SREFL_REQUIRE_CONTEXT();
    for (const Case& c : cases()) {
        if (!c.scene.occlusion) continue;
        Scene off = c.scene;
        off.occlusion = false;
        srefl::MapPass on_pass(c.scene, Method::paper, c.grid);
        EXPECT_EQ(on_pass.variant().occlusion_mirrors, 0) << c.name;
        EXPECT_EQ(on_pass.render().pixels, srefl::MapPass(off, Method::paper, c.grid).render().pixels) << c.name;
    }
}

// Within float32 rounding of an edge (a patch's, a shadow's, the receiver's horizon): as
// tests/gl/test_probe_pass.cpp.
bool near_an_edge(const Scene& scene, const srefl::Receiver& r) {
    const bool lit = srefl::ref::receiver_irradiance(scene, Method::exact, r.point, r.normal) > 0.0;
    const double h = 1e-5;
    const dvec3 steps[] = {{h, 0, 0}, {-h, 0, 0}, {0, h, 0}, {0, -h, 0}, {0, 0, h}, {0, 0, -h}};
    for (const dvec3& s : steps) {
        if ((srefl::ref::receiver_irradiance(scene, Method::exact, r.point + s, r.normal) > 0.0) != lit) return true;
        if ((srefl::ref::receiver_irradiance(scene, Method::exact, r.point, glm::normalize(r.normal + s)) > 0.0) != lit)
            return true;
    }
    return false;
}

// The GPU probe takes every kind: on every scene, 1000 random receivers each
// (half on the floor, where the shadows fall, facing up within some 10 degrees; half among the
// objects with random normals; unlit ones, with occlusion on and off, kept with probability
// 1/10), GPU against --cpu within 1e-5 relative (+1e-7 of the scene's peak for E -> 0); 3e-5
// where a cylinder mirrors (its float32 solver's worst receiver in 1000 is 2.2e-5 without any
// blocking, tests/gl/test_probe_kinds.cpp) or two spheres face each other (the float32 sphere
// solve's worst receiver in 1000 is 2.8e-5 with the probe's origin at (0, 0); 8e-6 with the
// receivers' mean x, z, which the probe no longer takes: a receiver's value must not depend on
// the others).
TEST(FloorOcclusion_GL, ProbeMatchesTheReference) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(1313);
    for (const Case& c : cases()) {
        const bool cylinder = std::any_of(c.scene.objects.begin(), c.scene.objects.end(),
                                          [](const Object& o) { return o.type == ObjectType::cylinder; });
        const double tolerance = cylinder || c.name.rfind("two_spheres", 0) == 0 ? 3e-5 : 1e-5;
        std::uniform_real_distribution<double> xz(-3.0, 3.0), y(0.0, 2.5), keep(0.0, 1.0);
        std::normal_distribution<double> g;
        std::vector<srefl::Receiver> receivers;
        Scene other = c.scene;
        other.occlusion = !c.scene.occlusion;
        while (receivers.size() < 1000) {
            dvec3 n = glm::normalize(dvec3(g(rng), g(rng), g(rng)));
            const bool floor = receivers.size() % 2 == 0;
            if (floor) n = glm::normalize(dvec3(0.2 * n.x, 1.0, 0.2 * n.z));
            const srefl::Receiver r{{xz(rng), floor ? 0.0 : y(rng), xz(rng)}, n};
            if (srefl::ref::receiver_irradiance(c.scene, Method::exact, r.point, r.normal) > 0.0 ||
                srefl::ref::receiver_irradiance(other, Method::exact, r.point, r.normal) > 0.0 || keep(rng) < 0.1)
                receivers.push_back(r);
        }
        const std::vector<float> gpu = srefl::ProbePass(c.scene, Method::exact, receivers).render();
        ASSERT_EQ(gpu.size(), receivers.size());
        std::vector<double> cpu(receivers.size());
        double peak = 0.0;
        for (size_t i = 0; i < receivers.size(); ++i)
            peak = std::max(peak, cpu[i] = srefl::ref::receiver_irradiance(c.scene, Method::exact, receivers[i].point,
                                                                          receivers[i].normal));
        // Where occlusion takes light away, so that the comparison sees it.
        int lit = 0, edges = 0, shaded = 0;
        double worst = 0.0;
        for (size_t i = 0; i < receivers.size(); ++i) {
            shaded += std::abs(srefl::ref::receiver_irradiance(other, Method::exact, receivers[i].point,
                                                               receivers[i].normal) - cpu[i]) > 1e-3 * peak;
            if (std::abs(gpu[i] - cpu[i]) <= tolerance * cpu[i] + 1e-7 * peak) {
                lit += cpu[i] > 0.0;
                if (cpu[i] > 1e-3 * peak) worst = std::max(worst, std::abs(gpu[i] - cpu[i]) / cpu[i]);
                continue;
            }
            if (near_an_edge(c.scene, receivers[i])) {
                ++edges;
                continue;
            }
            ADD_FAILURE() << c.name << " receiver " << i << " (" << receivers[i].point.x << ", " << receivers[i].point.y
                          << ", " << receivers[i].point.z << ") gpu " << gpu[i] << " cpu " << cpu[i];
        }
        std::printf("probe %-36s lit %4d  shaded by occlusion %3d  edge disagreements %d  worst relative %.2e\n",
                    c.name.c_str(), lit, shaded, edges, worst);
        EXPECT_LT(edges, 20) << c.name;
        EXPECT_GT(lit, 100) << c.name;
        EXPECT_GE(shaded, 5) << c.name << ": occlusion must matter at some receivers";
    }
}

// The camera view's floor takes the same functions: its shader, with occlusion compiled in,
// links (the view's pixels are checked by tests/cli/view_xvfb.sh).
TEST(FloorOcclusion_GL, ViewShaderLinks) {
    SREFL_REQUIRE_CONTEXT();
    for (const Case& c : cases()) {
        if (!c.scene.occlusion) continue;
        srefl::DrawListOptions o;
        o.every_light = true;
        const srefl::FloorVariant v = srefl::variant_of(srefl::make_draw_list(c.scene, o), Method::exact, 1);
        ASSERT_GT(v.occlusion_mirrors, 0) << c.name;
        EXPECT_NO_THROW(srefl::link_program(
            srefl::compose_floor_shader(v, srefl::FloorStage::view_vertex, srefl::Target::gl330),
            srefl::compose_floor_shader(v, srefl::FloorStage::view_fragment, srefl::Target::gl330)))
            << c.name;
    }
}

}  // namespace

namespace {

// A mirror listed twice lights the floor twice, with occlusion on: each copy meets the other's
// path only at S, where rounding used to decide (the same sphere twice: GPU 1.42x, --cpu 1.14x of
// one sphere, 0.24 rel-L1 apart); the legs now stop 1e-4 of their length short of S
// (SREFL_OCCLUSION_END_TRIM, ref::kOcclusionEndTrim). Bound 2e-6: float32 rounding.
TEST(FloorOcclusion_GL, AMirrorListedTwiceLightsTwice) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::FloorGrid grid{-4, -4, 4, 4, 24, 24};
    for (const char* object :
         {R"({"type": "sphere", "center": [0.3, 2, 0], "radius": 0.5})",
          R"({"type": "circle", "center": [0.3, 2, 0.2], "radius": 0.5, "normal": [0.2, -1, 0.1]})",
          R"({"type": "polygon", "vertices": [[-0.3, 2, -0.3], [0.4, 2.1, -0.3], [0.4, 2.1, 0.4], [-0.3, 2, 0.4]]})",
          R"({"type": "cylinder", "center": [0.5, 1.5, 0], "axis": [0, 0, 1], "radius": 0.3, "height": 1.5})"}) {
        const std::string light = R"({"light": {"position": [0, 0.8, 0]}, "occlusion": true, "objects": [)";
        const srefl::Scene once = srefl::parse_scene(light + object + "]}");
        const srefl::Scene twice = srefl::parse_scene(light + object + ", " + object + "]}");
        for (bool cpu : {false, true}) {
            const auto map = [&](const srefl::Scene& s) {
                return cpu ? srefl::ref::floor_map(s, srefl::Method::exact, grid)
                           : srefl::MapPass(s, srefl::Method::exact, grid).render();
            };
            srefl::Image doubled = map(once);
            for (float& p : doubled.pixels) p *= 2.0f;
            const srefl::MapError e = srefl::compare_maps(map(twice), doubled);
            std::printf("%s twice (%s): rel-L1 %.2e against twice its light\n", object, cpu ? "--cpu" : "GPU", e.rel_l1);
            EXPECT_LE(e.rel_l1, 2e-6) << object << (cpu ? " --cpu" : " GPU");
        }
    }
}

}  // namespace
