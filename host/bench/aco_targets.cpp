#include "bench/aco_targets.hpp"

#include "bench/aco_paths.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

namespace srefl::bench {
namespace {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

const AcoRow* row_named(const AcoTable& table, const std::string& name) {
    for (const AcoRow& r : table.rows)
        if (r.name == name) return &r;
    return nullptr;
}

std::string cell(double value, double limit) {
    if (std::isnan(value)) return "not measured";
    char s[96];
    if (value <= limit) std::snprintf(s, sizeof s, "%.3f: met", value);
    else std::snprintf(s, sizeof s, "%.3f: missed by %.3f (%.1fx)", value, value - limit, value / limit);
    return s;
}

}  // namespace

std::vector<AcoTarget> aco_targets(const AcoTable& table) {
    const std::size_t families = vk::aco_families().size();
    // x PBR of a row; its term (less the empty floor); the path-weighted term where the row branches.
    auto frac = [&](const std::string& name, std::size_t f) {
        const AcoRow* r = row_named(table, name);
        const double v = r ? table.fraction(*r, f) : 0.0;
        return v > 0.0 ? v : kMissing;
    };
    auto term = [&](const std::string& name, std::size_t f) {
        const AcoRow* r = row_named(table, name);
        const double v = r ? table.term_fraction(*r, f) : 0.0;
        return v != 0.0 ? v : kMissing;
    };
    auto weighted = [&](const std::string& name, std::size_t f) {
        const double w = path_weighted(table, name, f);
        if (w <= 0.0 || table.rows.size() < 2) return term(name, f);
        return w / table.rows[0].stats[f].inverse_throughput - frac(table.rows[1].name, f);
    };
    std::vector<AcoTarget> out;
    auto add = [&](std::string what, std::string figure, double limit, const std::function<double(std::size_t)>& value) {
        AcoTarget t{std::move(what), std::move(figure), limit, {}};
        for (std::size_t f = 0; f < families; ++f) t.value.push_back(table.rows.empty() ? kMissing : value(f));
        out.push_back(std::move(t));
    };
    auto term_of = [&](const char* name) { return [&, name](std::size_t f) { return term(name, f); }; };
    auto more = [&](const char* a, const char* b, bool weigh) {
        return [&, a, b, weigh](std::size_t f) { return (weigh ? weighted(a, f) : term(a, f)) - term(b, f); };
    };
    add("point light: disc, horizontal", "term of disc_points (its characteristic points)", 0.15, term_of("disc_points"));
    add("point light: disc, tilted", "term of disc_exact (the exact inverse test)", 0.15, term_of("disc_exact"));
    add("point light: polygon", "term of polygon_exact (the exact inverse test, 16 vertex slots)", 0.15,
        term_of("polygon_exact"));
    add("point light: sphere, exact", "term of sphere_exact, path-weighted on sphere_fig4a (its early-out)", 0.5,
        [&](std::size_t f) { return weighted("sphere_exact", f); });
    add("point light: sphere, exact, by its table", "term of sphere_table (--sphere-table N: one fetch)", 0.5,
        term_of("sphere_table"));
    add("point light: cylinder", "term of cylinder_exact", 0.5, term_of("cylinder_exact"));
    add("point light: cone", "term of cone_exact", 0.5, term_of("cone_exact"));
    add("edges filtered: disc", "disc_filtered path-weighted on circle_fig3a (its bound test) less disc_exact", 0.1,
        more("disc_filtered", "disc_exact", true));
    add("edges filtered: polygon", "polygon_filtered path-weighted on polygon_plate (its bound test) less polygon_exact",
        0.1, more("polygon_filtered", "polygon_exact", true));
    add("edges filtered: the paper's sphere", "sphere_paper_filtered less sphere_paper", 0.1,
        more("sphere_paper_filtered", "sphere_paper", false));
    add("a light with a size: disc", "term of disc_sized, path-weighted on circle_fig3a_sized (its bound test)", 1.0,
        [&](std::size_t f) { return weighted("disc_sized", f); });
    add("a light with a size: disc, edges filtered (the view's form)",
        "term of disc_sized_filtered, path-weighted on circle_fig3a_sized", 1.0,
        [&](std::size_t f) { return weighted("disc_sized_filtered", f); });
    add("a light with a size: sphere, exact, by its table (render and view default)", "term of sphere_table_sized", 1.0,
        term_of("sphere_table_sized"));
    add("a light with a size: sphere, exact, solved per fragment (the floor map's form)", "term of sphere_exact_sized",
        1.0, term_of("sphere_exact_sized"));
    add("a light with a size: polygon", "term of polygon_sized, path-weighted on polygon_plate at light radius 0.1", 1.0,
        [&](std::size_t f) { return weighted("polygon_sized", f); });
    add("a light with a size: cylinder", "term of cylinder_sized", 1.0, term_of("cylinder_sized"));
    // A cone under a light with a size takes the point formula at the light's centre: the same shader.
    add("a light with a size: cone", "term of cone_exact (the light's centre: no size code)", 1.0,
        term_of("cone_exact"));
    add("occlusion: a disc's term against one sphere", "disc_exact_occluded less disc_exact (one pair)", 0.25,
        more("disc_exact_occluded", "disc_exact", false));
    add("occlusion: a sphere's term against one disc", "sphere_exact_occluded less sphere_exact (one pair)", 0.25,
        more("sphere_exact_occluded", "sphere_exact", false));
    for (const std::string& s : paper_scenes()) {
        add("the paper's " + s + ", the whole term (path-weighted)",
            "the view's strip loop by its mean trips, the disc's band by its waves (see the path-weighted views)", 0.5,
            [&, s](std::size_t f) { return view_term_weighted(table, s, f); });
        add("the paper's " + s + ", the whole term as compiled",
            "view_default." + s + " less view_empty." + s + " (ACO's guess: the strip loop as 4 trips)", 0.5,
            [&, s](std::size_t f) { return frac("view_default." + s, f) - frac("view_empty." + s, f); });
    }
    return out;
}

void write_targets_section(std::ostream& out, const AcoTable& table) {
    out << "\n## Targets\n\n";
    if (table.rows.empty()) {
        out << "Not measured (no ACO statistics: " << table.why_not << ").\n";
        return;
    }
    const auto& families = vk::aco_families();
    out << "ACO's inverse throughput of the term added to the PBR floor, as a fraction of the PBR floor's, by family "
           "(the section below has every row; path-weighted where stated: see there). A term is a row's fraction "
           "less the empty floor's; \"less\" subtracts another row's term.\n\n| case | figure | target |";
    for (const std::string& f : families) out << " " << f << " |";
    out << "\n|---|---|---|";
    for (std::size_t f = 0; f < families.size(); ++f) out << "---|";
    out << "\n";
    for (const AcoTarget& t : aco_targets(table)) {
        char limit[32];
        std::snprintf(limit, sizeof limit, "<= %.2fx", t.limit);
        out << "| " << t.what << " | " << t.figure << " | " << limit << " |";
        for (double v : t.value) out << " " << cell(v, t.limit) << " |";
        out << "\n";
    }
}

void print_targets(const AcoTable& table) {
    if (table.rows.empty()) return;
    const auto& families = vk::aco_families();
    for (const AcoTarget& t : aco_targets(table)) {
        std::string line;
        for (std::size_t f = 0; f < families.size(); ++f) line += "  " + families[f] + " " + cell(t.value[f], t.limit);
        std::fprintf(stderr, "[bench] target %-60s <= %.2f%s\n", t.what.c_str(), t.limit, line.c_str());
    }
}

}  // namespace srefl::bench
