// The bench report's part for ACO's statistics (aco_suite.hpp): report.md's section and
// aco_cost.csv, one row a shader x family.
#pragma once
#include "bench/aco_suite.hpp"

#include <ostream>
#include <string>

namespace srefl::bench {

// The section: how the figures are made, then one table row a shader (every family's inverse
// throughput, navi21's other figures, the fractions of the PBR floor); or why there is none.
void write_aco_section(std::ostream& out, const AcoTable& table);

// aco_cost.csv; not written (false returned) where the table is empty.
bool write_aco_csv(const std::string& path, const AcoTable& table);

}  // namespace srefl::bench
