// The camera view's prepared frame (view/prepared_view.hpp) on GL: a frame where nothing moved
// rebuilds nothing (the pass's rebuild counters over 3 still frames), and a frame after a move
// draws bit for bit what a fresh pass draws for the moved scene (the parts kept from before
// equal what a full build makes).
#include "../support/gl_fixture.hpp"
#include "gl/view_pass.hpp"

#include <gtest/gtest.h>
#include <functional>
#include <string>
#include <vector>

namespace {

using namespace srefl;

// A disc, a plate and a sphere under a point light and a sized one: the flat kinds' footprints,
// the sized light's sphere tables, shadows.
Scene several_objects() {
    Scene s;
    Light a, b;
    a.position = {0.1, 1, 0.05};
    b.position = {-0.6, 1.3, 0.4}, b.radius = 0.1;
    s.lights = {a, b};
    Object flat, plate, ball;
    flat.center = {0, 2, 0}, flat.radius = 0.4;
    plate.type = ObjectType::polygon, plate.vertices = {{1.4, 2.2, 1}, {1, 2.2, 0.6}, {0.6, 2.2, 1}, {1, 2.2, 1.4}};
    plate.center = {1, 2.2, 1}, plate.normal = {0, 1, 0}, plate.radius = 0.4;
    ball.type = ObjectType::sphere, ball.center = {-2, 2, 1}, ball.radius = 0.4;
    s.objects = {flat, plate, ball};
    s.camera.position = {0, 6, 7}, s.camera.target = {0, 0, 0};
    return s;
}

// render's settings (small sphere tables, to fill fast), and the footprint route's (no shadows,
// no occlusion, unfiltered edges).
std::vector<ViewSettings> settings_cases() {
    ViewSettings render;
    render.sized_sphere_table = 32;
    ViewSettings footprints = render;
    footprints.shadows = false, footprints.filtered_edges = false;
    return {render, footprints};
}

Scene for_settings(Scene s, const ViewSettings& settings) {
    if (!settings.shadows) s.occlusion = false;
    return s;
}

constexpr int kW = 160, kH = 90;

TEST(PreparedView_GL, StillFramesRebuildNothing) {
    SREFL_REQUIRE_CONTEXT();
    for (const ViewSettings& settings : settings_cases()) {
        const Scene scene = for_settings(several_objects(), settings);
        ViewPass pass(kW, kH);
        pass.draw(scene, settings);
        const ViewRebuilds first = pass.rebuilds();
        EXPECT_EQ(first.floor, 1);
        EXPECT_EQ(first.trace, 1);
        const int fills = pass.sphere_table_fills();
        EXPECT_EQ(fills, 1);
        for (int frame = 0; frame < 3; ++frame) {
            pass.draw(scene, settings);
            const ViewRebuilds r = pass.rebuilds();
            EXPECT_EQ(r.floor, first.floor) << "a still frame rebuilt the floor";
            EXPECT_EQ(r.view_block, first.view_block) << "a still frame rebuilt the view block";
            EXPECT_EQ(r.trace, first.trace) << "a still frame rebuilt the rays";
            EXPECT_EQ(r.trace_block, first.trace_block) << "a still frame rebuilt the rays' block";
        }
        Scene moved = scene;
        moved.lights[0].position.x += 0.1;
        pass.draw(moved, settings);
        EXPECT_EQ(pass.rebuilds().floor, first.floor + 1);
        EXPECT_EQ(pass.rebuilds().trace, first.trace + 1);
        EXPECT_EQ(pass.sphere_table_fills(), fills + 1);  // the light moved: the tables again
        moved.camera.position.x += 0.25;
        pass.draw(moved, settings);
        EXPECT_EQ(pass.rebuilds().floor, first.floor + 2);     // culled by the floor it sees
        EXPECT_EQ(pass.rebuilds().trace, first.trace + 1);     // the rays' draw list kept
        EXPECT_EQ(pass.rebuilds().trace_block, first.trace_block + 2);
        EXPECT_EQ(pass.sphere_table_fills(), fills + 1);  // the tables do not depend on the camera
    }
}

TEST(PreparedView_GL, MovedFrameEqualsAFreshPass) {
    SREFL_REQUIRE_CONTEXT();
    // One move after another, each frame of the kept pass against a fresh pass's.
    const std::vector<std::pair<const char*, std::function<void(Scene&)>>> moves = {
        {"a light and the sized light's radius", [](Scene& s) { s.lights[0].position += glm::dvec3(0.1, -0.1, 0.05), s.lights[1].radius = 0.12; }},
        {"the disc and the sphere", [](Scene& s) { s.objects[0].center.x += 0.2, s.objects[2].center.z -= 0.1; }},
        {"the camera", [](Scene& s) { s.camera.position += glm::dvec3(0.5, -0.25, 0.25), s.camera.target.x += 0.3; }},
        {"the albedo and the environment", [](Scene& s) { s.floor_albedo = 0.5, s.environment = {0.1, 0.2, 0.3}; }},
    };
    for (const ViewSettings& settings : settings_cases()) {
        Scene scene = for_settings(several_objects(), settings);
        ViewPass kept(kW, kH);
        kept.draw(scene, settings);
        kept.draw(scene, settings);
        for (const auto& [name, move] : moves) {
            move(scene);
            kept.draw(scene, settings);
            ViewPass fresh(kW, kH);
            fresh.draw(scene, settings);
            EXPECT_TRUE(kept.read_rgb() == fresh.read_rgb())
                << name << " moved, " << (settings.shadows ? "render's settings" : "footprints")
                << ": the kept pass differs from a fresh one";
        }
    }
}

}  // namespace
