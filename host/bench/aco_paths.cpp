#include "bench/aco_paths.hpp"

#include "bench/cost_suite.hpp"
#include "bench/suite.hpp"
#include "reference/floor_band.hpp"
#include "view/prepared_view.hpp"
#include "view/view_geometry.hpp"
#include "reference/sphere_cutoff.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace srefl::bench {
namespace {

// The sphere's early-out as glsl/floor/spheres.glsl writes it.
const std::string kSphereBranch = "if (dot(d, d) > cut.z) continue;";

// A branch of a case and what each path replaces it with.
struct Branch {
    std::string text, cheap, costly;
};

Branch branch_of(const std::string& name) {
    if (name == "sphere_exact") return {kSphereBranch, "continue;", ""};
    if (name.rfind("polygon", 0) == 0)
        return {kPolygonBand, "#define SREFL_HOST_POLYGON_BAND(near) ((near) && false)\n",
                "#define SREFL_HOST_POLYGON_BAND(near) ((near) || true)\n"};
    const std::string band = kCircleBand;
    return {band, "#define SREFL_HOST_CIRCLE_BAND(near) ((near) && false)\n",
            "#define SREFL_HOST_CIRCLE_BAND(near) ((near) || true)\n"};
}

std::string forced(std::string text, const std::string& branch, const std::string& with) {
    const size_t at = text.find(branch);
    if (at == std::string::npos || text.find(branch, at + 1) != std::string::npos)
        throw std::logic_error("aco_paths: the branch \"" + branch + "\" is not once in the shader");
    return text.replace(at, branch.size(), with);
}

// The shares of the grid's fragments, w x h tiles (a wave's fragments) with any fragment costly.
void count_shares(int width, int height, const std::function<bool(int, int)>& costly, PathCase& c) {
    std::vector<char> at(size_t(width) * height);
    long long pixels = 0;
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) pixels += at[size_t(j) * width + i] = costly(i, j);
    auto tiles = [&](int w, int h) {
        long long any = 0, all = 0;
        for (int j0 = 0; j0 < height; j0 += h)
            for (int i0 = 0; i0 < width; i0 += w) {
                bool hit = false;
                for (int j = j0; j < std::min(height, j0 + h) && !hit; ++j)
                    for (int i = i0; i < std::min(width, i0 + w) && !hit; ++i) hit = at[size_t(j) * width + i];
                any += hit, ++all;
            }
        return double(any) / double(all);
    };
    c.pixels = double(pixels) / (double(width) * height);
    c.waves_64 = tiles(8, 8);
    c.waves_32 = tiles(8, 4);
}

const BenchScene* scene_named(const std::vector<BenchScene>& suite, const std::string& name) {
    for (const BenchScene& s : suite)
        if (s.name == name) return &s;
    return nullptr;
}

const AcoRow* row_named(const AcoTable& table, const std::string& name) {
    for (const AcoRow& r : table.rows)
        if (r.name == name) return &r;
    return nullptr;
}

}  // namespace

std::vector<PathCase> path_cases(int width, int height) {
    const std::vector<BenchScene> suite = accuracy_suite(true);
    const std::vector<BenchScene> all = accuracy_suite(false);
    std::vector<PathCase> out;
    // The sphere: a fragment past rho_c skips.
    if (const BenchScene* s = scene_named(suite, "sphere_fig4a")) {
        PathCase c{"sphere_exact", "skip", "solve", s->name, "the exact sphere's early-out past rho_c (epsilon 1e-3)"};
        const Light& l = s->scene.lights.at(0);
        const Object& o = s->scene.objects.at(0);
        const double rho = ref::sphere_cutoff_radius(l.position, l.intensity, o.center, o.radius, o.reflectance, 1e-3);
        const FloorGrid g = grid_of(*s, width, height);
        count_shares(width, height, [&](int i, int j) {
            const glm::dvec2 F = g.at(i + 0.5, j + 0.5);
            const double dx = F.x - o.center.x, dz = F.y - o.center.z;
            return dx * dx + dz * dz <= rho * rho;
        }, c);
        out.push_back(c);
    }
    // The discs: the rim's forms within the blur's reach of the rim.
    struct Disc {
        const char *name, *scene;
        bool filtered;
    };
    for (const Disc& d : {Disc{"disc_filtered", "circle_fig3a", true}, Disc{"disc_sized", "circle_fig3a_sized", false},
                          Disc{"disc_sized_filtered", "circle_fig3a_sized", true}}) {
        const BenchScene* s = scene_named(suite, d.scene);
        if (!s) continue;
        PathCase c{d.name, "fast", "rim", s->name,
                   std::string("the disc's bound test: the rim's forms where the ") +
                       (d.filtered ? "footprint" : "light's trace") + (d.filtered && s->scene.lights[0].radius > 0 ? " and the trace" : "") +
                       " may meet the rim"};
        const Light& l = s->scene.lights.at(0);
        const Object& o = s->scene.objects.at(0);
        const FloorGrid g = grid_of(*s, width, height);
        const glm::dvec3 Fx = d.filtered ? glm::dvec3(g.dx(), 0, 0) : glm::dvec3(0.0);
        const glm::dvec3 Fy = d.filtered ? glm::dvec3(0, 0, g.dz()) : glm::dvec3(0.0);
        count_shares(width, height, [&](int i, int j) {
            const glm::dvec2 F = g.at(i + 0.5, j + 0.5);
            return ref::floor_circle_near({F.x, 0.0, F.y}, Fx, Fy, l.position, l.radius, o.center, o.normal, o.radius);
        }, c);
        out.push_back(c);
    }
    // The polygon: the same bound against its edges, on polygon_plate (and the same under a light of
    // radius 0.1, rho/D = 0.1).
    if (const BenchScene* plate = scene_named(all, "polygon_plate")) {
        for (const bool filtered : {true, false}) {
            BenchScene s = *plate;
            if (!filtered) s.scene.lights[0].radius = 0.1, s.name += " (light radius 0.1)";
            PathCase c{filtered ? "polygon_filtered" : "polygon_sized", "fast", "rim", s.name,
                       std::string("the polygon's bound test: the rim's forms where the ") +
                           (filtered ? "footprint" : "light's trace") + " may meet an edge"};
            const Light& l = s.scene.lights.at(0);
            const FloorGrid g = grid_of(s, width, height);
            const glm::dvec3 Fx = filtered ? glm::dvec3(g.dx(), 0, 0) : glm::dvec3(0.0);
            const glm::dvec3 Fy = filtered ? glm::dvec3(0, 0, g.dz()) : glm::dvec3(0.0);
            count_shares(width, height, [&](int i, int j) {
                const glm::dvec2 F = g.at(i + 0.5, j + 0.5);
                return ref::floor_polygon_near({F.x, 0.0, F.y}, Fx, Fy, l.position, l.radius, s.scene.objects.at(0).vertices);
            }, c);
            out.push_back(c);
        }
    }
    return out;
}

std::vector<AcoShader> path_shaders(const std::vector<PathCase>& cases) {
    std::vector<AcoShader> out;
    const std::vector<CostCase> all = cost_cases();
    for (const PathCase& p : cases) {
        const auto c = std::find_if(all.begin(), all.end(), [&](const CostCase& k) { return k.name == p.name; });
        if (c == all.end()) throw std::logic_error("aco_paths: no cost case " + p.name);
        const std::string vertex = compose_floor_shader({}, FloorStage::fullscreen_vertex, Target::vk450);
        const std::string fragment = compose_floor_shader(c->variant, FloorStage::map_fragment, Target::vk450);
        const Branch b = branch_of(p.name);
        out.push_back({p.name + ".path_" + p.cheap, p.what + ": forced " + p.cheap + " (every fragment)", vertex,
                       forced(fragment, b.text, b.cheap), true});
        out.push_back({p.name + ".path_" + p.costly, p.what + ": forced " + p.costly + " (every fragment)", vertex,
                       forced(fragment, b.text, b.costly), true});
    }
    return out;
}

double path_weighted(const AcoTable& table, const std::string& name, std::size_t f) {
    for (const PathCase& p : table.paths) {
        if (p.name != name) continue;
        const AcoRow* cheap = row_named(table, name + ".path_" + p.cheap);
        const AcoRow* costly = row_named(table, name + ".path_" + p.costly);
        if (!cheap || !costly || !cheap->stats.at(f).ok() || !costly->stats.at(f).ok()) return 0.0;
        const double share = p.share(costly->stats[f].subgroup_size);
        return share * costly->stats[f].inverse_throughput + (1.0 - share) * cheap->stats[f].inverse_throughput;
    }
    return 0.0;
}

std::vector<ViewPath> view_paths(int width, int height) {
    std::vector<ViewPath> out;
    for (const BenchScene& s : accuracy_suite(false)) {
        const auto& paper = paper_scenes();
        if (std::find(paper.begin(), paper.end(), s.name) == paper.end()) continue;
        const FloorVariant v = view_floor(s.scene, ViewSettings{}, width, height).variant;
        ViewPath p;
        p.scene = s.name, p.strips = v.filtered_edges && v.footprint_strips, p.disc = v.circles > 0 && v.filtered_edges;
        const glm::dvec3 origin = view_origin(s.scene);
        const glm::dmat4 clip(glm::mat4(view_clip_matrix(s.scene.camera, origin, width, height)));
        const glm::dmat4 unclip = glm::inverse(clip);
        const double half = double(float(view_floor_half(s.scene, origin)));
        auto hit = [&](double x, double y) -> std::optional<glm::dvec3> {
            const double cx = 2.0 * x / width - 1.0, cy = 2.0 * y / height - 1.0;
            const glm::dvec4 n = unclip * glm::dvec4(cx, cy, -1.0, 1.0), f = unclip * glm::dvec4(cx, cy, 1.0, 1.0);
            const glm::dvec3 p0 = glm::dvec3(n) / n.w, p1 = glm::dvec3(f) / f.w;
            if (!(p0.y > 0.0 && p1.y < 0.0)) return std::nullopt;
            return p0 + (p1 - p0) * (p0.y / (p0.y - p1.y));
        };
        // Per pixel: -1 off the floor, else K (1..8) and whether the disc's rim code runs.
        std::vector<int> trips(size_t(width) * height, -1);
        std::vector<char> rim(size_t(width) * height, 0);
        long long on_floor = 0;
        const Light& l = s.scene.lights.at(0);
        for (int j = 0; j < height; ++j)
            for (int i = 0; i < width; ++i) {
                const double x = i + 0.5, y = j + 0.5;
                const auto c = hit(x, y);
                if (!c || std::abs(c->x) > half || std::abs(c->z) > half) continue;
                const auto xm = hit(x - 0.5, y), xp = hit(x + 0.5, y), ym = hit(x, y - 0.5), yp = hit(x, y + 0.5);
                int k = kFootprintMaxStrips;
                glm::dvec3 Fx(0.0), Fy(0.0);
                if (xm && xp && ym && yp) {
                    Fx = *xp - *xm, Fy = *yp - *ym;
                    const double longer2 = std::max(glm::dot(Fx, Fx), glm::dot(Fy, Fy));
                    const double area = glm::length(glm::cross(Fx, Fy));
                    k = longer2 <= kFootprintStripAspect * area
                            ? 1
                            : int(std::min(std::ceil(longer2 / std::max(kFootprintStripAspect * area,
                                                                        longer2 / kFootprintMaxStrips)),
                                           double(kFootprintMaxStrips)));
                }
                trips[size_t(j) * width + i] = p.strips ? k : 1;
                ++on_floor;
                if (p.disc) {
                    const Object& o = s.scene.objects.at(0);
                    const glm::dvec3 F = *c + origin;
                    rim[size_t(j) * width + i] = ref::floor_circle_near({F.x, 0.0, F.z}, Fx, Fy, l.position, l.radius,
                                                                        o.center, o.normal, o.radius);
                }
            }
        p.floor_share = double(on_floor) / (double(width) * height);
        auto waves = [&](int w, int h, double& mean_trips, double& rim_share) {
            long long count = 0, with_rim = 0;
            double sum = 0.0;
            for (int j0 = 0; j0 < height; j0 += h)
                for (int i0 = 0; i0 < width; i0 += w) {
                    int most = -1;
                    bool near = false;
                    for (int j = j0; j < std::min(height, j0 + h); ++j)
                        for (int i = i0; i < std::min(width, i0 + w); ++i) {
                            most = std::max(most, trips[size_t(j) * width + i]);
                            near = near || rim[size_t(j) * width + i];
                        }
                    if (most < 0) continue;  // no floor fragment: the wave does not run
                    ++count, sum += most, with_rim += near;
                }
            mean_trips = count ? sum / double(count) : 1.0;
            rim_share = count ? double(with_rim) / double(count) : 0.0;
        };
        waves(8, 8, p.mean_trips_64, p.rim_64);
        waves(8, 4, p.mean_trips_32, p.rim_32);
        out.push_back(p);
    }
    return out;
}

std::vector<AcoShader> view_path_shaders(const std::vector<ViewPath>& views) {
    const std::string one_trip_from = "int count = int(strips);", one_trip = "int count = 1;";
    std::vector<AcoShader> out;
    for (const ViewPath& p : views) {
        const BenchScene* s = nullptr;
        const std::vector<BenchScene> suite = accuracy_suite(false);
        s = scene_named(suite, p.scene);
        if (!s) continue;
        Scene empty = s->scene;
        empty.objects.clear();
        const FloorVariant v = view_floor(s->scene, ViewSettings{}, 960, 540).variant;
        const FloorVariant e = view_floor(empty, ViewSettings{}, 960, 540).variant;
        const std::string vertex = compose_floor_shader(v, FloorStage::view_vertex, Target::vk450);
        auto trip = [&](std::string text) { return p.strips ? forced(text, one_trip_from, one_trip) : text; };
        std::string base = trip(compose_floor_shader(v, FloorStage::view_fragment, Target::vk450));
        if (v.spheres > 0 && v.sphere_table == 0 && v.method == Method::exact) base = forced(base, kSphereBranch, "");
        const Branch band = branch_of("disc_filtered");
        out.push_back({"view_path." + p.scene + ".fast", "the view of " + p.scene + ", one strip, the disc's band fast",
                       vertex, p.disc ? forced(base, band.text, band.cheap) : base, false});
        if (p.strips) {  // two trips: the second's cost is a trip's
            std::string two = forced(compose_floor_shader(v, FloorStage::view_fragment, Target::vk450), one_trip_from,
                                     "int count = 2;");
            if (v.spheres > 0 && v.sphere_table == 0 && v.method == Method::exact) two = forced(two, kSphereBranch, "");
            out.push_back({"view_path." + p.scene + ".fast2", "the view of " + p.scene + ", two strips, the band fast",
                           vertex, p.disc ? forced(two, band.text, band.cheap) : two, false});
        }
        if (p.disc)
            out.push_back({"view_path." + p.scene + ".rim", "the view of " + p.scene + ", one strip, the disc's band near",
                           vertex, forced(base, band.text, band.costly), false});
        out.push_back({"view_path." + p.scene + ".empty", "the view of " + p.scene + " with no object, one strip", vertex,
                       trip(compose_floor_shader(e, FloorStage::view_fragment, Target::vk450)), false});
    }
    return out;
}

double view_term_weighted(const AcoTable& table, const std::string& scene, std::size_t f) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const ViewPath& p : table.views) {
        if (p.scene != scene) continue;
        const AcoRow* fast = row_named(table, "view_path." + scene + ".fast");
        const AcoRow* rim = row_named(table, "view_path." + scene + ".rim");
        const AcoRow* empty = row_named(table, "view_path." + scene + ".empty");
        if (!fast || !empty || (p.disc && !rim) || !fast->stats.at(f).ok() || !empty->stats.at(f).ok() ||
            (rim && !rim->stats.at(f).ok()) || table.rows.empty() || !table.rows[0].stats[f].ok())
            return nan;
        const AcoRow* two = row_named(table, "view_path." + scene + ".fast2");
        if (p.strips && (!two || !two->stats.at(f).ok())) return nan;
        const int wave = fast->stats[f].subgroup_size;
        const double share = p.disc ? (wave == 32 ? p.rim_32 : p.rim_64) : 0.0;
        const double trips = wave == 32 ? p.mean_trips_32 : p.mean_trips_64;
        // One trip and the loop's set-up, each further trip the second's cost, the rim's extra in
        // every trip of a wave near the rim.
        const double one = fast->stats[f].inverse_throughput;
        const double trip = p.strips ? two->stats[f].inverse_throughput - one : 0.0;
        const double rim_extra = rim ? rim->stats[f].inverse_throughput - one : 0.0;
        return (one - empty->stats[f].inverse_throughput + (trips - 1.0) * trip + share * trips * rim_extra) /
               table.rows[0].stats[f].inverse_throughput;
    }
    return nan;
}

std::string path_weighted_section(const AcoTable& table) {
    if ((table.paths.empty() && table.views.empty()) || table.rows.empty()) return "";
    std::ostringstream out;
    out << "\nPath-weighted: where a term branches, its shader is compiled twice more with the branch forced each "
           "way, and each path's inverse throughput is weighted by the share of the bench scene's 1920x1080 map's "
           "waves that take it (8x8 fragments for wave64, 8x4 for wave32, as the family's compiled shader runs; a "
           "wave with any fragment on the costly side pays that side): weighted = share x costly + (1 - share) x "
           "cheap. The shares are counted on the CPU from the branch's double twin.\n\n"
           "| case | branch | scene | fragments costly | waves costly (8x8, 8x4) | family | wave | as compiled | cheap "
           "path | costly path | path-weighted | x PBR | term x PBR |\n"
           "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    const auto& families = vk::aco_families();
    char line[1024];
    for (const PathCase& p : table.paths) {
        const AcoRow* both = row_named(table, p.name);
        const AcoRow* cheap = row_named(table, p.name + ".path_" + p.cheap);
        const AcoRow* costly = row_named(table, p.name + ".path_" + p.costly);
        if (!cheap || !costly) continue;
        for (size_t f = 0; f < families.size(); ++f) {
            const double w = path_weighted(table, p.name, f);
            if (w <= 0.0 || !table.rows[0].stats[f].ok()) continue;
            const double pbr = table.rows[0].stats[f].inverse_throughput;
            const double empty = table.rows.size() > 1 && table.rows[1].stats[f].ok()
                                     ? table.rows[1].stats[f].inverse_throughput / pbr
                                     : 0.0;
            std::snprintf(line, sizeof line,
                          "| %s | %s | %s | %.2f %% | %.2f %%, %.2f %% | %s | %d | %s | %s %d | %s %d | %.0f | %.2f | %.2f |\n",
                          p.name.c_str(), p.what.c_str(), p.scene.c_str(), 100.0 * p.pixels, 100.0 * p.waves_64,
                          100.0 * p.waves_32, families[f].c_str(), costly->stats[f].subgroup_size,
                          both && both->stats[f].ok() ? std::to_string(both->stats[f].inverse_throughput).c_str() : "",
                          p.cheap.c_str(), cheap->stats[f].inverse_throughput, p.costly.c_str(),
                          costly->stats[f].inverse_throughput, w, w / pbr, w / pbr - empty);
            out << line;
        }
    }
    if (!table.views.empty()) {
        out << "\nThe paper's four views (960x540, the real-time default), path-weighted: the footprint's strip loop "
               "(glsl/floor/pixel_footprint.glsl, K trips a fragment where the footprint is over 3 times longer than "
               "wide) stays a loop, which ACO weighs as 4 trips; a wave runs the trips of its longest footprint. So each "
               "view is compiled with the loop forced to one trip and to two (and a disc's band each way, a sphere's "
               "early-out forced to solve), and its whole term is the one-trip shader less the same view with no "
               "object, plus (mean trips - 1) x the second trip's cost, plus the share of waves near the rim x mean "
               "trips x the rim's extra cost a trip. Waves: 8x8 (wave64) or 8x4 (wave32) "
               "tiles with a floor fragment; K and the rim from the homography's footprint of each pixel.\n\n"
               "| scene | floor pixels | strip loop | family | wave | mean trips | waves near the rim | as compiled: "
               "x PBR less the empty view | path-weighted whole term x PBR |\n|---|---|---|---|---|---|---|---|---|\n";
        for (const ViewPath& p : table.views)
            for (size_t f = 0; f < families.size(); ++f) {
                const AcoRow* d = row_named(table, "view_default." + p.scene);
                const AcoRow* e = row_named(table, "view_empty." + p.scene);
                const AcoRow* fast = row_named(table, "view_path." + p.scene + ".fast");
                if (!fast || !fast->stats[f].ok()) continue;
                const int wave = fast->stats[f].subgroup_size;
                const double compiled = d && e ? table.fraction(*d, f) - table.fraction(*e, f) : 0.0;
                std::snprintf(line, sizeof line, "| %s | %.1f %% | %s | %s | %d | %.3f | %.2f %% | %.2f | %.3f |\n",
                              p.scene.c_str(), 100.0 * p.floor_share, p.strips ? "yes" : "no", families[f].c_str(), wave,
                              wave == 32 ? p.mean_trips_32 : p.mean_trips_64,
                              100.0 * (p.disc ? (wave == 32 ? p.rim_32 : p.rim_64) : 0.0), compiled,
                              view_term_weighted(table, p.scene, f));
                out << line;
            }
    }
    return out.str();
}

}  // namespace srefl::bench
