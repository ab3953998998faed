// The probe pass (`srefl probe` on the GPU, float32) against the double reference
// (ref::receiver_irradiance) on 1000 random receivers per scene, both methods; and a probe at
// y = 0, n = (0, 1, 0) against the floor map's one-sample pass at the pixels' centres.
#include "../support/gl_fixture.hpp"
#include "gl/map_pass.hpp"
#include "gl/probe_pass.hpp"
#include "reference/floor_map.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <algorithm>
#include <cstdio>
#include <random>

namespace {

using glm::dvec3;

const char* const kScenes[] = {"circle/below.json", "circle/offset_xz.json", "circle/tilted.json",
                               "circle/light_above.json", "sphere/below.json", "sphere/close.json",
                               "sphere/outside_xl.json", "sphere/zl.json", "multi/three_lights_five_objects.json"};

// 1000 random receivers in the box around the scene's objects (out to 4 units beside and above
// them) with random normals; as the lit volume is small for some scenes, an unlit draw is kept
// with probability 1/20 (so the comparison sees light; the lit ones are all kept).
std::vector<srefl::Receiver> random_receivers(std::mt19937& rng, const srefl::Scene& scene, int count) {
    std::uniform_real_distribution<double> xz(-4.0, 4.0), y(0.0, 5.0), keep(0.0, 1.0);
    std::normal_distribution<double> g;
    std::vector<srefl::Receiver> out;
    while (int(out.size()) < count) {
        const srefl::Receiver r{{xz(rng), y(rng), xz(rng)}, glm::normalize(dvec3(g(rng), g(rng), g(rng)))};
        if (srefl::ref::receiver_irradiance(scene, srefl::Method::exact, r.point, r.normal) > 0.0 || keep(rng) < 0.05)
            out.push_back(r);
    }
    return out;
}

// Within float32 rounding of a patch's edge (or of the shadow's, or of the receiver's horizon):
// the double reference's count of lit terms changes within 1e-5 of F (some 100 float32 ULPs of
// the scene's coordinates) or when N turns by 1e-5. There float32 may put F on either side.
bool near_an_edge(const srefl::Scene& scene, srefl::Method method, const srefl::Receiver& r) {
    const bool lit = srefl::ref::receiver_irradiance(scene, method, r.point, r.normal) > 0.0;
    const double h = 1e-5;
    const dvec3 steps[] = {{h, 0, 0}, {-h, 0, 0}, {0, h, 0}, {0, -h, 0}, {0, 0, h}, {0, 0, -h}};
    for (const dvec3& s : steps) {
        if ((srefl::ref::receiver_irradiance(scene, method, r.point + s, r.normal) > 0.0) != lit) return true;
        if ((srefl::ref::receiver_irradiance(scene, method, r.point, glm::normalize(r.normal + s)) > 0.0) != lit) return true;
    }
    return false;
}

// GPU and CPU agree within 1e-5 relative away from edges: the float32 solver's error is ~2e-6
// at most per point (glsl/lib/sphere_irradiance_exact_at.glsl), the disc's ~1e-7; the absolute
// floor 1e-7 of the scene's largest E covers receivers where E itself tends to 0 (the sphere's
// shadow edge, where Coddington's factors go to 0 smoothly). Edge receivers (near_an_edge) are
// counted apart; they must be few (< 2%). sphere/close.json (the light 0.005 = 0.01 r from the
// sphere) is the float32 solver's hard case: there the bound is the measured worst, rounded up
// (1e-3; README "Measured" gives the figure), as the floor map's sphere rows do.
TEST(ProbePass_GL, GpuMatchesTheReferenceOnRandomReceivers) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(2026);
    for (const char* name : kScenes) {
        const srefl::Scene scene = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/" + name);
        const std::vector<srefl::Receiver> receivers = random_receivers(rng, scene, 1000);
        for (srefl::Method method : {srefl::Method::exact, srefl::Method::paper}) {
            const std::vector<float> gpu = srefl::ProbePass(scene, method, receivers).render();
            ASSERT_EQ(gpu.size(), receivers.size());
            std::vector<double> cpu(receivers.size());
            double peak = 0.0;
            for (size_t i = 0; i < receivers.size(); ++i) {
                cpu[i] = srefl::ref::receiver_irradiance(scene, method, receivers[i].point, receivers[i].normal);
                peak = std::max(peak, cpu[i]);
            }
            int lit = 0, edges = 0;
            double worst = 0.0;
            for (size_t i = 0; i < receivers.size(); ++i) {
                const double rel = std::string(name) == "sphere/close.json" ? 1e-3 : 1e-5;
                const double tol = rel * cpu[i] + 1e-7 * peak;
                if (std::abs(gpu[i] - cpu[i]) <= tol) {
                    lit += cpu[i] > 0.0;
                    if (cpu[i] > 1e-3 * peak) worst = std::max(worst, std::abs(gpu[i] - cpu[i]) / cpu[i]);
                    continue;
                }
                if (near_an_edge(scene, method, receivers[i])) {
                    ++edges;
                    continue;
                }
                ADD_FAILURE() << name << " " << srefl::to_string(method) << " receiver " << i << " (" << receivers[i].point.x
                              << ", " << receivers[i].point.y << ", " << receivers[i].point.z << ") gpu " << gpu[i]
                              << " cpu " << cpu[i];
            }
            std::printf("%-38s %-5s lit %4d  edge disagreements %d  worst relative (E > 1e-3 peak) %.2e\n", name,
                        srefl::to_string(method), lit, edges, worst);
            EXPECT_LT(edges, 20);
            const bool small_patch = std::string(name).rfind("sphere/", 0) == 0 && method == srefl::Method::paper;
            EXPECT_GT(lit, small_patch ? 5 : 100) << name;  // it saw light (the paper's sphere patch is small)
        }
    }
}

// A probe at y = 0 facing up is the floor map's one-sample pass (MapPassOptions::subsamples = 1:
// E at the pixel's centre), pixel by pixel, within float32 rounding (2e-6 relative: the two
// passes take positions relative to different origins, the map's centre and the probe's (0, 0)
// here; measured 1.1e-6 on sphere/zl, whose coordinates float32 does not hold), but for pixels
// on a horizontal disc's rim, where the map takes the characteristic points and the probe the
// inverse test (the same circle; float32 may put a rim point on either side).
TEST(ProbePass_GL, FloorProbesAreTheOneSampleMap) {
    SREFL_REQUIRE_CONTEXT();
    for (const char* name : kScenes) {
        const srefl::Scene scene = srefl::load_scene(std::string(SREFL_TEST_SCENES) + "/" + name);
        const srefl::FloorGrid grid{-3.0, -2.5, 3.0, 3.5, 48, 48};
        for (srefl::Method method : {srefl::Method::exact, srefl::Method::paper}) {
            srefl::MapPassOptions one;
            one.subsamples = 1;
            const srefl::Image map = srefl::MapPass(scene, method, grid, one).render();
            std::vector<srefl::Receiver> receivers;
            for (int j = 0; j < grid.height; ++j)
                for (int i = 0; i < grid.width; ++i) {
                    const glm::dvec2 xz = grid.at(i + 0.5, j + 0.5);
                    receivers.push_back({{xz.x, 0.0, xz.y}, {0.0, 1.0, 0.0}});
                }
            const std::vector<float> probe = srefl::ProbePass(scene, method, receivers).render();
            int rim = 0, lit = 0;
            for (size_t k = 0; k < probe.size(); ++k) {
                const float m = map.pixels[k];
                if (std::abs(probe[k] - m) <= 2e-6f * std::max(std::abs(m), 1e-30f)) {
                    lit += m > 0.0f;
                    continue;
                }
                if ((m > 0.0f) != (probe[k] > 0.0f) && near_an_edge(scene, method, receivers[k])) {
                    ++rim;
                    continue;
                }
                ADD_FAILURE() << name << " " << srefl::to_string(method) << " pixel " << k << " map " << m << " probe "
                              << probe[k];
            }
            EXPECT_LT(rim, 10) << name;
            if (std::string(name) != "circle/light_above.json") { EXPECT_GT(lit, 20) << name; }
        }
    }
}

}  // namespace
