#include "bench/aco_suite.hpp"

#include "bench/aco_paths.hpp"
#include "bench/aco_targets.hpp"
#include "bench/bench_glsl.hpp"
#include "bench/cost_suite.hpp"
#include "bench/suite.hpp"
#include "view/prepared_view.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <set>

namespace srefl::bench {
namespace {

// --quick leaves out these cases of cost_cases() (the targets table reads none of them): the
// Halley step counts, the exact sphere's integral per fragment, the paper's polygon.
const std::set<std::string> kNotQuick{"sphere_exact_halley_1", "sphere_exact_halley_3", "sphere_exact_sized",
                                      "polygon_points"};

// The paper's four scenes (accuracy_suite): the targets' whole terms in the view.
const std::vector<std::string> kPaperScenes{"circle_fig3a", "circle_fig3b", "sphere_fig4a", "sphere_fig4b"};

// The size `render` and `view` draw at by default (render_command.cpp, the viewer's window).
constexpr int kViewWidth = 960, kViewHeight = 540;

bool scene_in(const std::vector<BenchScene>& suite, const std::string& name) {
    for (const BenchScene& s : suite)
        if (s.name == name) return true;
    return false;
}

}  // namespace

const std::vector<std::string>& paper_scenes() { return kPaperScenes; }

double AcoTable::fraction(const AcoRow& r, std::size_t f) const {
    if (rows.empty() || !r.stats.at(f).ok() || !rows[0].stats.at(f).ok() || rows[0].stats[f].inverse_throughput <= 0)
        return 0.0;
    return double(r.stats[f].inverse_throughput) / rows[0].stats[f].inverse_throughput;
}

double AcoTable::term_fraction(const AcoRow& r, std::size_t f) const {
    if (!r.term || rows.size() < 2 || !rows[1].stats.at(f).ok()) return 0.0;
    const double whole = fraction(r, f), empty = fraction(rows[1], f);
    return whole > 0.0 && empty > 0.0 ? whole - empty : 0.0;
}

std::vector<AcoShader> aco_shaders(bool quick, const std::vector<BenchRow>& timed) {
    const std::string fullscreen = compose_floor_shader({}, FloorStage::fullscreen_vertex, Target::vk450);
    std::vector<AcoShader> out;
    out.push_back({"pbr_floor",
                   "the baseline: a PBR floor (Lambert + GGX, one light, albedo/normal/ORM textures, 3x3 PCF shadow)",
                   fullscreen, bench_glsl_sources().at("pbr_floor.frag.glsl"), false});
    for (const CostCase& c : cost_cases()) {
        // The cheapest-path cases are the same shader as their case of every path.
        if (c.path != CostPath::all || (quick && kNotQuick.count(c.name))) continue;
        out.push_back({c.name, c.what, fullscreen, compose_floor_shader(c.variant, FloorStage::map_fragment, Target::vk450),
                       c.name != "floor"});
    }
    for (AcoShader& p : path_shaders(path_cases())) out.push_back(std::move(p));
    for (AcoShader& p : view_path_shaders(view_paths())) out.push_back(std::move(p));
    std::set<FloorVariant> seen;
    // The paper's scenes each by name (the targets read them), the others once a variant.
    auto view = [&](const std::string& name, const std::string& what, const Scene& scene, bool once) {
        const FloorVariant v = view_floor(scene, ViewSettings{}, kViewWidth, kViewHeight).variant;
        if (!seen.insert(v).second && once) return;
        out.push_back({name, what, compose_floor_shader(v, FloorStage::view_vertex, Target::vk450),
                       compose_floor_shader(v, FloorStage::view_fragment, Target::vk450), false});
    };
    // The real-time defaults: quick runs the quick suite's scenes and the paper's four.
    for (const BenchScene& s : accuracy_suite(false)) {
        const bool paper = std::find(kPaperScenes.begin(), kPaperScenes.end(), s.name) != kPaperScenes.end();
        if (quick && !paper && !scene_in(accuracy_suite(true), s.name)) continue;
        view("view_default." + s.name, "the one-pass floor `render` and `view` compile for " + s.name + " by default (960x540)",
             s.scene, !paper);
    }
    // The same views with no object: what the whole term is measured against.
    for (const BenchScene& s : accuracy_suite(false)) {
        if (std::find(kPaperScenes.begin(), kPaperScenes.end(), s.name) == kPaperScenes.end()) continue;
        Scene empty = s.scene;
        empty.objects.clear();
        view("view_empty." + s.name, "the same view of " + s.name + " with no object (the whole term's base)", empty,
             false);
    }
    if (quick) return out;
    std::set<FloorVariant> timed_seen;
    for (const BenchRow& r : timed) {
        if (!r.shader || !timed_seen.insert(*r.shader).second) continue;
        out.push_back({"timed." + r.scene + "." + r.method + "." + r.variant,
                       "the map pass timed for " + r.scene + " (" + r.method + ", " + r.variant + ")", fullscreen,
                       compose_floor_shader(*r.shader, FloorStage::map_fragment, Target::vk450), false});
    }
    return out;
}

AcoTable bench_aco_table(const std::vector<AcoShader>& shaders, bool first_family_only) {
    AcoTable table;
    table.why_not = vk::radv_missing();
    const std::vector<std::string>& families = vk::aco_families();
    const auto t0 = std::chrono::steady_clock::now();
    if (table.why_not.empty()) {
        // Each distinct pair compiled once (the paper's views share variants, so do their empty views).
        std::vector<vk::AcoShaderText> texts;
        std::map<std::pair<std::string, std::string>, std::size_t> index;
        std::vector<std::size_t> of;
        for (const AcoShader& s : shaders) {
            const auto it = index.emplace(std::make_pair(s.vertex, s.fragment), texts.size());
            if (it.second) texts.push_back({s.vertex, s.fragment});
            of.push_back(it.first->second);
        }
        std::vector<std::vector<vk::AcoStats>> stats =
            vk::aco_stats(texts, first_family_only ? std::vector<std::string>{families[0]} : families);
        for (std::vector<vk::AcoStats>& row : stats) {
            row.resize(families.size());
            for (std::size_t f = first_family_only ? 1 : families.size(); f < families.size(); ++f)
                row[f].why_not = "not compiled (--quick compiles " + families[0] + " alone)";
        }
        for (std::size_t i = 0; i < shaders.size(); ++i)
            table.rows.push_back({shaders[i].name, shaders[i].what, shaders[i].term, stats[of[i]]});
        // Without the baseline on the first family there is nothing to compare with.
        if (table.rows.empty() || !table.rows[0].stats[0].ok())
            table.why_not = table.rows.empty() ? "no shader" : table.rows[0].stats[0].why_not;
    }
    if (!table.why_not.empty()) {
        table.rows.clear();
        std::fprintf(stderr, "[bench] no ACO statistics: %s\n", table.why_not.c_str());
        return table;
    }
    for (const AcoRow& r : table.rows) {
        std::string line;
        for (std::size_t f = 0; f < families.size(); ++f) {
            const vk::AcoStats& s = r.stats[f];
            char cell[160];
            if (s.ok())
                std::snprintf(cell, sizeof cell, "  %s: %4d instr %3d VGPR %2d waves %6d lat %6d inv.thr (%.2fx PBR)",
                              families[f].c_str(), s.instructions, s.vgprs, s.subgroups_per_simd, s.latency,
                              s.inverse_throughput, table.fraction(r, f));
            else
                std::snprintf(cell, sizeof cell, "  %s: failed (%.100s)", families[f].c_str(), s.why_not.c_str());
            line += cell;
        }
        std::fprintf(stderr, "[bench] aco %-28s%s\n", r.name.c_str(), line.c_str());
    }
    table.paths = path_cases();
    table.views = view_paths(kViewWidth, kViewHeight);
    table.path_weighted = path_weighted_section(table);
    print_targets(table);
    std::fprintf(stderr, "[bench] aco: %zu shaders (the distinct ones once) x %zu families compiled in %.1f s\n", table.rows.size(),
                 first_family_only ? std::size_t(1) : families.size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return table;
}

}  // namespace srefl::bench
