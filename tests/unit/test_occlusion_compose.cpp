// Objects that block each other, composed per pair (docs/physics.md "Occlusion"): the floor and
// probe shaders compile in the segment tests of the (term, blocker) pairs the host's
// blocker_may_meet_term allows, only the blocker kinds that appear in some pair, and the
// reflection points of the mirror kinds whose terms have a blocker; a scene whose objects cannot
// block each other, occlusion off or the paper's method compile none of it. Checked on the
// composed text (case-insensitively, comments included), as tests/unit/test_shader_compose.cpp
// does for the kinds.
#include "draw/draw_list.hpp"
#include "draw/pack_blocks.hpp"
#include "compose/shader_compose.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cctype>
#include <string>

namespace {

using namespace srefl;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

Scene load(const std::string& name) { return load_scene(std::string(SREFL_TEST_SCENES) + "/occlusion/" + name + ".json"); }

FloorVariant variant(const Scene& scene, Method method, const FloorGrid& grid,
                     OcclusionPairs pairs = OcclusionPairs::decided) {
    DrawListOptions o;
    o.method = method;
    o.extent = &grid;
    o.occlusion_pairs = pairs;
    return variant_of(make_draw_list(scene, o), method);
}

const Target kTargets[] = {Target::gl330, Target::es300, Target::vk450};
const FloorStage kStages[] = {FloorStage::map_fragment, FloorStage::view_fragment};

// No possible blocking, occlusion off, the paper: no word of it in any stage or target.
TEST(OcclusionCompose, NoBlockingCompilesNoOcclusionCode) {
    const FloorGrid grid{-4, -4, 4, 4, 64, 64};
    Scene apart = load("apart");
    ASSERT_TRUE(apart.occlusion);
    Scene off = load("sphere_under_disc_beam");
    off.occlusion = false;
    const Scene on = load("sphere_under_disc_beam");
    const struct {
        const char* what;
        FloorVariant v;
    } cases[] = {{"apart", variant(apart, Method::exact, grid)},
                 {"occlusion off", variant(off, Method::exact, grid)},
                 {"paper", variant(on, Method::paper, grid)}};
    for (const auto& c : cases) {
        EXPECT_EQ(c.v.occlusion_mirrors, 0) << c.what;
        for (Target t : kTargets)
            for (FloorStage st : kStages) {
                const std::string s = lower(compose_floor_shader(c.v, st, t));
                for (const char* word : {"occlu", "blocker", "blocking", "segment_meets", "reflection_point", "srefl_floor_unblocked"})
                    EXPECT_EQ(s.find(word), std::string::npos) << c.what << ": " << word << " in " << to_string(t);
            }
        const std::string probe = lower(compose_probe_shader(c.v, Target::gl330, 1));
        EXPECT_EQ(probe.find("occlu"), std::string::npos) << c.what;
        EXPECT_EQ(probe.find("segment_meets"), std::string::npos) << c.what;
    }
    // And no block of it.
    DrawListOptions o;
    o.extent = &grid;
    for (const PackedBlock& b : pack_floor_blocks(make_draw_list(apart, o), {0, 0, 0}))
        EXPECT_NE(b.binding, kBindingOcclusion);
}

// A sphere under a disc's reflected beam: the sphere may block the disc's light, the disc (above
// the light) cannot block the sphere's. So the discs' loop finds S and the spheres' test is in;
// no disc test, no sphere reflection point. With every pair compiled in, both are.
TEST(OcclusionCompose, OnlyThePairsThatMayBlock) {
    const FloorGrid grid{-3, -3, 3, 3, 64, 64};
    const FloorVariant v = variant(load("sphere_under_disc_beam"), Method::exact, grid);
    ASSERT_GT(v.occlusion_mirrors, 0);
    EXPECT_TRUE(v.tested[0]);
    EXPECT_FALSE(v.tested[1]);
    EXPECT_EQ(v.blockers[0], 0);
    EXPECT_EQ(v.blockers[1], 1);
    for (Target t : kTargets)
        for (FloorStage st : kStages) {
            const std::string s = compose_floor_shader(v, st, t);
            EXPECT_NE(s.find("bool srefl_blocked_by_spheres("), std::string::npos) << to_string(t);
            EXPECT_NE(s.find("bool srefl_segment_meets_sphere("), std::string::npos);
            EXPECT_NE(s.find("vec4 srefl_mirror_reflection_point("), std::string::npos);
            EXPECT_EQ(s.find("srefl_blocked_by_circles"), std::string::npos);
            EXPECT_EQ(s.find("srefl_segment_meets_disc"), std::string::npos);
            EXPECT_EQ(s.find("srefl_sphere_reflection_point"), std::string::npos);
            EXPECT_NE(s.find("#define SREFL_HOST_SPHERE_UNBLOCKED(F, L, light, k, e) (e)"), std::string::npos);
        }
    const FloorVariant all = variant(load("sphere_under_disc_beam"), Method::exact, grid, OcclusionPairs::every);
    EXPECT_TRUE(all.tested[0] && all.tested[1]);
    const std::string s = compose_floor_shader(all, FloorStage::map_fragment, Target::gl330);
    EXPECT_NE(s.find("bool srefl_blocked_by_circles("), std::string::npos);
    EXPECT_NE(s.find("vec4 srefl_sphere_reflection_point("), std::string::npos);
}

// Kinds that neither block nor are blocked stay out, even with occlusion compiled in: a polygon
// over a cylinder names no circle, and no disc or sphere code (the cylinder's solver is the sphere's and
// says so in its comments).
TEST(OcclusionCompose, NoWordOfAbsentKinds) {
    const FloorGrid grid{-3, -3, 3, 3, 64, 64};
    const FloorVariant v = variant(load("polygon_over_cylinder"), Method::exact, grid, OcclusionPairs::every);
    ASSERT_GT(v.occlusion_mirrors, 0);
    for (Target t : kTargets) {
        const std::string s = lower(compose_floor_shader(v, FloorStage::map_fragment, t));
        EXPECT_EQ(s.find("circle"), std::string::npos) << to_string(t);
        EXPECT_EQ(s.find("meets_disc"), std::string::npos) << to_string(t);
        EXPECT_EQ(s.find("by_spheres"), std::string::npos) << to_string(t);
        EXPECT_EQ(s.find("meets_sphere"), std::string::npos) << to_string(t);
        EXPECT_EQ(s.find("sphere_reflection_point"), std::string::npos) << to_string(t);
        EXPECT_NE(s.find("srefl_blocked_by_polygons("), std::string::npos);
        EXPECT_NE(s.find("srefl_blocked_by_cylinders("), std::string::npos);
    }
}

// The block's bytes are what its layout says (masks, then the blockers), and a blocker the draw
// list culled (a disc lit from above reflects no light onto the floor) is still in it.
TEST(OcclusionCompose, CulledBlockersAreInTheBlock) {
    Scene s;
    s.lights = {{{0.0, 1.0, 0.0}, 1.0}};
    Object ball;
    ball.type = ObjectType::sphere;
    ball.center = {1.0, 1.2, 0.0};
    ball.radius = 0.35;
    Object plate;
    plate.type = ObjectType::circle;
    plate.center = {1.7, 0.6, 0.1};
    plate.normal = {0.0, 1.0, 0.0};
    plate.radius = 0.5;
    s.objects = {ball, plate};
    const FloorGrid grid{-3, -3, 5, 3, 64, 64};
    DrawListOptions o;
    o.extent = &grid;
    const DrawList d = make_draw_list(s, o);
    EXPECT_TRUE(d.circles.empty());  // culled: it lights no floor
    ASSERT_EQ(d.spheres.size(), 1u);
    ASSERT_EQ(d.occlusion.blockers[0].size(), 1u);
    ASSERT_EQ(d.occlusion.masks.size(), 1u);
    EXPECT_EQ(d.occlusion.masks[0][0], 1u);
    const BlockCounts c = block_counts(d);
    for (const PackedBlock& b : pack_floor_blocks(d, {0, 0, 0}))
        if (b.binding == kBindingOcclusion) {
            const auto layouts = floor_block_layouts(c);
            const auto it = std::find_if(layouts.begin(), layouts.end(), [](const BlockLayout& l) { return l.binding == kBindingOcclusion; });
            ASSERT_NE(it, layouts.end());
            EXPECT_EQ(b.bytes.size(), it->size);
            float disc[4];
            std::copy(b.bytes.begin() + 16, b.bytes.begin() + 32, reinterpret_cast<unsigned char*>(disc));
            EXPECT_EQ(disc[0], 1.7f);
            EXPECT_EQ(disc[3], 0.5f);
        }
}

}  // namespace
