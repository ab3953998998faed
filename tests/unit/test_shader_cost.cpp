// The device-independent cost (issue 15, item 3): the SPIR-V counter on a hand-assembled module
// (no tools needed), then the whole route (glslangValidator, spirv-opt) on shaders whose
// operations are known by construction, and on the exact sphere's Halley steps.
#include "bench/cost_suite.hpp"
#include "bench/shader_cost.hpp"
#include "compose/shader_compose.hpp"

#include <gtest/gtest.h>
#include <cstdlib>

namespace {

using namespace srefl;
using namespace srefl::bench;

std::uint32_t op(std::uint32_t count, std::uint32_t code) { return count << 16 | code; }

// A module the counter can read (not a valid one: no types): what it counts is known word by word.
std::vector<std::uint32_t> hand_module() {
    std::vector<std::uint32_t> w = {0x07230203, 0x00010000, 0, 100, 0};
    // OpExtInstImport %1 "GLSL.std.450" (12 characters + NUL: 4 words)
    w.insert(w.end(), {op(6, 11), 1, 0x4c534c47, 0x6474732e, 0x3035342e, 0});
    w.insert(w.end(), {op(5, 15), 4, 10, 0x6e69616d, 0});  // OpEntryPoint Fragment %10 "main"
    w.insert(w.end(), {op(5, 54), 2, 10, 0, 3});           // OpFunction %void %10 None %fn
    w.insert(w.end(), {op(2, 248), 20});                   // OpLabel %20
    w.insert(w.end(), {op(6, 12), 5, 30, 1, 31, 40});      // Sqrt
    w.insert(w.end(), {op(6, 12), 5, 31, 1, 32, 40});      // InverseSqrt
    w.insert(w.end(), {op(6, 12), 5, 32, 1, 40, 40});      // FMax: alu
    w.insert(w.end(), {op(5, 136), 5, 33, 30, 31});        // OpFDiv
    w.insert(w.end(), {op(5, 133), 5, 34, 30, 31});        // OpFMul
    w.insert(w.end(), {op(5, 87), 6, 35, 36, 37});         // OpImageSampleImplicitLod
    w.insert(w.end(), {op(3, 247), 23, 0});                // OpSelectionMerge %23
    w.insert(w.end(), {op(4, 250), 38, 21, 23});           // OpBranchConditional -> %21, %23
    w.insert(w.end(), {op(2, 248), 21});                   // %21: two more multiplies and a sqrt
    w.insert(w.end(), {op(5, 133), 5, 39, 30, 31, op(5, 133), 5, 41, 30, 31, op(6, 12), 5, 42, 1, 31, 40});
    w.insert(w.end(), {op(2, 249), 23});                   // OpBranch %23
    w.insert(w.end(), {op(2, 248), 23, op(1, 253), op(1, 56)});  // %23: OpReturn, OpFunctionEnd
    return w;
}

TEST(SpirvCost, CountsAHandAssembledModuleByClass) {
    const SpirvCost c = count_spirv(hand_module());
    EXPECT_EQ(c.functions, 1);
    EXPECT_EQ(c.all.transcendental, 4);  // 2 Sqrt, InverseSqrt, FDiv
    EXPECT_EQ(c.all.alu, 4);             // FMax, 3 FMul
    EXPECT_EQ(c.all.texture, 1);
    EXPECT_EQ(c.all.branch, 1);
    EXPECT_EQ(c.all.other, 6);  // 3 labels, OpSelectionMerge, OpBranch, OpReturn (not OpFunction/End)
    // The path through %21 holds everything; the one around it lacks its 2 FMul and 1 Sqrt.
    EXPECT_EQ(c.longest_path.counted(), c.all.counted());
    EXPECT_EQ(c.shortest_path.alu, c.all.alu - 2);
    EXPECT_EQ(c.shortest_path.transcendental, c.all.transcendental - 1);
    EXPECT_EQ(c.loops_left, 0);
}

TEST(SpirvCost, RejectsWhatIsNotAModule) {
    EXPECT_THROW(count_spirv({1, 2, 3}), std::invalid_argument);
    std::vector<std::uint32_t> w = hand_module();
    w.resize(w.size() - 1);
    w.back() = op(9, 133);  // runs past the end
    EXPECT_THROW(count_spirv(w), std::invalid_argument);
}

#define REQUIRE_SPIRV_TOOLS()                                              \
    if (const std::string missing = spirv_tools_missing(); !missing.empty()) \
    GTEST_SKIP() << missing

const char* kPrologue =
    "#version 450\n"
    "layout(location = 0) in vec4 v;\n"
    "layout(location = 0) out vec4 o;\n"
    "layout(binding = 0) uniform sampler2D t;\n";

TEST(ShaderCost, KnownOperationsOfAGlslShader) {
    REQUIRE_SPIRV_TOOLS();
    // Two square roots, one division, one inversesqrt, one texture fetch; a discard behind a test.
    const SpirvCost c = shader_cost(std::string(kPrologue) +
                                        "void main() {\n"
                                        "    if (v.w < 0.0) discard;\n"
                                        "    float a = sqrt(v.x) + sqrt(v.y);\n"
                                        "    float b = v.z / v.w * inversesqrt(v.x + v.y);\n"
                                        "    o = texture(t, v.xy) * (a + b);\n"
                                        "}\n",
                                    "frag");
    EXPECT_EQ(c.all.transcendental, 4);
    EXPECT_EQ(c.all.texture, 1);
    EXPECT_EQ(c.all.branch, 2);  // the conditional branch and OpKill
    EXPECT_GE(c.all.alu, 4);     // 2 adds, a multiply, the vector multiply, the compare
    EXPECT_EQ(c.loops_left, 0);
    EXPECT_LT(c.shortest_path.counted(), c.longest_path.counted());  // the discard's way ends early
}

TEST(ShaderCost, UnrollsALoopOfConstantCount) {
    REQUIRE_SPIRV_TOOLS();
    // Four distinct square roots once unrolled (i differs); one if the loop stayed a loop.
    const SpirvCost c = shader_cost(std::string(kPrologue) +
                                        "void main() {\n"
                                        "    float s = 0.0;\n"
                                        "    for (int i = 0; i < 4; ++i) s += sqrt(v.x + float(i));\n"
                                        "    o = vec4(s);\n"
                                        "}\n",
                                    "frag");
    EXPECT_EQ(c.loops_left, 0);
    EXPECT_EQ(c.all.transcendental, 4);
    EXPECT_EQ(c.all.branch, 0);
}

TEST(ShaderCost, ReportsWhatGlslangRejects) {
    REQUIRE_SPIRV_TOOLS();
    try {
        shader_cost("#version 450\nvoid main() { undefined_name(); }\n", "frag");
        FAIL() << "no error";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("glslangValidator failed"), std::string::npos) << e.what();
    }
}

TEST(ShaderCost, EachHalleyStepOfTheExactSphereCostsTheSame) {
    REQUIRE_SPIRV_TOOLS();
    SpirvCost by_steps[4];
    for (int steps = 1; steps <= 3; ++steps) {
        FloorVariant v;
        v.method = Method::exact, v.spheres = 1, v.subsamples = 1, v.sphere_steps = steps;
        by_steps[steps] = shader_cost(compose_floor_shader(v, FloorStage::map_fragment, Target::vk450), "frag");
    }
    EXPECT_GT(by_steps[3].all.alu, by_steps[1].all.alu);
    // The step (sphere_irradiance_exact.glsl): one division and one normalize, i.e. two
    // special-function operations, and the same ALU work every time (straight-line, unrolled).
    const InstructionMix step2 = by_steps[2].all - by_steps[1].all, step3 = by_steps[3].all - by_steps[2].all;
    EXPECT_EQ(step2.transcendental, 2);
    EXPECT_EQ(step3.transcendental, 2);
    EXPECT_EQ(step2.alu, step3.alu);
    EXPECT_EQ(step2.branch, 0);
}

}  // namespace

namespace {

using namespace srefl::bench;

// The bench's table: the empty floor's term is zero; each object adds work; the cutoff's far
// fragment pays less than the solve.
TEST(CostSuite, TermsOfTheBenchTable) {
    REQUIRE_SPIRV_TOOLS();
    const std::vector<CostRow> rows = measure_costs(cost_cases());
    ASSERT_GE(rows.size(), 8u);
    EXPECT_EQ(rows[0].term.counted(), 0);
    auto row = [&](const std::string& name) -> const CostRow& {
        for (const CostRow& r : rows)
            if (r.source.name == name) return r;
        throw std::logic_error("no row " + name);
    };
    for (const CostRow& r : rows) {
        std::printf("%-24s alu %4d trans %3d tex %2d branch %2d other %4d | term alu %4d trans %3d branch %2d | loops %d paths %d..%d\n",
                    r.source.name.c_str(), r.fragment.alu, r.fragment.transcendental, r.fragment.texture,
                    r.fragment.branch, r.fragment.other, r.term.alu, r.term.transcendental, r.term.branch,
                    r.cost.loops_left, r.cost.shortest_path.counted(), r.cost.longest_path.counted());
        if (&r != &rows[0]) {
            EXPECT_GT(r.term.counted(), 0) << r.source.name;
        }
    }
    EXPECT_GT(row("sphere_exact").term.alu, row("disc_points").term.alu);
    EXPECT_LT(row("sphere_exact_cut_off").term.counted(), row("sphere_exact_halley_1").term.counted());
    // Occlusion (issue 13) costs on top of the term it tests: the disc's a plane crossing and a
    // sphere test, the sphere's a second solve for S (more than the disc's whole test).
    const int disc_extra = row("disc_exact_occluded").term.counted() - row("disc_exact").term.counted();
    const int sphere_extra = row("sphere_exact_occluded").term.counted() - row("sphere_exact").term.counted();
    std::printf("occlusion adds: disc %d, sphere %d counted instructions\n", disc_extra, sphere_extra);
    EXPECT_GT(disc_extra, 0);
    EXPECT_GT(sphere_extra, disc_extra);
}

}  // namespace

namespace {

// Without the tools (PATH emptied): one line naming them, no rows, no numbers made up.
TEST(CostSuite, WithoutTheToolsSaysSoAndCountsNothing) {
    const char* saved = std::getenv("PATH");
    const std::string path = saved ? saved : "";
    setenv("PATH", "/nonexistent", 1);
    std::string why_not;
    const std::vector<srefl::bench::CostRow> rows = srefl::bench::bench_cost_table(why_not);
    const std::string missing = srefl::bench::spirv_tools_missing();
    EXPECT_THROW(srefl::bench::shader_cost("#version 450\nvoid main() {}\n", "frag"), std::runtime_error);
    setenv("PATH", path.c_str(), 1);
    EXPECT_TRUE(rows.empty());
    EXPECT_NE(why_not.find("glslangValidator and spirv-opt not found"), std::string::npos) << why_not;
    EXPECT_EQ(missing, why_not);
    EXPECT_EQ(why_not.find('\n'), std::string::npos);
}

}  // namespace
