// The camera view's prepared frame (view/prepared_view.hpp), GL-free: which parts a change
// rebuilds. Nothing moved: none; a light or an object: all; the camera: all but the rays' draw
// list; the albedo: the view block; the environment: the rays' block.
#include "view/prepared_view.hpp"

#include <gtest/gtest.h>
#include <cstring>

namespace {

using namespace srefl;

Scene one_disc() {
    Scene s;
    s.lights = {Light{}};
    s.objects = {Object{}};
    return s;
}

TEST(PreparedView, RebuildsWhatMoved) {
    const Scene scene = one_disc();
    const ViewSettings settings;
    PreparedView prepared(160, 90);
    EXPECT_EQ(prepared.update(scene, settings), unsigned(kViewPartsAll));
    for (int frame = 0; frame < 3; ++frame) EXPECT_EQ(prepared.update(scene, settings), 0u) << "a still frame";
    Scene s = scene;
    s.lights[0].position.x += 0.1;
    EXPECT_EQ(prepared.update(s, settings), unsigned(kViewPartsAll));
    s.objects[0].center.z += 0.1;
    EXPECT_EQ(prepared.update(s, settings), unsigned(kViewPartsAll));
    s.objects[0].center.z = 0.0;
    prepared.update(s, settings);
    s.objects[0].center.z = -0.0;  // equal as numbers, not as the blocks' bits
    EXPECT_EQ(prepared.update(s, settings), unsigned(kViewPartsAll)) << "-0 is not 0 bit for bit";
    s.camera.position.y += 0.25;
    EXPECT_EQ(prepared.update(s, settings), unsigned(kViewPartFloor | kViewPartViewBlock | kViewPartTraceBlock));
    s.floor_albedo = 0.5;
    EXPECT_EQ(prepared.update(s, settings), unsigned(kViewPartViewBlock));
    s.environment = {0.1, 0.1, 0.1};
    EXPECT_EQ(prepared.update(s, settings), unsigned(kViewPartTraceBlock));
    ViewSettings other = settings;
    other.filtered_edges = false;
    EXPECT_EQ(prepared.update(s, other), unsigned(kViewPartsAll));
    other.reflection_only = true;  // no rays
    EXPECT_EQ(prepared.update(s, other), unsigned(kViewPartFloor | kViewPartViewBlock));
    EXPECT_EQ(prepared.update(s, other), 0u);
    const ViewRebuilds& r = prepared.rebuilds();
    EXPECT_EQ(r.floor, 8);
    EXPECT_EQ(r.trace, 6);
}

// A camera move keeps the rays' draw list and rebuilds the rest, a light move keeps the view's
// sight where the origin and the floor quad stay: the same frame as a fresh build either way.
TEST(PreparedView, FrameMatchesAFreshBuild) {
    Scene s = one_disc();
    const ViewSettings settings;
    PreparedView kept(160, 90);
    kept.update(s, settings);
    for (int move = 0; move < 2; ++move) {
        if (move == 0) s.camera.position.x += 0.5;
        else s.lights[0].position.x += 0.05;  // the disc's rim stays farther from the origin
        kept.update(s, settings);
        PreparedView fresh(160, 90);
        fresh.update(s, settings);
        const ViewFrame &a = kept.frame(), &b = fresh.frame();
        EXPECT_EQ(std::memcmp(&a.view, &b.view, sizeof a.view), 0);
        EXPECT_EQ(a.trace_block.bytes, b.trace_block.bytes);
        EXPECT_EQ(std::memcmp(&a.sight.clip, &b.sight.clip, sizeof a.sight.clip), 0);
        ASSERT_EQ(a.sight.seen.has_value(), b.sight.seen.has_value());
        if (a.sight.seen) {
            EXPECT_EQ(std::memcmp(&*a.sight.seen, &*b.sight.seen, sizeof *a.sight.seen), 0);
        }
        EXPECT_EQ(a.sight.splits, b.sight.splits);
        EXPECT_EQ(a.floor.drawn.circles.size(), b.floor.drawn.circles.size());
        EXPECT_FALSE(a.floor.variant < b.floor.variant || b.floor.variant < a.floor.variant);
    }
}

}  // namespace
