// The stability catalog on the GPU (issue 5, tests/stability/): every extreme scene's float32
// floor maps against the double-precision reference. Asserted: no NaN or Inf in any map (exact,
// paper, and exact with host culling off, so that reflectance 0 and unreachable objects are
// evaluated too), and the exact map within the case's rel-L1 bound: 1e-3 where float32 holds the
// scene (both maps share their sub-sample points, so only float32 rounding separates them), the
// measured bound where it cannot, with its cause in the catalog's bound_why (docs/stability.md).
// A case with "filter" measures the real-time pass with filtered edges against its double twin
// (stability::reference_map and gpu_map, as `srefl stability` does).
#include "../support/gl_fixture.hpp"
#include "gl/map_pass.hpp"
#include "reference/floor_map.hpp"
#include "reference/map_error.hpp"
#include "../support/stability_cases.hpp"
#include "stability/catalog.hpp"
#include "stability/report.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

using srefl::test::kStabilityCatalog;

srefl::stability::Case find_case(const std::string& name) {
    for (auto& c : srefl::stability::load_catalog(kStabilityCatalog))
        if (c.name == name) return c;
    throw std::runtime_error("no case " + name);
}

bool all_finite(const srefl::Image& m) {
    return std::all_of(m.pixels.begin(), m.pixels.end(), [](float v) { return std::isfinite(v); });
}

class Stability_GL : public ::testing::TestWithParam<std::string> {};

TEST_P(Stability_GL, NoNaNAndWithinBound) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::stability::Case c = find_case(GetParam());
    const srefl::Image cpu = srefl::stability::reference_map(c, srefl::Method::exact);
    const srefl::Image gpu = srefl::stability::gpu_map(c, srefl::Method::exact);
    ASSERT_TRUE(all_finite(gpu)) << c.name;
    const srefl::MapError e = srefl::compare_maps(gpu, cpu);
    EXPECT_LE(e.rel_l1, c.bound) << c.name << ": " << c.bound_why;
    if (c.filter) {
        // Every filter case holds an edge: the same pass unfiltered (a point sample a pixel, the
        // staircase) must be farther from the filtered twin than the filtered pass is.
        srefl::MapPassOptions one;
        one.subsamples = 1;
        const double unfiltered =
            srefl::compare_maps(srefl::MapPass(c.scene, srefl::Method::exact, c.grid, one).render(), cpu).rel_l1;
        std::printf("%s: filtered %.2e, unfiltered %.2e against the filtered twin\n", c.name.c_str(), e.rel_l1, unfiltered);
        EXPECT_LT(e.rel_l1, unfiltered) << c.name;
    }

    const srefl::Image paper = srefl::stability::gpu_map(c, srefl::Method::paper);
    EXPECT_TRUE(all_finite(paper)) << c.name << " (paper)";
    EXPECT_TRUE(all_finite(srefl::stability::gpu_map(c, srefl::Method::exact, /*cull=*/false))) << c.name << " (culling off)";
}

INSTANTIATE_TEST_SUITE_P(Catalog, Stability_GL, ::testing::ValuesIn(srefl::test::stability_case_names()), [](const auto& info) {
    std::string n = info.param;
    std::replace(n.begin(), n.end(), '-', 'm');  // gtest names: alphanumerics and _
    return n;
});
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(Stability_GL);

}  // namespace
