// The driver's loop budget, measured: Mesa's llvmpipe (gallivm) gives each shader invocation one
// loop limiter of 65535, set once where main begins and decremented at the end of every loop
// iteration of every loop, nested or one after another; at 0 every loop exits. So a fragment's
// loops have 65535 iterations in all, whatever their nesting (a loop of t trips spends t + 1: its
// last pass only finds the exit), and the map pass must stay under
// that (MapPass splits its sub-samples and terms into draws: host/gl/map_budget.hpp). These
// tests pin down the rule the split relies on: where a driver has no such limit (a GPU), the
// counts are exact and the tests still pass.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"

#include <gtest/gtest.h>

namespace {

using srefl::test::eval_glsl_at_points;
using srefl::test::GlslInput;

// Counts the iterations a shader's loops run: trip counts come from in0 so that the compiler can
// neither unroll nor fold them.
const char* kCounters =
    "float nested(int n, int m) {\n"
    "    float c = 0.0;\n"
    "    for (int i = 0; i < n; ++i) for (int j = 0; j < m; ++j) c += 1.0;\n"
    "    return c;\n"
    "}\n"
    "float one_after_another(int n, int m) {\n"
    "    float c = 0.0;\n"
    "    for (int i = 0; i < n; ++i) c += 1.0;\n"
    "    for (int j = 0; j < m; ++j) c += 1.0;\n"
    "    return c;\n"
    "}\n";

float run(const char* call, int n, int m) {
    const GlslInput in{glm::vec4(float(n), float(m), 0.0f, 0.0f), glm::vec4(0.0f), glm::vec4(0.0f), glm::vec4(0.0f)};
    return eval_glsl_at_points(call, {}, {in}, "", kCounters).at(0).x;
}

bool driver_limits_loops() {
    return run("nested(int(in0.x), int(in0.y))", 300, 300) < 90000.0f;
}

TEST(DriverLoopLimit_GL, EveryLoopOfAnInvocationSharesOneBudget) {
    SREFL_REQUIRE_CONTEXT();
    if (!driver_limits_loops()) {
        EXPECT_EQ(run("nested(int(in0.x), int(in0.y))", 300, 300), 90000.0f);
        GTEST_SKIP() << "this driver runs 300 x 300 nested iterations in full: no loop budget to measure";
    }
    // Under the budget every count is exact.
    EXPECT_EQ(run("nested(int(in0.x), int(in0.y))", 100, 600), 60000.0f);
    EXPECT_EQ(run("one_after_another(int(in0.x), int(in0.y))", 30000, 30000), 60000.0f);
    // Over it: nested loops lose the inner work (300 outer trips of 301 passes each) ...
    EXPECT_LT(run("nested(int(in0.x), int(in0.y))", 300, 300), 65535.0f);
    // ... and so do loops one after another: the second loop gets what the first left, 65535
    // less the first's 40001 passes.
    EXPECT_EQ(run("one_after_another(int(in0.x), int(in0.y))", 40000, 40000), 40000.0f + 25534.0f);
}

}  // namespace
