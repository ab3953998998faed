// docs/interface.md against host/shader_interface.hpp: each block row of the doc's table names a
// block of the header with the header's binding and size, every block and member of the header
// has its row, and every binding define is named. Fails when either side changes alone.
#include "shader_interface.hpp"

#include <gtest/gtest.h>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string read_doc() {
    std::ifstream in(std::string(SREFL_TEST_SCENES) + "/../../docs/interface.md");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::string> cells(const std::string& row) {
    std::vector<std::string> out;
    std::stringstream s(row);
    std::string cell;
    std::getline(s, cell, '|');  // before the first bar
    while (std::getline(s, cell, '|')) {
        const size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
        out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    return out;
}

// The size formula of the doc ("16 N_L", "32 N_L N_H", "96") evaluated at the counts.
// A sum of such terms: "16 N_T + 16 N_B".
size_t size_formula(const std::string& f, const srefl::BlockCounts& c) {
    const size_t plus = f.find(" + ");
    if (plus != std::string::npos) return size_formula(f.substr(0, plus), c) + size_formula(f.substr(plus + 3), c);
    std::stringstream s(f);
    size_t value = 0;
    s >> value;
    std::string factor;
    while (s >> factor) {
        const std::map<std::string, int> n{{"N_L", c.lights},   {"N_C", c.circles},  {"N_H", c.horizontal_circles},
                                           {"N_S", c.spheres},  {"N_P", c.polygons}, {"N_Y", c.cylinders}, {"N_K", c.cones},
                                           {"N_T", c.occlusion_terms}, {"N_B", c.blocker_vec4s},
                                           {"N_F", c.fresnel_objects}};
        EXPECT_TRUE(n.count(factor)) << "unknown count " << factor << " in " << f;
        value *= n.count(factor) ? size_t(n.at(factor)) : 0;
    }
    return value;
}

TEST(InterfaceDoc, BlockTableMatchesTheHeader) {
    const std::string doc = read_doc();
    ASSERT_FALSE(doc.empty()) << "docs/interface.md not found";
    srefl::BlockCounts counts{3, 5, 2, 4, 2, true, 3};
    counts.sized_lights = true;  // a light with a size: every block declared
    counts.occlusion_terms = 7;  // and objects that block each other
    counts.blocker_vec4s = 5;
    counts.cones = 2;
    counts.fresnel_objects = 6;  // and objects with Fresnel
    std::vector<srefl::BlockLayout> layouts = srefl::floor_block_layouts(counts);
    layouts.push_back(srefl::grid_block_layout());
    layouts.push_back(srefl::view_block_layout());
    layouts.push_back(srefl::trace_block_layout());
    layouts.push_back(srefl::footprint_block_layout());
    ASSERT_EQ(layouts.size(), srefl::block_bindings().size());  // every binding has a layout

    std::map<std::string, std::vector<std::string>> rows;
    std::stringstream lines(doc);
    std::string line;
    while (std::getline(lines, line))
        if (line.rfind("| Srefl", 0) == 0 || line.rfind("| srefl_", 0) == 0) rows[cells(line)[0]] = cells(line);

    for (const srefl::BlockLayout& b : layouts) {
        SCOPED_TRACE(b.name);
        ASSERT_TRUE(rows.count(b.name)) << "docs/interface.md has no row for block " << b.name;
        EXPECT_EQ(rows[b.name][1], std::to_string(b.binding));
        EXPECT_EQ(size_formula(rows[b.name][2], counts), b.size) << rows[b.name][2];
        for (const srefl::MemberLayout& m : b.members) {
            std::string member = m.name;  // "srefl_light[0]" is the doc's "srefl_light[i]" row
            const size_t bracket = member.find('[');
            bool found = false;
            for (const auto& r : rows)
                if (r.first.compare(0, bracket == std::string::npos ? r.first.size() : bracket + 1,
                                    member.substr(0, bracket == std::string::npos ? member.size() : bracket + 1)) == 0 &&
                    (bracket != std::string::npos || r.first == member))
                    found = true;
            EXPECT_TRUE(found) << "docs/interface.md has no row for member " << m.name;
        }
    }
    for (const srefl::BlockBinding& b : srefl::block_bindings())
        EXPECT_NE(doc.find(b.define), std::string::npos) << "docs/interface.md does not name " << b.define;
    for (const auto& r : rows)
        if (r.first.rfind("Srefl", 0) == 0) {
            bool known = false;
            for (const srefl::BlockLayout& b : layouts) known = known || r.first == b.name;
            EXPECT_TRUE(known) << "docs/interface.md documents a block the header lacks: " << r.first;
        }
}

// The header's own promise: the first member of each block at 0, the members inside the block.
TEST(InterfaceDoc, LayoutsAreConsistent) {
    for (const srefl::BlockLayout& b : srefl::floor_block_layouts({2, 3, 1, 2, 3, true, 2})) {
        ASSERT_FALSE(b.members.empty());
        EXPECT_EQ(b.members.front().offset, 0u) << b.name;
        for (const srefl::MemberLayout& m : b.members) EXPECT_LT(m.offset, b.size) << b.name << "." << m.name;
        EXPECT_EQ(b.size % 16, 0u) << b.name;  // std140 vec4 arrays
    }
}

}  // namespace
