// The up-front check of the floor shader's limits (host/draw/gpu_limits.hpp) against the packers it
// stands in for: on scenes at and just past each limit, gpu_limit_error refuses exactly those whose
// blocks pack_floor_blocks refuses (the occlusion masks and block) or whose pair blocks pass the
// GL_MAX_UNIFORM_BLOCK_SIZE that gl/scene_uniforms.cpp checks, with every pair tested (the probe's
// and the camera view's draw list: the per-kind counts are then the scene's).
#include "draw/draw_list.hpp"
#include "draw/gpu_limits.hpp"
#include "draw/pack_blocks.hpp"

#include <gtest/gtest.h>
#include <array>

namespace {

using namespace srefl;

// LIGHTS lights at y = 0.5 under small mirrors of each kind at y = 2 (a grid, every light under every mirror).
Scene grid_scene(int lights, int spheres, int discs, int cylinders, int polygons) {
    Scene s;
    for (int i = 0; i < lights; ++i) s.lights.push_back({{0.01 * (i % 32), 0.5, 0.01 * (i / 32)}, 1.0});
    int n = 0;
    auto spot = [&]() { const int i = n++; return glm::dvec3(0.5 * (i % 16) - 4.0, 2.0, 0.5 * (i / 16) - 4.0); };
    auto add = [&](ObjectType type, int count) {
        for (int i = 0; i < count; ++i) {
            Object o;
            o.type = type;
            o.center = spot();
            o.radius = 0.1;
            o.normal = {0, -1, 0};
            o.axis = {1, 0, 0};
            o.height = 0.2;
            if (type == ObjectType::polygon)
                for (glm::dvec2 c : {glm::dvec2(-1, -1), glm::dvec2(1, -1), glm::dvec2(1, 1), glm::dvec2(-1, 1)})
                    o.vertices.push_back(o.center + 0.1 * glm::dvec3(c.x, 0.0, c.y));
            s.objects.push_back(o);
        }
    };
    add(ObjectType::sphere, spheres), add(ObjectType::circle, discs), add(ObjectType::cylinder, cylinders);
    add(ObjectType::polygon, polygons);
    return s;
}

// Whether the packers take the scene: its blocks pack, and its pair blocks fit max_block bytes.
bool packers_take(const Scene& scene, std::size_t max_block) {
    DrawListOptions opt;
    opt.occlusion_pairs = OcclusionPairs::every;
    const DrawList d = make_draw_list(scene, opt);
    try {
        for (const PackedBlock& b : pack_floor_blocks(d, {0, 0, 0}))
            if ((b.binding == kBindingCirclePairs || b.binding == kBindingSpherePairs) && b.bytes.size() > max_block)
                return false;
    } catch (const BlockLimitError&) {
        return false;
    }
    return true;
}

TEST(GpuLimits, RefusesExactlyWhatThePackersRefuse) {
    const std::size_t max_block = kMaxUniformBlockBytes;  // GL 3.3's guaranteed 16 KiB
    struct Case {
        const char* what;
        Scene scene;
        bool fits;
    };
    const std::vector<Case> cases = {
        {"32 spheres", grid_scene(1, 32, 0, 0, 0), true},
        {"33 spheres", grid_scene(1, 33, 0, 0, 0), false},
        {"32 discs", grid_scene(1, 0, 32, 0, 0), true},
        {"33 discs", grid_scene(1, 0, 33, 0, 0), false},
        {"32 cylinders", grid_scene(1, 0, 0, 32, 0), true},
        {"33 cylinders", grid_scene(1, 0, 0, 33, 0), false},
        {"32 polygons", grid_scene(1, 0, 0, 0, 32), true},
        {"33 polygons", grid_scene(1, 0, 0, 0, 33), false},
        {"31 x 32 terms + 32 vec4s = 1024", grid_scene(31, 32, 0, 0, 0), true},
        {"31 x 32 terms + 33 vec4s = 1025", grid_scene(31, 31, 1, 0, 0), false},
    };
    for (const Case& c : cases) {
        const std::string error = gpu_limit_error(c.scene, Method::exact, max_block);
        EXPECT_EQ(error.empty(), c.fits) << c.what << ": " << error;
        EXPECT_EQ(packers_take(c.scene, max_block), c.fits) << c.what;
        // Without occlusion, or with the paper method, none of the occlusion limits.
        Scene off = c.scene;
        off.occlusion = false;
        EXPECT_EQ(gpu_limit_error(off, Method::exact, max_block), "") << c.what;
        EXPECT_EQ(gpu_limit_error(c.scene, Method::paper, max_block), "") << c.what;
    }
}

TEST(GpuLimits, PairBlocksAgainstTheContextsBlockSize) {
    const std::size_t max_block = kMaxUniformBlockBytes;  // 512 disc pairs, 1024 sphere pairs
    // lights x discs, lights x spheres: 512 and 1024 pairs fit, one light more does not.
    for (auto [lights, spheres, discs] : {std::array<int, 3>{1024, 1, 0}, {1024, 2, 0}, {512, 0, 1}, {513, 0, 1},
                                          {256, 0, 2}, {257, 0, 2}}) {
        Scene s = grid_scene(lights, spheres, discs, 0, 0);
        s.occlusion = false;
        const std::string error = gpu_limit_error(s, Method::exact, max_block);
        EXPECT_EQ(error.empty(), lights * (spheres + discs) <= (spheres ? 1024 : 512)) << lights << " lights: " << error;
        EXPECT_EQ(error.empty(), packers_take(s, max_block)) << lights << " lights: " << error;
    }
    Scene past = grid_scene(1024, 2, 0, 0, 0);
    past.occlusion = false;
    EXPECT_EQ(gpu_limit_error(past, Method::exact, max_block),
              "objects: at most 1024 light x sphere pairs (has 1024 x 2): this OpenGL's GL_MAX_UNIFORM_BLOCK_SIZE is "
              "16384 bytes");
    EXPECT_EQ(gpu_limit_error(past, Method::exact, 0), "");  // no context: left to the pass
    EXPECT_EQ(gpu_limit_error(past, Method::splat, max_block), "");  // the GPU splat has no floor shader
}

}  // namespace
