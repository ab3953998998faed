// The camera view drawn with each bounded term over its footprint (ViewSettings::footprints,
// the default of render and view) against the same irradiance target filled full-screen (a
// negative margin: every term over the whole floor): rel-L1 <= 1e-6 of the floor irradiance
// (the bound; the two differ by the interpolation of the floor point over a different
// triangle and the order of the additions, float32 rounding), and the final 8-bit frame against
// the one-pass floor (footprints off): a byte may differ by 1 where rounding crosses a step.
// The route adds terms alone, so the views here draw no shadows and unfiltered edges: with either
// the view takes the one-pass floor.
#include "../support/gl_fixture.hpp"
#include "gl/view_pass.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace {

using namespace srefl;

Scene several_objects() {
    Scene s;
    Light a, b;
    a.position = {0.1, 1, 0.05};
    b.position = {-0.6, 1.3, 0.4}, b.radius = 0.1;
    s.lights = {a, b};
    Object flat, tilted, plate, ball;
    flat.center = {0, 2, 0}, flat.radius = 0.4;
    tilted.center = {2, 2.5, -1}, tilted.radius = 0.5, tilted.normal = glm::normalize(glm::dvec3(-0.3, -1, 0.1));
    plate.type = ObjectType::polygon, plate.vertices = {{1.4, 2.2, 1}, {1, 2.2, 0.6}, {0.6, 2.2, 1}, {1, 2.2, 1.4}};
    plate.center = {1, 2.2, 1}, plate.normal = {0, 1, 0}, plate.radius = 0.4;
    ball.type = ObjectType::sphere, ball.center = {-2, 2, 1}, ball.radius = 0.4;
    s.objects = {flat, tilted, plate, ball};
    s.occlusion = false;
    s.camera.position = {0, 6, 7}, s.camera.target = {0, 0, 0};
    return s;
}

TEST(FootprintView_GL, EqualToTheFullScreenFloor) {
    SREFL_REQUIRE_CONTEXT();
    const Scene scene = several_objects();
    for (Method method : {Method::exact, Method::paper}) {
        ViewPass pass(320, 180);
        ViewSettings full;
        full.method = method, full.footprint_margin_pixels = -1.0;
        full.shadows = false, full.filtered_edges = false;
        pass.draw(scene, full);
        const std::vector<float> a = pass.read_irradiance();
        EXPECT_EQ(pass.footprint_terms(), 0);  // a negative margin: every term over the full floor
        ViewSettings drawn = full;
        drawn.footprint_margin_pixels = 1.0;
        pass.draw(scene, drawn);
        const std::vector<float> b = pass.read_irradiance();
        const std::vector<std::uint8_t> rgb = pass.read_rgb();
        const int terms = pass.footprint_terms();
        EXPECT_GE(terms, 2);  // the discs and the plate: one footprint an object
        double diff = 0.0, sum = 0.0;
        for (size_t i = 0; i < a.size(); ++i) diff += std::abs(double(b[i]) - a[i]), sum += std::abs(double(a[i]));
        ViewSettings one_pass = drawn;
        one_pass.footprints = false;
        pass.draw(scene, one_pass);
        const std::vector<std::uint8_t> rgb_one = pass.read_rgb();
        int off = 0, worst = 0;
        for (size_t i = 0; i < rgb.size(); ++i) {
            const int d = std::abs(int(rgb[i]) - int(rgb_one[i]));
            off += d > 0, worst = std::max(worst, d);
        }
        std::printf("%s: %d terms over footprints; irradiance rel-L1 %.2e; 8-bit frame vs one pass: %d of %zu bytes differ, "
                    "by at most %d\n",
                    to_string(method), terms, diff / sum, off, rgb.size(), worst);
        ASSERT_GT(sum, 0.0);
        EXPECT_LE(diff / sum, 1e-6);
        EXPECT_LE(worst, 1);
        EXPECT_LE(off, int(rgb.size() / 1000));
    }
}

}  // namespace

namespace {

TEST(FootprintView_GL, NoBoundedTermDrawsTheOnePassFloor) {
    // The exact sphere only: no footprint, no irradiance target (read_irradiance: zeros), the
    // frame the one-pass floor's.
    SREFL_REQUIRE_CONTEXT();
    Scene s = several_objects();
    s.objects = {s.objects[3]};
    ViewPass pass(160, 90);
    pass.draw(s, ViewSettings{});
    EXPECT_EQ(pass.footprint_terms(), 0);
    for (float e : pass.read_irradiance()) ASSERT_EQ(e, 0.0f);
    const std::vector<std::uint8_t> with = pass.read_rgb();
    ViewSettings off;
    off.footprints = false;
    pass.draw(s, off);
    EXPECT_EQ(pass.read_rgb(), with);
}

// Filtered edges (the view's default) read the pixel's footprint, which a term drawn alone over
// its polygon does not see: the view then draws the one-pass floor.
TEST(FootprintView_GL, FilteredEdgesTakeTheOnePassFloor) {
    SREFL_REQUIRE_CONTEXT();
    ViewPass pass(160, 90);
    ViewSettings filtered;
    filtered.shadows = false;
    pass.draw(several_objects(), filtered);
    EXPECT_EQ(pass.footprint_terms(), 0);
}

}  // namespace
