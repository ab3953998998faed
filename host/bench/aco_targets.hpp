// The bench's targets for the real-time terms' GPU cost (ACO's inverse throughput on each family
// of aco_families(), as a fraction of the PBR floor's: aco_suite.hpp), each with the figure that
// answers it, path-weighted where the term branches (aco_paths.hpp), and whether it is met.
#pragma once
#include "bench/aco_suite.hpp"

#include <ostream>
#include <string>
#include <vector>

namespace srefl::bench {

struct AcoTarget {
    std::string what;    // the case, e.g. "point light: disc, tilted (the exact inverse test)"
    std::string figure;  // how the figure is made, e.g. "term of disc_exact"
    double limit = 0.0;  // the target: figure <= limit [x PBR]
    std::vector<double> value;  // by aco_families(); NaN where a row is missing
};

// Every target from the table's rows.
std::vector<AcoTarget> aco_targets(const AcoTable& table);

// report.md's "Targets" section (one line saying why where the table is empty), and one stderr
// line "[bench] target ..." a target.
void write_targets_section(std::ostream& out, const AcoTable& table);
void print_targets(const AcoTable& table);

}  // namespace srefl::bench
