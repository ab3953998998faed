#include "bench/report_files.hpp"

#include "bench/aco_report.hpp"
#include "bench/aco_targets.hpp"
#include "bench/sphere_table_rows.hpp"

#include "io/atomic_file.hpp"
#include "io/image_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

namespace srefl::bench {
namespace {

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

std::string sci(double v) { return fmt("%.3g", v); }

std::string n_text(double n) {
    if (n <= 0) return "";
    const double e = std::floor(std::log10(n));
    const double m = n / std::pow(10.0, e);
    return std::abs(m - 1.0) < 1e-9 ? "1e" + std::to_string(int(e)) : fmt("%.2g", m) + "e" + std::to_string(int(e));
}

}  // namespace

void write_csv(const std::string& path, const BenchResult& result) {
    std::ostringstream out;  // written whole, atomically, at the end
    out << "scene,kind,method,variant,samples,objects,drawn_circles,drawn_spheres,width,height,"
           "time_ms_median,time_ms_min,reps,baseline_ms,ratio_to_baseline,"
           "rel_l1,rel_max,iou,error_width,error_height,error_samples,"
           "spv_alu,spv_transcendental,spv_texture,spv_branch,fill_ms\n";
    for (const BenchRow& r : result.rows) {
        out << r.scene << ',' << r.kind << ',' << r.method << ',' << r.variant << ',' << r.samples << ','
            << r.objects << ',' << r.drawn_circles << ',' << r.drawn_spheres << ',' << r.width << ',' << r.height
            << ',' << fmt("%.4f", r.time.median_ms) << ',' << fmt("%.4f", r.time.min_ms) << ',' << r.time.reps << ','
            << fmt("%.4f", r.baseline_ms) << ',' << fmt("%.4f", r.ratio()) << ',';
        if (r.has_error)
            out << fmt("%.6g", r.error.rel_l1) << ',' << fmt("%.6g", r.error.rel_max) << ',' << fmt("%.6f", r.error.iou)
                << ',' << r.error_width << ',' << r.error_height << ',' << r.error_samples << ',';
        else
            out << ",,,,,,";
        if (r.has_cost)
            out << r.cost.alu << ',' << r.cost.transcendental << ',' << r.cost.texture << ',' << r.cost.branch << ',';
        else
            out << ",,,,";
        out << (r.fill.reps > 0 ? fmt("%.4f", r.fill.median_ms) : "") << '\n';
    }
    write_file_atomic(path, out.str());
}

bool write_cost_csv(const std::string& path, const BenchResult& result) {
    if (result.costs.empty()) return false;
    std::ostringstream out;  // written whole, atomically, at the end
    out << "case,path,alu,transcendental,texture,branch,other,term_alu,term_transcendental,term_texture,term_branch,"
           "term_other,shortest_path,longest_path,loops_left,what\n";
    for (const CostRow& r : result.costs) {
        const InstructionMix &f = r.fragment, &t = r.term;
        out << r.source.name << ',' << (r.source.path == CostPath::all ? "all" : "shortest") << ',' << f.alu << ','
            << f.transcendental << ',' << f.texture << ',' << f.branch << ',' << f.other << ',' << t.alu << ','
            << t.transcendental << ',' << t.texture << ',' << t.branch << ',' << t.other << ','
            << r.cost.shortest_path.counted() << ',' << r.cost.longest_path.counted() << ',' << r.cost.loops_left
            << ",\"" << r.source.what << "\"\n";
    }
    write_file_atomic(path, out.str());
    return true;
}

// The bounded-draw rows (footprint_rows.hpp): the lit-floor ratio full-screen and over the footprint.
static void write_footprint_table(std::ostream& out, const std::vector<FootprintRow>& rows) {
    out << "\n## Draw only where there is light\n\n"
        << "The real-time floor (1 sample, the light's direct irradiance) with one bounded term, drawn full-screen "
           "and over its footprint (a conservative polygon around the patch, additive blending), timed interleaved "
           "with the floor without the term. Ratio: ms with the term / ms of the floor alone. Patch: the share of "
           "the floor's pixels the term lights; footprint: its polygon's share. rel-L1: the footprint map against "
           "the full-screen one.\n\n"
        << "| scene | patch | footprint | floor ms | full-screen ratio | footprint ratio | rel-L1 |\n"
           "|---|---|---|---|---|---|---|\n";
    for (const FootprintRow& r : rows)
        out << "| " << r.scene << " | " << fmt("%.1f %%", 100.0 * r.patch_share) << " | "
            << fmt("%.1f %%", 100.0 * r.footprint_share) << " | " << fmt("%.2f", r.floor.median_ms) << " | "
            << fmt("%.3f", r.full_screen_ratio()) << " | " << fmt("%.3f", r.footprint_ratio()) << " | "
            << sci(r.equal.rel_l1) << " |\n";
}

void write_report(const std::string& path, const BenchResult& result, const BenchOptions& options,
                  const ReportContext& c) {
    std::ostringstream out;  // written whole, atomically, at the end
    out << "# srefl bench: error against run time\n\n"
        << "- Command: `" << c.command << "`\n"
        << "- Date: " << c.date << "\n"
        << "- Renderer: " << c.renderer << "\n"
        << "- CPU: " << c.cpu << "\n"
        << "- Load average (1 min) at start, end: " << c.load
        << " (llvmpipe renders on these cores: other work slows every pass alike)\n"
        << "- Run time: " << fmt("%.1f", result.seconds) << " s" << (options.quick ? " (--quick)" : "") << "\n\n"
        << "Timed: the real-time floor pass, one evaluation per fragment (MapPassOptions{subsamples = 1}), at "
        << options.width << "x" << options.height
        << "; wall clock around draw + glFinish (llvmpipe defers work), warm-up frames, then the median of at "
           "least 5 frames. Baseline: the identical pass with no reflection term (the scene without objects). "
           "Splat: N photons per light x object pair, compute shader, counts + resolve into a float map of the "
           "same size.\n\n"
        << "Error: against the double-precision exact map (ref::floor_map, pixel means) on the same floor "
           "rectangle at 1/" << kErrorScale << " of the size per side; the closed forms' maps there are the floor "
           "command's pixel means (5x5 trapezoidal lattice, 32x32 at edges), not the 1-sample timed pass. The splat's error map uses "
           "N/" << kErrorScale * kErrorScale
        << " photons: the same photons per pixel as the timed map, so the same noise. rel-L1 = sum|E - E_ref| / "
           "sum E_ref; max = max|E - E_ref| / max E_ref; IoU of the lit masks (E > 0; for the sphere's exact map, "
           "lit nearly everywhere, it says little).\n\n";

    out << "## Every method against the baseline\n\n"
        << "| scene | method | N | ms / frame (median) | min | x baseline | rel-L1 | max | IoU |\n"
           "|---|---|---|---|---|---|---|---|---|\n";
    for (const BenchRow& r : result.rows) {
        if (r.kind == "multi" || r.kind == "occlusion" || r.variant != "composed") continue;
        out << "| " << r.scene << " | " << r.method << " | " << (r.method == "splat" ? n_text(double(r.samples)) : "")
            << " | " << fmt("%.2f", r.time.median_ms) << " | " << fmt("%.2f", r.time.min_ms) << " | "
            << fmt("%.2f", r.ratio()) << " | " << (r.has_error ? sci(r.error.rel_l1) : "") << " | " << (r.has_error ? sci(r.error.rel_max) : "") << " | "
            << (r.has_error ? fmt("%.4f", r.error.iou) : "") << " |\n";
    }

    out << "\n## Against a floor that is shaded anyway\n\n"
        << "The same real-time passes with the lights' direct irradiance I cos/d^2 added (the floor an app "
           "draws anyway); baseline: that floor with no reflection term.\n\n"
        << "| scene | method | ms / frame (median) | x direct-light baseline | added ms |\n|---|---|---|---|---|\n";
    for (const BenchRow& r : result.rows) {
        if (r.variant != "direct_light") continue;
        out << "| " << r.scene << " | " << r.method << " | " << fmt("%.2f", r.time.median_ms) << " | "
            << fmt("%.2f", r.ratio()) << " | " << fmt("%.2f", r.time.median_ms - r.baseline_ms) << " |\n";
    }

    out << "\n## The spheres' early-out\n\n"
        << "The exact method skipping the solve where E < 1e-3 of its peak (ref::sphere_cutoff_radius: the "
           "documented cutoff of the 1/rho^3 tail; the camera view's default, off in the floor map), against the "
           "same pass without it; rel-L1 against the uncut double reference.\n\n"
        << "| scene | ms / frame, no cutoff | with cutoff | x | rel-L1 with cutoff |\n|---|---|---|---|---|\n";
    for (const BenchRow& r : result.rows) {
        if (r.variant != "cutoff_1e-3") continue;
        for (const BenchRow& full : result.rows)
            if (full.scene == r.scene && full.method == "exact" && full.variant == "composed")
                out << "| " << r.scene << " | " << fmt("%.2f", full.time.median_ms) << " | "
                    << fmt("%.2f", r.time.median_ms) << " | " << fmt("%.2f", r.time.median_ms / full.time.median_ms)
                    << " | " << sci(r.error.rel_l1) << " |\n";
    }

    out << "\n## The exact sphere's solver: error against time\n\n"
        << "Halley steps of srefl_sphere_irradiance_exact (SREFL_SPHERE_IRRADIANCE_EXACT_STEPS; the library's "
           "default is 2), rel-L1 of the floor command's map against the double reference.\n\n"
        << "| scene | steps | ms / frame | x baseline | rel-L1 |\n|---|---|---|---|---|\n";
    for (const BenchRow& r : result.rows) {
        const bool two = r.kind == "sphere" && r.method == "exact" && r.variant == "composed";
        if (!two && r.variant.rfind("halley_", 0) != 0) continue;
        out << "| " << r.scene << " | " << (two ? "2" : r.variant.substr(7)) << " | " << fmt("%.2f", r.time.median_ms)
            << " | " << fmt("%.2f", r.ratio()) << " | " << sci(r.error.rel_l1) << " |\n";
    }

    write_sphere_table_section(out, result.rows);
    out << "\n## Filtered edges\n\n"
        << "The real-time pass (one evaluation a pixel) with the flat mirrors' patch edge filtered over the "
           "pixel's footprint, in quadrature with the light's trace (docs/physics.md \"Filtered edges\"), and "
           "without (the staircase); rel-L1 against the floor command's map of the same method on the GPU "
           "(pixel means, 32x32 at edges) on the error grid. The exact sphere's field falls to 0 at its edge: "
           "the filter leaves its term as it is.\n\n"
        << "| scene | method | edge | ms / frame | x baseline | rel-L1 | max |\n|---|---|---|---|---|---|---|\n";
    for (const BenchRow& r : result.rows) {
        if (r.variant != "edge_filtered" && r.variant != "edge_unfiltered") continue;
        out << "| " << r.scene << " | " << r.method << " | " << r.variant.substr(5) << " | " << fmt("%.2f", r.time.median_ms)
            << " | " << fmt("%.2f", r.ratio()) << " | " << sci(r.error.rel_l1) << " | " << sci(r.error.rel_max) << " |\n";
    }
    out << "\nThe camera view (the reflected term alone, one disc; view_edge_rows.hpp) at camera elevations down "
           "to 1 degree, where the pixel's footprint on the floor grows to ~60 times longer than wide and the "
           "filter splits it into strips (at most 8, docs/physics.md \"Filtered edges\"). Times: the view "
           "without the mirror (baseline), with the staircase and with the filtered edge, interleaved. Error: "
           "rel-L1 over the partly lit pixels of a " << (result.view_edges.empty() ? 0 : result.view_edges[0].error_width)
        << "x" << (result.view_edges.empty() ? 0 : result.view_edges[0].error_height)
        << " view (8-bit output inverted) against 32x32 rays a pixel in double.\n\n"
        << "| view | elevation | split compiled | strips a floor pixel | split pixels | baseline ms | unfiltered x | filtered x | "
           "edge rel-L1 unfiltered | filtered |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (const ViewEdgeRow& r : result.view_edges)
        out << "| " << r.scene << " | " << fmt("%.1f", r.elevation_deg) << " | " << (r.view_splits ? "yes" : "no") << " | "
            << fmt("%.2f", r.strips_mean) << " | "
            << fmt("%.1f %%", 100.0 * r.split_share) << " | " << fmt("%.2f", r.baseline.median_ms) << " | "
            << fmt("%.3f", r.unfiltered_ratio()) << " | " << fmt("%.3f", r.filtered_ratio()) << " | "
            << sci(r.edge_unfiltered) << " | " << sci(r.edge_filtered) << " |\n";

    out << "\n## The brute force at equal error\n\n"
        << "The splat's N and frame time at each closed form's rel-L1, and the ratio of the times "
           "(goal: at least 1000x); for closed forms better than 1e-2, also at 1e-2 (a visible-noise level: "
           "the closed form is at least that good, so that ratio is a lower bound of its advantage). "
           "Extrapolated past the largest N measured with rel-L1 ~ N^-1/2 and time linear in N. A rel-L1 "
           "above 1 is worse than an all-black map (the paper's sphere model, whose flat tangency disc "
           "concentrates what the sphere spreads): any splat matches it.\n\n"
        << "| scene | closed form | at rel-L1 | its ms | splat N | splat ms | time ratio | how |\n"
           "|---|---|---|---|---|---|---|---|\n";
    for (const EqualError& e : result.equal)
        out << "| " << e.scene << " | " << e.method << " | " << sci(e.target_rel_l1) << " | " << fmt("%.2f", e.method_ms)
            << " | " << (e.how == "measured" ? "<= " : "") << n_text(e.splat_samples) << " | "
            << (e.how == "measured" ? "<= " : "") << sci(e.splat_ms) << " | " << (e.how == "measured" ? "<= " : "")
            << sci(e.ratio) << " | " << e.how << " |\n";

    out << "\n## Composition and culling\n\n"
        << "Exact method, real-time pass. composed: culled, only the kinds the scene uses compiled in (the "
           "default); no_cull: every object compiled in and drawn; everything: no culling and both kinds "
           "compiled in (a zero-reflectance object of a missing kind added and drawn).\n\n"
        << "| scene | variant | circles, spheres drawn | ms / frame | x baseline |\n|---|---|---|---|---|\n";
    for (const BenchRow& r : result.rows) {
        if (r.kind != "multi") continue;
        out << "| " << r.scene << " | " << (r.method == "baseline" ? "baseline" : r.variant) << " | "
            << (r.method == "baseline" ? "" : std::to_string(r.drawn_circles) + ", " + std::to_string(r.drawn_spheres))
            << " | " << fmt("%.2f", r.time.median_ms) << " | " << fmt("%.2f", r.ratio()) << " |\n";
    }
    out << "\n## Objects that block each other\n\n"
        << "Exact method, real-time pass (1 sample), the whole floor map timed. occlusion_pairs: the segment tests of "
           "the (term, blocker) pairs the host decides may block (the default); occlusion_every: every pair's test "
           "compiled in; occlusion_off: today's additive map. rel-L1 against the exact double reference with "
           "occlusion, from the floor command's pixel means.\n\n"
        << "| scene | variant | ms / frame | x baseline | rel-L1 | IoU |\n|---|---|---|---|---|---|\n";
    for (const BenchRow& r : result.rows) {
        if (r.kind != "occlusion") continue;
        out << "| " << r.scene << " | " << (r.method == "baseline" ? "baseline" : r.variant) << " | "
            << fmt("%.2f", r.time.median_ms) << " | " << fmt("%.2f", r.ratio()) << " | "
            << (r.has_error ? sci(r.error.rel_l1) : "") << " | " << (r.has_error ? fmt("%.4f", r.error.iou) : "")
            << " |\n";
    }
    write_footprint_table(out, result.footprints);
    out << "\n## Device-independent cost: instructions of the optimized SPIR-V\n\n";
    if (result.costs.empty()) {
        out << "Not measured: " << result.costs_missing << ".\n";
    } else {
        out << "The real-time floor's fragment shader (1 sample, 1 light's direct irradiance) as Vulkan GLSL 450, "
               "through `glslangValidator -V`, every loop marked Unroll, then `spirv-opt -O` (which unrolls loops of "
               "constant trip count only when so marked); counted per SPIR-V instruction, whatever its vector width. "
               "Transcendental: GLSL.std.450 trig, exp, log, pow, sqrt, inversesqrt, length, distance, normalize, and "
               "every division (a reciprocal on the GPU's special-function unit); texture: OpImage* that sample, fetch, "
               "read or query; branch: OpBranchConditional, OpSwitch, OpKill; ALU: the other arithmetic, comparison, "
               "logic, conversion and GLSL.std.450 instructions; not counted: loads, access chains, composites, phis, "
               "labels. Counts are of every block (both sides of a branch), except where the path column says the "
               "cheapest path (a fragment that skips the solve). Term: less the empty floor (the first row), i.e. the "
               "term once; the sphere's object loop (its `continue` keeps it a loop, one trip) is compared with the "
               "empty floor compiled with its loops kept. Paths: counted instructions on the cheapest and the dearest "
               "path from the first block to a return.\n\n"
            << "| case | ALU | transc. | texture | branch | term: ALU | transc. | texture | branch | paths | loops left "
               "| what |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const CostRow& r : result.costs) {
            const InstructionMix &f = r.fragment, &t = r.term;
            out << "| " << r.source.name << " | " << f.alu << " | " << f.transcendental << " | " << f.texture << " | "
                << f.branch << " | " << t.alu << " | " << t.transcendental << " | " << t.texture << " | " << t.branch
                << " | " << r.cost.shortest_path.counted() << "-" << r.cost.longest_path.counted() << " | "
                << r.cost.loops_left << " | " << r.source.what << " |\n";
        }
    }
    write_targets_section(out, result.aco);
    write_aco_section(out, result.aco);
    out << "\nFiles: results.csv (every row, all columns), error_vs_time.png (log-log rel-L1 against ms per "
           "frame; one panel per object type), shader_cost.csv (the instruction counts above)"
        << (result.aco.rows.empty() ? "" : ", aco_cost.csv (ACO's statistics, every family)") << ".\n";
    write_file_atomic(path, out.str());
}

std::string cpu_description() {
    std::ifstream in("/proc/cpuinfo");
    std::string line, model = "unknown CPU";
    while (std::getline(in, line))
        if (line.rfind("model name", 0) == 0) {
            model = line.substr(line.find(':') + 2);
            break;
        }
    return model + ", " + std::to_string(std::thread::hardware_concurrency()) + " threads";
}

std::string load_average() {
    std::ifstream in("/proc/loadavg");
    std::string first;
    return in >> first ? first : "?";
}

std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
    return buf;
}

}  // namespace srefl::bench
