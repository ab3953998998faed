// The camera view culls reflection terms by the floor it sees (issue 6): the visible-floor box
// holds every floor point the frustum shows and leaves out what is behind the camera.
#include "view/view_geometry.hpp"

#include <gtest/gtest.h>
#include <random>

namespace {

TEST(ViewCulling, VisibleFloorHoldsWhatTheCameraSees) {
    srefl::Camera camera;  // (0, 4, 8) looking at the origin, 45 degrees
    const glm::dmat4 clip = srefl::view_clip_matrix(camera, {0, 0, 0}, 960, 540);
    const auto box = srefl::visible_floor(clip, 60.0);
    ASSERT_TRUE(box.has_value());
    // Every grid-free random floor point inside the frustum is inside the box.
    std::mt19937_64 rng(29);
    std::uniform_real_distribution<double> u(-60, 60);
    int seen = 0;
    for (int k = 0; k < 100000; ++k) {
        const double x = u(rng), z = u(rng);
        const glm::dvec4 p = clip * glm::dvec4(x, 0, z, 1);
        if (!(p.w > 0) || std::abs(p.x) > p.w || std::abs(p.y) > p.w || std::abs(p.z) > p.w) continue;
        ++seen;
        ASSERT_TRUE(x >= box->x0 && x <= box->x1 && z >= box->z0 && z <= box->z1) << x << " " << z;
    }
    EXPECT_GT(seen, 1000);
    EXPECT_GT(box->z0, 8.0 - 60.0);  // it does leave something out: the floor behind the camera
    EXPECT_LT(box->z1, 8.0);
}

TEST(ViewCulling, NoFloorInViewCullsNothingByView) {
    srefl::Camera camera;
    camera.position = {0, 4, 8};
    camera.target = {0, 100, 7.9};  // looking up: no floor in the frustum, too little to tell
    EXPECT_FALSE(srefl::visible_floor(srefl::view_clip_matrix(camera, {0, 0, 0}, 960, 540), 60.0).has_value());
}

}  // namespace
