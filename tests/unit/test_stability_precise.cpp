// The stability catalog's long-double twin (host/stability/precise.hpp) against the double
// reference (host/reference) on ordinary scenes of the kinds and features the catalog's second
// round uses: polygons, cylinders (axis horizontal, vertical, oblique), lights with a size (the
// closed forms) and occlusion. Where both evaluate the same formula the only difference is
// rounding: double's 1.1e-16 per operation, amplified by the conditioning of the reflection point
// (a few hundred for the cylinders here), so 1e-12 relative holds with room and fails any
// formula or decision that differs (an edge test of the wrong sign, a dropped cosine, a missed
// blocker: each is >= 1e-3 of the map).
#include "floor_grid.hpp"
#include "reference/floor_map.hpp"
#include "scene_file.hpp"
#include "stability/precise.hpp"

#include <gtest/gtest.h>
#include <cmath>

namespace {

using srefl::FloorGrid;
using srefl::Scene;

// The twin against the double reference at the grid's pixel centers; the map must be lit.
srefl::stability::PointError agreement(const Scene& s, const FloorGrid& g) {
    double lit = 0.0;
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) {
            const glm::dvec2 xz = g.at(i + 0.5, j + 0.5);
            lit += double(srefl::stability::precise_irradiance(s, {xz.x, 0.0, xz.y}));
        }
    EXPECT_GT(lit, 0.0) << "a dark map proves nothing";
    const auto e = srefl::stability::double_vs_long_double(s, g);
    std::printf("    rel-L1 %.2e rel-max %.2e closed vs exact %.2e\n", e.rel_l1, e.rel_max, e.closed_vs_exact);
    return e;
}

const FloorGrid kGrid{-4.0, -4.0, 4.0, 4.0, 48, 48};

TEST(StabilityPrecise, PolygonsAgreeWithTheReference) {
    for (const char* json : {
             // A square under a light, horizontal; a tilted triangle; a hexagon lit from the side.
             R"({"light": {"position": [0.3, 1.0, 0.2]}, "objects": [{"type": "polygon",
                 "vertices": [[-0.5, 2, -0.5], [0.5, 2, -0.5], [0.5, 2, 0.5], [-0.5, 2, 0.5]]}]})",
             R"({"light": {"position": [0.1, 1.2, -0.3]}, "objects": [{"type": "polygon",
                 "vertices": [[-0.6, 1.8, -0.4], [0.7, 2.2, -0.3], [0.0, 2.1, 0.6]]}]})",
             R"({"light": {"position": [0.8, 1.0, 0.0]}, "objects": [{"type": "polygon", "vertices":
                 [[0.5, 2, 0], [0.25, 2.025, 0.433], [-0.25, 2.075, 0.433], [-0.5, 2.1, 0], [-0.25, 2.075, -0.433],
                  [0.25, 2.025, -0.433]]}]})"}) {
        const auto e = agreement(srefl::parse_scene(json), kGrid);
        EXPECT_TRUE(e.finite);
        EXPECT_LE(e.rel_l1, 1e-12) << json;  // measured ~1e-17: the same arithmetic in two widths
        EXPECT_LE(e.rel_max, 1e-12) << json;
    }
}

TEST(StabilityPrecise, CylindersAgreeWithTheReference) {
    for (const char* json : {
             R"({"light": {"position": [0.3, 1.0, 0.2]}, "objects": [{"type": "cylinder", "center": [0, 2, 0],
                 "axis": [1, 0, 0], "radius": 0.4, "height": 2}]})",
             R"({"light": {"position": [1.0, 1.5, 0.2]}, "objects": [{"type": "cylinder", "center": [0, 1.5, 0],
                 "axis": [0, 1, 0], "radius": 0.4, "height": 1.5}]})",
             R"({"light": {"position": [0.2, 0.8, 0.9]}, "objects": [{"type": "cylinder", "center": [0, 2, 0],
                 "axis": [1, 1, 0.5], "radius": 0.3, "height": 1.5}]})"}) {
        const auto e = agreement(srefl::parse_scene(json), kGrid);
        EXPECT_TRUE(e.finite);
        // The reflection point by bisection in long double against ref's solver in double:
        // measured <= 3e-15.
        EXPECT_LE(e.rel_l1, 1e-12) << json;
        EXPECT_LE(e.rel_max, 1e-12) << json;
    }
}

TEST(StabilityPrecise, SizedClosedFormsAgreeWithTheReference) {
    for (const char* json : {
             R"({"light": {"position": [0.3, 1.0, 0.2], "radius": 0.1}, "objects": [{"type": "circle",
                 "center": [0, 2, 0], "radius": 0.5}]})",
             R"({"light": {"position": [0.3, 1.0, 0.2], "radius": 0.05}, "objects": [{"type": "circle",
                 "center": [0, 2, 0], "radius": 0.5, "normal": [0.3, -1, 0]}]})",
             R"({"light": {"position": [0.3, 1.0, 0.2], "radius": 0.1}, "objects": [{"type": "polygon",
                 "vertices": [[-0.5, 2, -0.5], [0.5, 2, -0.5], [0.5, 2, 0.5], [-0.5, 2, 0.5]]}]})",
             R"({"light": {"position": [0.3, 0.8, 0.2], "radius": 0.1}, "objects": [{"type": "sphere",
                 "center": [0, 2, 0], "radius": 0.5}, {"type": "cylinder", "center": [2.5, 2, 0],
                 "axis": [0, 0, 1], "radius": 0.4, "height": 2}]})"}) {
        const auto e = agreement(srefl::parse_scene(json), FloorGrid{-4.0, -4.0, 4.0, 4.0, 24, 24});
        EXPECT_TRUE(e.finite);
        EXPECT_LE(e.rel_l1, 1e-12) << json;  // the same closed form: measured ~1e-16
        EXPECT_LE(e.rel_max, 1e-12) << json;
        // The closed form against the exact integral is the model's error, not rounding: small at
        // rho/|L - P| <= 0.1 (sized_light.hpp's table: <= 5e-4 for discs and polygons; the point
        // formula at the center for spheres, 5.5e-3 at rho/D = 0.1), and it was measured.
        EXPECT_GE(e.closed_vs_exact, 0.0) << json;
        EXPECT_LE(e.closed_vs_exact, 1e-2) << json;
    }
}

// The catalog's sized_radius_1e-7 maps the patch's inside (the exact cone is slow at its rim);
// here the rim: the closed form at rho = 1e-7 is the point formula except within ~1e-7 of the
// patch's edge (the trace's size), in double and in long double.
TEST(StabilityPrecise, TinyRadiusIsThePointLightAtTheRim) {
    Scene sized = srefl::parse_scene(R"({"light": {"position": [0.3, 1.0, 0.2], "radius": 1e-7}, "objects":
        [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})");
    Scene point = sized;
    point.lights[0].radius = 0.0;
    // The patch: center (-0.6, 0, -0.4), radius 1.5; points across its rim at 1e-4 steps.
    int differ = 0, lit = 0;
    for (int k = -500; k <= 500; ++k) {
        const double rho = 1.5 + 1e-4 * k + 3.7e-6;  // off the lattice of exact rim hits
        const glm::dvec3 F{-0.6 + rho * 0.6, 0.0, -0.4 + rho * 0.8};
        const double Ep = srefl::stability::closed_form_irradiance(point, F);
        const double Es = srefl::stability::closed_form_irradiance(sized, F);
        const double El = double(srefl::stability::precise_irradiance(sized, F));
        lit += Ep > 0.0;
        differ += std::abs(Es - Ep) > 1e-6 * Ep || std::abs(El - Ep) > 1e-6 * Ep;
    }
    EXPECT_GT(lit, 400);
    EXPECT_LT(lit, 600);
    EXPECT_EQ(differ, 0);
}

// Occlusion: a sphere in a disc's reflected beam, a disc over a cylinder's, a polygon between a
// light and a sphere. The twin drops the same terms as ref::term_blocked, and does drop some.
TEST(StabilityPrecise, OcclusionAgreesWithTheReferenceAndBlocks) {
    for (const char* json : {
             R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5},
                 {"type": "sphere", "center": [0.3, 1.0, 0.1], "radius": 0.2}]})",
             R"({"light": {"position": [0.2, 0.9, 0]}, "objects": [{"type": "cylinder", "center": [0, 2, 0],
                 "axis": [0, 0, 1], "radius": 0.4, "height": 2}, {"type": "circle", "center": [0.9, 0.8, 0.2],
                 "radius": 0.3, "normal": [0, 1, 0]}]})",
             R"({"light": {"position": [0.3, 0.6, 0]}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5},
                 {"type": "polygon", "vertices": [[0.2, 1.2, -0.3], [0.8, 1.2, -0.3], [0.8, 1.2, 0.3], [0.2, 1.2, 0.3]]}]})"}) {
        Scene s = srefl::parse_scene(json);
        const auto e = agreement(s, kGrid);
        EXPECT_TRUE(e.finite);
        EXPECT_LE(e.rel_l1, 1e-12) << json;
        double with = 0.0, without = 0.0;
        for (int j = 0; j < kGrid.height; ++j)
            for (int i = 0; i < kGrid.width; ++i) {
                const glm::dvec2 xz = kGrid.at(i + 0.5, j + 0.5);
                s.occlusion = true;
                with += double(srefl::stability::precise_irradiance(s, {xz.x, 0.0, xz.y}));
                s.occlusion = false;
                without += double(srefl::stability::precise_irradiance(s, {xz.x, 0.0, xz.y}));
            }
        EXPECT_LT(with, 0.99 * without) << "the blocker must take a visible part: " << json;
        const auto additive = srefl::stability::double_vs_long_double(s, kGrid);  // occlusion off
        EXPECT_LE(additive.rel_l1, 1e-12) << json;
    }
}

}  // namespace
