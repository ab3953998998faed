// The host emulates the GPU's float32 by rounding doubles, double(float(x)) (the float guard, the
// view's floor quad, the tests' fl()). GCC 12.2's SLP vectorizer at -O2 and above drops that
// rounding where it vectorizes two of them: a struct of three doubles rounded member by member
// came back with only its last member rounded, and so did glm::dvec3(glm::vec3(v)). CMakeLists.txt
// turns that pass off (-fno-tree-slp-vectorize); these tests fail where it is on.
#include <gtest/gtest.h>
#include <glm/vec3.hpp>

namespace {

struct Three {
    double a, b, c;
};

__attribute__((noinline)) Three rounded(const Three& s) {
    return {double(float(s.a)), double(float(s.b)), double(float(s.c))};
}

__attribute__((noinline)) glm::dvec3 rounded(const glm::dvec3& v) { return glm::dvec3(glm::vec3(v)); }

// Run-time inputs: constants would be folded before the vectorizer runs, and rounded right.
volatile double kInputs[3] = {0.4, 0.45, 0.1};

TEST(Float32Rounding, EveryMemberIsRounded) {
    const Three t = rounded(Three{kInputs[0], kInputs[1], kInputs[2]});
    // 0.4f = 0.4000000059604645, 0.45f = 0.44999998807907104, 0.1f = 0.10000000149011612.
    EXPECT_EQ(t.a, 0.4000000059604644775390625);
    EXPECT_EQ(t.b, 0.449999988079071044921875);
    EXPECT_EQ(t.c, 0.100000001490116119384765625);
    const glm::dvec3 v = rounded(glm::dvec3(kInputs[0], kInputs[1], kInputs[2]));
    EXPECT_EQ(v.x, t.a);
    EXPECT_EQ(v.y, t.b);
    EXPECT_EQ(v.z, t.c);
}

}  // namespace
