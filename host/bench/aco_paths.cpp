#include "bench/aco_paths.hpp"

#include "bench/cost_suite.hpp"
#include "bench/suite.hpp"
#include "reference/sphere_cutoff.hpp"

#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace srefl::bench {
namespace {

// The early-out as glsl/floor/spheres.glsl writes it.
const std::string kBranch = "if (dot(d, d) > cut.z) continue;";

std::string forced(std::string text, const std::string& with) {
    const size_t at = text.find(kBranch);
    if (at == std::string::npos || text.find(kBranch, at + 1) != std::string::npos)
        throw std::logic_error("aco_paths: the sphere's early-out \"" + kBranch + "\" is not once in the shader");
    return text.replace(at, kBranch.size(), with);
}

// The share of the grid's w x h tiles (a wave's fragments) wholly past, past(i, j) per fragment.
template <class Past>
double tiles_past(int width, int height, int w, int h, Past past) {
    long long whole = 0, all = 0;
    for (int j0 = 0; j0 < height; j0 += h)
        for (int i0 = 0; i0 < width; i0 += w) {
            bool all_past = true;
            for (int j = j0; j < std::min(height, j0 + h) && all_past; ++j)
                for (int i = i0; i < std::min(width, i0 + w) && all_past; ++i) all_past = past(i, j);
            whole += all_past, ++all;
        }
    return double(whole) / double(all);
}

}  // namespace

std::vector<AcoShader> sphere_path_shaders() {
    for (const CostCase& c : cost_cases()) {
        if (c.name != "sphere_exact") continue;
        const std::string vertex = compose_floor_shader({}, FloorStage::fullscreen_vertex, Target::vk450);
        const std::string fragment = compose_floor_shader(c.variant, FloorStage::map_fragment, Target::vk450);
        return {{c.name + ".path_skip", "sphere, exact: the early-out forced taken (every fragment past rho_c)", vertex,
                 forced(fragment, "continue;"), true},
                {c.name + ".path_solve", "sphere, exact: the early-out forced not taken (the solve everywhere)", vertex,
                 forced(fragment, ""), true}};
    }
    throw std::logic_error("aco_paths: no cost case sphere_exact");
}

PathShare sphere_skip_share(int width, int height) {
    for (const BenchScene& s : accuracy_suite(true)) {
        if (s.scene.objects.empty() || s.scene.objects[0].type != ObjectType::sphere || s.scene.lights.empty()) continue;
        const Light& l = s.scene.lights[0];
        const Object& o = s.scene.objects[0];
        const double rho = ref::sphere_cutoff_radius(l.position, l.intensity, o.center, o.radius, o.reflectance, 1e-3);
        const FloorGrid g = grid_of(s, width, height);
        auto past = [&](int i, int j) {
            const glm::dvec2 F = g.at(i + 0.5, j + 0.5);
            const double dx = F.x - o.center.x, dz = F.y - o.center.z;
            return dx * dx + dz * dz > rho * rho;
        };
        long long pixels = 0;
        for (int j = 0; j < height; ++j)
            for (int i = 0; i < width; ++i) pixels += past(i, j);
        return {s.name, double(pixels) / (double(width) * height), tiles_past(width, height, 8, 8, past),
                tiles_past(width, height, 8, 4, past)};
    }
    return {};
}

std::string path_weighted_section(const AcoTable& table, const PathShare& share) {
    const AcoRow *skip = nullptr, *solve = nullptr, *both = nullptr;
    for (const AcoRow& r : table.rows) {
        if (r.name == "sphere_exact.path_skip") skip = &r;
        if (r.name == "sphere_exact.path_solve") solve = &r;
        if (r.name == "sphere_exact") both = &r;
    }
    if (!skip || !solve || !both || share.scene.empty()) return "";
    std::ostringstream out;
    char line[1024];
    std::snprintf(line, sizeof line,
                  "\nPath-weighted (the exact sphere's early-out on %s's 1920x1080 map, rho_c at epsilon 1e-3): "
                  "%.1f %% of the fragments, %.1f %% of the 8x8 waves (wave64) and %.1f %% of the 8x4 (wave32) lie "
                  "wholly past rho_c and run the skip path; the other waves pay the solve. Weighted inverse "
                  "throughput = share x skip + (1 - share) x solve, the share of the family's wave size:\n\n"
                  "| family | wave | both sides (as compiled) | skip path | solve path | path-weighted | x PBR |\n"
                  "|---|---|---|---|---|---|---|\n",
                  share.scene.c_str(), 100.0 * share.pixels_skip, 100.0 * share.waves_skip_64,
                  100.0 * share.waves_skip_32);
    out << line;
    const auto& families = vk::aco_families();
    for (size_t f = 0; f < families.size(); ++f) {
        if (!skip->stats[f].ok() || !solve->stats[f].ok() || !both->stats[f].ok() || !table.rows[0].stats[f].ok())
            continue;
        const int wave = solve->stats[f].subgroup_size;
        const double p = wave == 32 ? share.waves_skip_32 : share.waves_skip_64;
        const double w = p * skip->stats[f].inverse_throughput + (1.0 - p) * solve->stats[f].inverse_throughput;
        std::snprintf(line, sizeof line, "| %s | %d | %d | %d | %d | %.0f | %.2f |\n", families[f].c_str(), wave,
                      both->stats[f].inverse_throughput, skip->stats[f].inverse_throughput,
                      solve->stats[f].inverse_throughput, w, w / table.rows[0].stats[f].inverse_throughput);
        out << line;
    }
    return out.str();
}

}  // namespace srefl::bench
