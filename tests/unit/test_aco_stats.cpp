// ACO's statistics (host/vk/aco_stats, issue 25): a composed floor shader compiled by RADV's null
// device of each family the bench reports gives every figure the bench prints, positive; where
// RADV is missing the result says so. Values are the compiler's, not checked here. Skipped where
// RADV or glslangValidator is not installed.
#include "compose/shader_compose.hpp"
#include "vk/aco_stats.hpp"
#include "vk/glslang_spirv.hpp"
#include "vk/spirv_interface.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace {

using srefl::vk::AcoStats;

// The real-time floor with one exact sphere: a composed shader with a loop, uniform blocks and a branch.
srefl::FloorVariant sphere_floor() {
    srefl::FloorVariant v;
    v.spheres = 1, v.subsamples = 1, v.direct_light = true;
    return v;
}

TEST(AcoStats, EveryFamilyGivesEveryFigure) {
    if (const std::string why = srefl::vk::radv_missing(); !why.empty()) GTEST_SKIP() << why;
    const std::string vertex =
        srefl::compose_floor_shader({}, srefl::FloorStage::fullscreen_vertex, srefl::Target::vk450);
    const std::string fragment =
        srefl::compose_floor_shader(sphere_floor(), srefl::FloorStage::map_fragment, srefl::Target::vk450);
    const auto& families = srefl::vk::aco_families();
    const std::vector<std::vector<AcoStats>> stats = srefl::vk::aco_stats({{vertex, fragment}}, families);
    ASSERT_EQ(stats.size(), 1u);
    ASSERT_EQ(stats[0].size(), families.size());
    for (std::size_t f = 0; f < families.size(); ++f) {
        const std::string& family = families[f];
        const AcoStats& s = stats[0][f];
        // No glslang, or RADV's manifest without a loader: not installed, skipped.
        if (s.why_not.find("glslangValidator") != std::string::npos || s.why_not.rfind("RADV not available", 0) == 0)
            GTEST_SKIP() << s.why_not;
        ASSERT_TRUE(s.ok()) << family << ": " << s.why_not;
        EXPECT_NE(s.device.find("RADV"), std::string::npos) << s.device;
        EXPECT_GT(s.instructions, 0) << family;
        EXPECT_GT(s.vgprs, 0) << family;
        EXPECT_GT(s.subgroups_per_simd, 0) << family;
        EXPECT_GT(s.latency, 0) << family;
        EXPECT_GT(s.inverse_throughput, 0) << family;
        EXPECT_TRUE(s.subgroup_size == 32 || s.subgroup_size == 64) << family << ": " << s.subgroup_size;
    }
}

TEST(AcoStats, SaysWhyWithoutRadv) {
    setenv("SREFL_RADV_ICD", "/nonexistent/radeon_icd.json", 1);
    const AcoStats s = srefl::vk::aco_stats("", "", "navi21");
    unsetenv("SREFL_RADV_ICD");
    EXPECT_FALSE(s.ok());
    EXPECT_EQ(s.why_not.rfind("RADV not available", 0), 0u) << s.why_not;
    EXPECT_EQ(s.inverse_throughput, 0);
}

// The layout the pipeline is made with: the composed map shader's uniform blocks and its one
// vec4 output at location 0 (RGBA32F).
TEST(AcoStats, InterfaceOfAComposedShader) {
    std::vector<uint32_t> spirv;
    try {
        spirv = srefl::vk::compile_spirv(
            srefl::compose_floor_shader(sphere_floor(), srefl::FloorStage::map_fragment, srefl::Target::vk450), "frag");
    } catch (const srefl::vk::NoGlslang& e) {
        GTEST_SKIP() << e.what();
    }
    const srefl::vk::SpirvInterface i = srefl::vk::spirv_interface(spirv);
    ASSERT_FALSE(i.descriptors.empty());
    for (const srefl::vk::Descriptor& d : i.descriptors) {
        EXPECT_EQ(d.set, 0u);
        EXPECT_EQ(int(d.kind), int(srefl::vk::DescriptorKind::uniform_buffer));
    }
    ASSERT_EQ(i.output_components.size(), 1u);
    EXPECT_EQ(i.output_components[0], 4);
}

}  // namespace
