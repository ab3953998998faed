// The stability catalog on the CPU (issue 5, tests/stability/): the double reference against an
// independent long-double evaluation, no NaN/Inf in any reference map, and the paper's literal
// forms against the stable ones (the circle's forward and inverse tests; the sphere's tangent
// slopes against the vector form). The GPU's float32 maps: tests/gl/test_stability_GL.cpp.
#include "../support/stability_cases.hpp"
#include "stability/catalog.hpp"
#include "stability/filtered_map.hpp"
#include "stability/report.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <cstdio>
#include <set>
#include <utility>

namespace {

using srefl::stability::Case;
using srefl::stability::CaseResult;

using srefl::test::kStabilityCatalog;

Case find_case(const std::string& name) {
    for (auto& c : srefl::stability::load_catalog(kStabilityCatalog))
        if (c.name == name) return c;
    throw std::runtime_error("no case " + name);
}

TEST(StabilityCatalog, CatalogLoadsAndCoversTheIssue) {
    const auto cases = srefl::stability::load_catalog(kStabilityCatalog);
    std::set<std::string> names;
    for (const auto& c : cases) {
        EXPECT_TRUE(names.insert(c.name).second) << "duplicate " << c.name;
        EXPECT_GT(c.bound, 0.0) << c.name;
    }
    // The kinds issue 5 asks for, by name.
    for (const char* n : {"circle_h1e-2_edge", "circle_h1e-7_edge", "circle_h1e-7_near", "circle_floor_level_1e-30",
                          "sphere_floor_level_1e-30", "circle_offset_1e6", "sphere_offset_1e6", "circle_scale_1e-4",
                          "circle_scale_1e4", "sphere_scale_1e-4", "sphere_scale_1e4", "circle_grazing_1e4",
                          "sphere_grazing_1e4", "sphere_touching_below", "sphere_touching_side", "sphere_xl_eq_r",
                          "sphere_collinear", "reflectance_0", "tilted_edge_on",
                          // The second round: lights with a size (issue 11), polygons and cylinders (12),
                          // blockers that graze a path (13).
                          "sized_radius_1e-7", "sized_touching_plane", "sized_huge_under", "polygon_sliver_1e3",
                          "polygon_nearly_degenerate", "polygon_16gon", "polygon_offset_1e6", "polygon_grazing_1e4",
                          "polygon_h1e-6_edge", "polygon_nearly_edge_on", "cylinder_axis_vertical",
                          "cylinder_axis_horizontal", "cylinder_axis_oblique", "cylinder_axis_almost_vertical",
                          "cylinder_light_touching_side", "cylinder_far_out", "cylinder_offset_1e6",
                          "occlusion_sphere_tangent", "occlusion_disc_edge", "occlusion_sphere_tangent_1e-9",
                          "occlusion_sphere_shadow_edge", "occlusion_disc_blocker_rim",
                          // The filtered edge's stiff spots (issue 11 item 3): "filter" cases.
                          "filter_fine_2048", "filter_fine_edge_1e-5", "filter_footprint_over_disc",
                          "filter_tilted_near_edge_on_1e-4", "filter_disc_nearly_vertical",
                          "filter_sized_radius_1e-7", "filter_offset_1e4", "filter_offset_1e6"})
        EXPECT_TRUE(names.count(n)) << "missing case " << n;
}

// The catalog's "filter" field: a boolean, named in the message when it is not.
TEST(StabilityCatalog, FilterFieldIsABoolean) {
    const auto load = [](const std::string&) {
        return srefl::parse_scene(
            R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})");
    };
    const std::string head = R"({"cases": [{"name": "a", "what": "w", "scene": "s.json", "extent": [-1, -1, 1, 1],
                                  "size": [8, 8], "bound": 1e-3, "bound_why": "y")";
    EXPECT_TRUE(srefl::stability::parse_catalog(head + R"(, "filter": true}]})", "c.json", load).at(0).filter);
    EXPECT_FALSE(srefl::stability::parse_catalog(head + "}]}", "c.json", load).at(0).filter);
    try {
        srefl::stability::parse_catalog(head + R"(, "filter": 1}]})", "c.json", load);
        FAIL() << "filter: 1 accepted";
    } catch (const srefl::SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("c.json: cases[0].filter: must be true or false"), std::string::npos) << e.what();
    }
}

// The filter cases' double twin (stability/filtered_map.hpp) is the real-time pass's filtered edge:
// against the floor map's pixel means (exact coverage) its whole-map error is that of the filter's
// chord profile at the edge pixels (tests/gl/test_filtered_edge.cpp: ~2 % of the edge pixels, 1e-4
// of the map at 256^2), while point samples at the same centers (the unfiltered pass) are off by
// ~50 % of the edge pixels, ~5e-3 of the map at 128^2. A twin without the footprint is the
// latter; one with the footprint's size wrong by 2x misses the edge's mean by ~10 %.
TEST(StabilityFilteredTwin, MatchesThePixelMeansAtTheEdge) {
    const srefl::FloorGrid grid{-1.5, -1.7, 1.5, 1.3, 128, 128};
    for (const auto& [json, method] : {std::pair<const char*, srefl::Method>{
                                           R"({"light": {"position": [0.4, 1.2, 0.3]}, "objects": [{"type": "circle", "center": [0.2, 2, -0.1], "radius": 0.5}]})",
                                           srefl::Method::exact},
                                       {R"({"light": {"position": [0.3, 1.0, 0.2]}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
                                        srefl::Method::paper}}) {
        const srefl::Scene scene = srefl::parse_scene(json);
        const srefl::Image means = srefl::ref::floor_map(scene, method, grid);
        const srefl::Image twin = srefl::stability::filtered_map(scene, method, grid);
        srefl::Image points(grid.width, grid.height);
        for (int j = 0; j < grid.height; ++j)
            for (int i = 0; i < grid.width; ++i) {
                const glm::dvec2 xz = grid.at(i + 0.5, j + 0.5);
                points.at(i, j) = float(srefl::ref::floor_irradiance(scene, method, {xz.x, 0.0, xz.y}));
            }
        const double filtered = srefl::compare_maps(twin, means).rel_l1, unfiltered = srefl::compare_maps(points, means).rel_l1;
        std::printf("filtered twin %.2e, point samples %.2e against the pixel means\n", filtered, unfiltered);
        EXPECT_GT(unfiltered, 2e-3) << json;
        EXPECT_LT(filtered, 0.15 * unfiltered) << json;
    }
}

class Stability : public ::testing::TestWithParam<std::string> {};

TEST_P(Stability, ReferenceIsFiniteAndAgreesWithLongDouble) {
    const Case c = find_case(GetParam());
    const CaseResult r = srefl::stability::run_case(c, /*gpu=*/false);
    EXPECT_TRUE(r.ref_finite) << c.name;
    EXPECT_TRUE(r.long_double.finite) << c.name;
    // The double reference is the truth the GPU is held to, so it must be right to far better
    // than 1e-3. Measured <= 5e-14 (the light 1e-6 r from a sphere's side, where the reflection
    // point's angle is conditioned ~1/sqrt(D - r)); 1e-11 leaves room and still fails any real bug.
    EXPECT_LE(r.long_double.rel_l1, 1e-11) << c.name;
    // A light of radius 1e-7 is the point light (Case::point_bound), and pass() holds every check.
    if (c.point_bound > 0.0) { EXPECT_LE(r.vs_point, c.point_bound) << c.name; }
    // Not where a light has a size (paper: the closed form; exact: the cone's integral) or where
    // objects may block each other (the paper's model is additive).
    const bool may_block = c.scene.occlusion && c.scene.objects.size() > 1;
    if (r.circle && !r.sphere && !r.polygon && !r.cylinder && !r.sized && !may_block) {
        // The paper's forward form (eq. 2-3) in double against the inverse: equal in exact
        // arithmetic, and double holds every catalog case (h/d >= 1e-7: h keeps 30 bits).
        // Measured 0: not one of the ~1e5 sub-samples differs.
        EXPECT_LE(r.cpu_paper.rel_l1, 1e-9) << c.name;
    }
}

TEST_P(Stability, SphereTangentVectorFormHoldsEverywhere) {
    const Case c = find_case(GetParam());
    for (const srefl::Object& o : c.scene.objects) {
        if (o.type != srefl::ObjectType::sphere) continue;
        const auto t = srefl::stability::tangent_forms(c.scene.lights.front().position, o.center, o.radius);
        // A few ULP of the coordinates: measured <= 3.1e-14 (the light touching the sphere).
        EXPECT_LE(t.vectors, 1e-13) << c.name;
    }
}

INSTANTIATE_TEST_SUITE_P(Catalog, Stability, ::testing::ValuesIn(srefl::test::stability_case_names()), [](const auto& info) {
    std::string n = info.param;
    std::replace(n.begin(), n.end(), '-', 'm');
    return n;
});
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Stability);

// The paper's slopes break where the vector form does not (docs/physics.md errata).
TEST(StabilityTangents, SlopeFormsBreakAtTheVerticalTangent) {
    // |xl| = r exactly: one tangent is vertical; both slope forms give no point for it.
    const auto at_r = srefl::stability::tangent_forms({0.5, 1.0, 0.0}, {0.0, 2.0, 0.0}, 0.5);
    EXPECT_TRUE(std::isinf(at_r.slopes));
    EXPECT_TRUE(std::isinf(at_r.paper_slopes));
    EXPECT_LE(at_r.vectors, 1e-15);
    // Near it, the corrected slopes lose digits (cancellation in X^2 - r^2), the vectors do not.
    const auto near_r = srefl::stability::tangent_forms({0.5 + 1e-9, 1.0, 0.0}, {0.0, 2.0, 0.0}, 0.5);
    EXPECT_GT(near_r.slopes, 1e3 * near_r.vectors + 1e-14);
    EXPECT_LE(near_r.vectors, 1e-15);
    // Eq. 8 as printed drops the X Y term: right on the axis (X = 0), wrong beside it.
    EXPECT_LE(srefl::stability::tangent_forms({0.0, 1.0, 0.0}, {0.0, 2.0, 0.0}, 0.5).paper_slopes, 1e-14);
    EXPECT_GT(srefl::stability::tangent_forms({0.3, 0.8, 0.0}, {0.0, 2.0, 0.0}, 0.5).paper_slopes, 0.1);
}

// The circle's per-fragment tests in float32, as the shader runs them: both inherit the rounding
// of yl and d (h = d - yl keeps fewer bits as h/d falls), so both degrade at the patch's far edge
// alike; where the extent is far from the disc the inverse test also cancels F - P against
// s (L' - F). Under the disc (the near extent) both are exact even at h/d = 1e-7.
TEST(StabilityCircleFloat32, BothFormsDegradeWithHAtTheFarEdgeOnly) {
    auto cov = [](const char* name) {
        const Case c = find_case(name);
        return srefl::stability::circle_coverage_float32(c.scene, c.grid);
    };
    const auto h2 = cov("circle_h1e-2_edge"), h7 = cov("circle_h1e-7_edge"), near = cov("circle_h1e-7_near");
    EXPECT_LE(h2.forward, 1e-4);
    EXPECT_LE(h2.inverse, 1e-4);
    EXPECT_GT(h7.forward, 0.05);  // float32 cannot hold h/d = 1e-7 (measured 0.30 and 0.40)
    EXPECT_GT(h7.inverse, 0.05);
    EXPECT_EQ(near.forward, 0.0);
    EXPECT_EQ(near.inverse, 0.0);
    const auto far = cov("circle_grazing_1e4");
    EXPECT_GT(far.inverse, far.forward);  // measured 6.9e-3 against 3.8e-3
}

}  // namespace
