#include "bench/bench_runner.hpp"

#include "bench/sphere_table_rows.hpp"
#include "bench/suite.hpp"
#include "gl/map_pass.hpp"
#include "gl/splat_pass.hpp"
#include "reference/floor_map.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

namespace srefl::bench {
namespace {

using clock = std::chrono::steady_clock;

double seconds_since(clock::time_point t0) { return std::chrono::duration<double>(clock::now() - t0).count(); }

struct Timing {
    int warmup, min_reps, max_reps;
    double budget_s;
};

FrameTime time_pass(const std::function<void()>& draw, const Timing& t) {
    return time_frames(draw, t.warmup, t.min_reps, t.max_reps, t.budget_s);
}

BenchRow row_of(const BenchScene& s, const std::string& method, const FloorGrid& grid) {
    BenchRow r;
    r.scene = s.name, r.kind = s.kind, r.method = method;
    r.objects = int(s.scene.objects.size());
    r.width = grid.width, r.height = grid.height;
    return r;
}

void print(const BenchRow& r) {
    std::fprintf(stderr, "[bench] %-18s %-8s %-10s", r.scene.c_str(), r.method.c_str(), r.variant.c_str());
    if (r.method == "splat") std::fprintf(stderr, " N=%-9lld", r.samples);
    std::fprintf(stderr, " %8.2f ms (x%.2f of baseline %.2f ms, %d reps)", r.time.median_ms, r.ratio(), r.baseline_ms,
                 r.time.reps);
    if (r.has_error) std::fprintf(stderr, "  rel-L1 %.3g  max %.3g  IoU %.4f", r.error.rel_l1, r.error.rel_max, r.error.iou);
    std::fprintf(stderr, "\n");
}

// The scene's baseline row (the pass with no object, timed first; its shader where `pass`), added
// and printed.
BenchRow baseline_row(const BenchScene& s, const FloorGrid& grid, const FrameTime& time, const MapPass* pass,
                      std::vector<BenchRow>& rows) {
    BenchRow base = row_of(s, "baseline", grid);
    base.time = time;
    base.baseline_ms = base.time.median_ms;
    if (pass) base.shader = pass->variant();
    rows.push_back(base);
    print(base);
    return base;
}

// The real-time floor pass's options (one evaluation a fragment), each named.
MapPassOptions real_time(bool cull = true) {
    MapPassOptions o;
    o.subsamples = 1;
    o.cull = cull;
    return o;
}
MapPassOptions with_direct_light(MapPassOptions o) {
    o.direct_light = true;
    return o;
}
MapPassOptions with_sphere_cutoff(MapPassOptions o, double epsilon) {
    o.sphere_cutoff = epsilon;
    return o;
}
MapPassOptions with_sphere_steps(MapPassOptions o, int steps) {
    o.sphere_steps = steps;
    return o;
}

void accuracy_scene(const BenchScene& s, const BenchOptions& o, const Timing& timing, std::vector<BenchRow>& rows) {
    const FloorGrid grid = grid_of(s, o.width, o.height);
    const FloorGrid error_grid = o.quick && s.quick_error_width > 0
                                     ? grid_of(s, s.quick_error_width, s.quick_error_height)
                                     : grid_of(s, std::max(8, o.width / kErrorScale), std::max(8, o.height / kErrorScale));
    const auto t0 = clock::now();
    const Image reference = ref::floor_map(s.scene, Method::exact, error_grid);
    std::fprintf(stderr, "[bench] %s: %s\n[bench] %s: reference %dx%d (double, exact) in %.1f s\n", s.name.c_str(),
                 s.note.c_str(), s.name.c_str(), error_grid.width, error_grid.height, seconds_since(t0));

    // The baseline and the closed forms, timed interleaved (frame_timer.hpp).
    Scene empty = s.scene;
    empty.objects.clear();
    MapPass base_pass(empty, Method::exact, grid, real_time());
    MapPass paper_pass(s.scene, Method::paper, grid, real_time());  // real time: 1 sample
    MapPass exact_pass(s.scene, Method::exact, grid, real_time());
    // The same three on a floor that also shows the lights' direct irradiance: what an app's
    // floor pass computes anyway, so the reflection's cost is seen against a shaded floor too.
    const MapPassOptions direct = with_direct_light(real_time());
    MapPass base_direct(empty, Method::exact, grid, direct), paper_direct(s.scene, Method::paper, grid, direct),
        exact_direct(s.scene, Method::exact, grid, direct);
    // Spheres: the exact method with its early-out past E < 1e-3 of the peak (issue 6).
    const MapPassOptions cutoff = with_sphere_cutoff(real_time(), 1e-3);
    MapPass exact_cut(s.scene, Method::exact, grid, cutoff);
    // Spheres: the exact solver with 1 and 3 Halley steps beside the default 2.
    MapPass exact_1(s.scene, Method::exact, grid, with_sphere_steps(real_time(), 1));
    MapPass exact_3(s.scene, Method::exact, grid, with_sphere_steps(real_time(), 3));
    const std::vector<FrameTime> times = time_interleaved(
        {[&] { base_pass.draw(); }, [&] { paper_pass.draw(); }, [&] { exact_pass.draw(); },
         [&] { base_direct.draw(); }, [&] { paper_direct.draw(); }, [&] { exact_direct.draw(); },
         [&] { exact_cut.draw(); }, [&] { exact_1.draw(); }, [&] { exact_3.draw(); }},
        timing.warmup, timing.min_reps, timing.max_reps, 9 * timing.budget_s);
    const BenchRow base = baseline_row(s, grid, times[0], &base_pass, rows);
    for (Method m : {Method::paper, Method::exact}) {
        BenchRow r = row_of(s, to_string(m), grid);
        const MapPass& timed = m == Method::paper ? paper_pass : exact_pass;
        r.drawn_circles = timed.variant().circles, r.drawn_spheres = timed.variant().spheres;
        r.shader = timed.variant();
        r.time = times[m == Method::paper ? 1 : 2];
        MapPass mean_pass(s.scene, m, error_grid);  // the floor command's pixel means
        r.error = compare_maps(mean_pass.render(), reference);
        r.has_error = true;
        r.error_width = error_grid.width, r.error_height = error_grid.height;
        r.baseline_ms = base.time.median_ms;
        rows.push_back(r);
        print(r);
    }
    // The sphere's variants of the exact pass: its cutoff, and 1 and 3 Halley steps. The error
    // comes from the floor command's map with the same options.
    auto sphere_variant = [&](const char* variant, const FrameTime& time, MapPassOptions mean, const MapPass& timed) {
        BenchRow r = row_of(s, "exact", grid);
        r.variant = variant;
        r.shader = timed.variant();
        r.drawn_spheres = exact_cut.variant().spheres;
        r.time = time;
        r.error = compare_maps(MapPass(s.scene, Method::exact, error_grid, mean).render(), reference);
        r.has_error = true;
        r.error_width = error_grid.width, r.error_height = error_grid.height;
        r.baseline_ms = base.time.median_ms;
        rows.push_back(r);
        print(r);
    };
    if (s.kind == "sphere") {
        MapPassOptions mean;
        mean.sphere_cutoff = 1e-3;
        sphere_variant("cutoff_1e-3", times[6], mean, exact_cut);
        mean.sphere_cutoff = 0.0;
        mean.sphere_steps = 1;
        sphere_variant("halley_1", times[7], mean, exact_1);
        mean.sphere_steps = 3;
        sphere_variant("halley_3", times[8], mean, exact_3);
    }
    for (int k = 0; k < 3; ++k) {
        BenchRow r = row_of(s, k == 0 ? "baseline" : k == 1 ? "paper" : "exact", grid);
        r.variant = "direct_light";
        r.shader = (k == 0 ? base_direct : k == 1 ? paper_direct : exact_direct).variant();
        r.time = times[3 + k];
        r.baseline_ms = times[3].median_ms;
        rows.push_back(r);
        print(r);
    }

    if (s.kind == "sphere")
        append_sphere_table_rows(s, grid, error_grid, reference, o.quick, [&](const std::vector<std::function<void()>>& draws) {
            return time_interleaved(draws, timing.warmup, timing.min_reps, timing.max_reps, draws.size() * timing.budget_s);
        }, rows);

    // The splat's noise depends on photons per pixel: on the error grid, N scaled by the pixel
    // ratio gives the timed map's statistics (kErrorScale^2 fewer photons for as many fewer pixels).
    const double pixel_ratio = double(error_grid.width) * error_grid.height / (double(grid.width) * grid.height);
    // The GPU brute force intersects discs and spheres only: no splat rows for the other kinds
    // (lights with a size it takes: they emit from their sphere's surface).
    const bool splat_takes_it = s.kind != "polygon" && s.kind != "cylinder";
    const long long max_n = !splat_takes_it ? 0 : o.quick ? 100'000 : 100'000'000;
    for (long long n = 1000; n <= max_n; n *= 10) {
        BenchRow r = row_of(s, "splat", grid);
        r.samples = n;
        {
            SplatPass pass(s.scene, grid, n);
            r.time = time_pass([&] { pass.draw(); }, timing);
        }
        r.error_samples = std::max(1ll, (long long)std::llround(n * pixel_ratio));
        r.error = compare_maps(SplatPass(s.scene, error_grid, r.error_samples).render(), reference);
        r.has_error = true;
        r.error_width = error_grid.width, r.error_height = error_grid.height;
        r.baseline_ms = base.time.median_ms;
        rows.push_back(r);
        print(r);
        // The time budget: 1e8 only where it is quick. --quick stops at 1e5 anyway and measures
        // every N, however loaded the machine (CI runs it beside the sanitized tests).
        if (!o.quick && r.time.median_ms > 1500.0) break;
    }
}

// The filtered edges (issue 11): the real-time pass (one evaluation a pixel) with and without
// MapPassOptions::filtered_edges, for each method whose edge it changes (the disc: exact, whose
// horizontal disc is also the paper's; the sphere: paper, whose tangency disc has the hard
// edge, and exact, whose field falls to 0 and which the filter leaves as it is), timed
// interleaved with the baseline. Error: rel-L1 against the floor command's map on the GPU (pixel
// means, 32x32 at edges; exact coverage, the same closed forms), on the error grid.
void edge_scene(const BenchScene& s, const BenchOptions& o, const Timing& timing, std::vector<BenchRow>& rows) {
    const FloorGrid grid = grid_of(s, o.width, o.height);
    const FloorGrid error_grid = grid_of(s, std::max(8, o.width / kErrorScale), std::max(8, o.height / kErrorScale));
    std::fprintf(stderr, "[bench] %s: %s\n", s.name.c_str(), s.note.c_str());
    const bool sphere = s.scene.objects.at(0).type == ObjectType::sphere;
    const std::vector<Method> methods = sphere ? std::vector<Method>{Method::paper, Method::exact}
                                               : std::vector<Method>{Method::exact};
    Scene empty = s.scene;
    empty.objects.clear();
    MapPass base_pass(empty, Method::exact, grid, real_time());
    std::vector<std::unique_ptr<MapPass>> passes;
    std::vector<std::function<void()>> draws = {[&] { base_pass.draw(); }};
    for (Method m : methods)
        for (bool filtered : {false, true}) {
            MapPassOptions opt = real_time();
            opt.filtered_edges = filtered;
            passes.push_back(std::make_unique<MapPass>(s.scene, m, grid, opt));
            MapPass* p = passes.back().get();
            draws.push_back([p] { p->draw(); });
        }
    const std::vector<FrameTime> times =
        time_interleaved(draws, timing.warmup, timing.min_reps, timing.max_reps, double(draws.size()) * timing.budget_s);
    const BenchRow base = baseline_row(s, grid, times[0], &base_pass, rows);
    size_t k = 0;
    for (Method m : methods) {
        const Image reference = MapPass(s.scene, m, error_grid).render();  // the refined pixel means
        for (bool filtered : {false, true}) {
            BenchRow r = row_of(s, to_string(m), grid);
            r.variant = filtered ? "edge_filtered" : "edge_unfiltered";
            r.shader = passes[k]->variant();
            r.drawn_circles = r.shader->circles, r.drawn_spheres = r.shader->spheres;
            r.time = times[1 + k];
            MapPassOptions opt = real_time();
            opt.filtered_edges = filtered;
            r.error = compare_maps(MapPass(s.scene, m, error_grid, opt).render(), reference);
            r.has_error = true;
            r.error_width = error_grid.width, r.error_height = error_grid.height;
            r.baseline_ms = base.time.median_ms;
            rows.push_back(r);
            print(r);
            ++k;
        }
    }
}

// A light with a size on the exact sphere: the real-time pass (one evaluation a pixel) with the
// point formula at the light's center (the scene with radius 0, what the exact sphere drew before
// its integral over the mirror's normals) and with that integral, timed interleaved with the
// empty floor; error: the floor command's pixel means of each against the CPU's exact integral
// over the light's surface (ref::floor_map), on a 32x18 grid (that reference costs ~25 ms a
// sample point).
void sized_sphere_rows(const BenchScene& s, const BenchOptions& o, const Timing& timing, std::vector<BenchRow>& rows) {
    const FloorGrid grid = grid_of(s, o.width, o.height), error_grid = grid_of(s, 32, 18);
    Scene point = s.scene, empty = s.scene;
    for (Light& l : point.lights) l.radius = 0.0;
    empty.objects.clear();
    MapPass base_pass(empty, Method::exact, grid, real_time());
    MapPass center_pass(point, Method::exact, grid, real_time()), sized_pass(s.scene, Method::exact, grid, real_time());
    const std::vector<FrameTime> times = time_interleaved(
        {[&] { base_pass.draw(); }, [&] { center_pass.draw(); }, [&] { sized_pass.draw(); }}, timing.warmup,
        timing.min_reps, timing.max_reps, 3.0 * timing.budget_s);
    const Image reference = ref::floor_map(s.scene, Method::exact, error_grid);
    const struct {
        const char* variant;
        const Scene& scene;
        const MapPass& pass;
    } variants[] = {{"sized_point_at_center", point, center_pass}, {"sized_integral", s.scene, sized_pass}};
    for (int k = 0; k < 2; ++k) {
        BenchRow r = row_of(s, "exact", grid);
        r.variant = variants[k].variant;
        r.shader = variants[k].pass.variant();
        r.drawn_circles = r.shader->circles, r.drawn_spheres = r.shader->spheres;
        r.time = times[1 + k];
        r.error = compare_maps(MapPass(variants[k].scene, Method::exact, error_grid).render(), reference);
        r.has_error = true;
        r.error_width = error_grid.width, r.error_height = error_grid.height;
        r.baseline_ms = times[0].median_ms;
        rows.push_back(r);
        print(r);
    }
}

// A copy of the scene with a zero-reflectance object of each missing kind, so the pass has
// both kinds compiled in (with culling off, it draws them): "everything compiled in".
Scene with_every_kind(Scene scene) {
    bool has[2] = {false, false};
    for (const Object& o : scene.objects) has[o.type == ObjectType::sphere] = true;
    for (ObjectType t : {ObjectType::circle, ObjectType::sphere})
        if (!has[t == ObjectType::sphere]) {
            Object dummy;
            dummy.type = t, dummy.center = {0.0, 2.0, 0.0}, dummy.radius = 0.4, dummy.reflectance = 0.0;
            scene.objects.push_back(dummy);
        }
    return scene;
}

void composition_scene(const BenchScene& s, const BenchOptions& o, const Timing& timing, std::vector<BenchRow>& rows) {
    const FloorGrid grid = grid_of(s, o.width, o.height);
    std::fprintf(stderr, "[bench] %s: %s\n", s.name.c_str(), s.note.c_str());
    struct Variant {
        const char* name;
        Scene scene;
        bool cull;
    };
    const Variant variants[3] = {{"composed", s.scene, true}, {"no_cull", s.scene, false},
                                 {"everything", with_every_kind(s.scene), false}};
    Scene empty = s.scene;
    empty.objects.clear();
    MapPass base_pass(empty, Method::exact, grid, real_time());
    std::vector<std::unique_ptr<MapPass>> passes;
    std::vector<std::function<void()>> draws = {[&] { base_pass.draw(); }};
    for (const Variant& v : variants) {
        passes.push_back(std::make_unique<MapPass>(v.scene, Method::exact, grid, real_time(v.cull)));
        MapPass* p = passes.back().get();
        draws.push_back([p] { p->draw(); });
    }
    const std::vector<FrameTime> times =
        time_interleaved(draws, timing.warmup, timing.min_reps, timing.max_reps, 4 * timing.budget_s);
    const BenchRow base = baseline_row(s, grid, times[0], nullptr, rows);
    for (int k = 0; k < 3; ++k) {
        BenchRow r = row_of(s, "exact", grid);
        r.variant = variants[k].name;
        r.drawn_circles = passes[k]->variant().circles, r.drawn_spheres = passes[k]->variant().spheres;
        r.time = times[k + 1];
        r.baseline_ms = base.time.median_ms;
        rows.push_back(r);
        print(r);
    }
}

// Objects that block each other: the exact pass with occlusion composed per pair (the default),
// with every pair's test compiled in, and with occlusion off (today's additive map), timed
// interleaved on the lit floor; the errors against the exact reference with occlusion.
void occlusion_scene(const BenchScene& s, const BenchOptions& o, const Timing& timing, std::vector<BenchRow>& rows) {
    const FloorGrid grid = grid_of(s, o.width, o.height);
    const FloorGrid error_grid = grid_of(s, std::max(8, o.width / kErrorScale), std::max(8, o.height / kErrorScale));
    const auto t0 = clock::now();
    const Image reference = ref::floor_map(s.scene, Method::exact, error_grid);
    std::fprintf(stderr, "[bench] %s: %s\n[bench] %s: reference %dx%d (double, exact, occlusion) in %.1f s\n",
                 s.name.c_str(), s.note.c_str(), s.name.c_str(), error_grid.width, error_grid.height, seconds_since(t0));
    Scene empty = s.scene, off = s.scene;
    empty.objects.clear();
    off.occlusion = false;
    MapPassOptions every = real_time(), every_mean;
    every.occlusion_pairs = every_mean.occlusion_pairs = OcclusionPairs::every;
    MapPass base_pass(empty, Method::exact, grid, real_time());
    MapPass pairs_pass(s.scene, Method::exact, grid, real_time());
    MapPass every_pass(s.scene, Method::exact, grid, every);
    MapPass off_pass(off, Method::exact, grid, real_time());
    const std::vector<FrameTime> times = time_interleaved(
        {[&] { base_pass.draw(); }, [&] { pairs_pass.draw(); }, [&] { every_pass.draw(); }, [&] { off_pass.draw(); }},
        timing.warmup, timing.min_reps, timing.max_reps, 4 * timing.budget_s);
    const BenchRow base = baseline_row(s, grid, times[0], &base_pass, rows);
    const struct {
        const char* variant;
        const MapPass& timed;
        const Scene& scene;
        MapPassOptions mean;
    } variants[3] = {{"occlusion_pairs", pairs_pass, s.scene, {}},
                     {"occlusion_every", every_pass, s.scene, every_mean},
                     {"occlusion_off", off_pass, off, {}}};
    for (int k = 0; k < 3; ++k) {
        BenchRow r = row_of(s, "exact", grid);
        r.variant = variants[k].variant;
        r.drawn_circles = variants[k].timed.variant().circles, r.drawn_spheres = variants[k].timed.variant().spheres;
        r.shader = variants[k].timed.variant();
        r.time = times[1 + k];
        r.error = compare_maps(MapPass(variants[k].scene, Method::exact, error_grid, variants[k].mean).render(), reference);
        r.has_error = true;
        r.error_width = error_grid.width, r.error_height = error_grid.height;
        r.baseline_ms = base.time.median_ms;
        rows.push_back(r);
        print(r);
    }
}

}  // namespace

BenchResult run_bench(const BenchOptions& o) {
    const auto t0 = clock::now();
    const Timing timing = o.quick ? Timing{1, 5, 5, 0.0} : Timing{1, 5, 30, 0.5};
    BenchResult result;
    for (const BenchScene& s : accuracy_suite(o.quick)) accuracy_scene(s, o, timing, result.rows);
    for (const BenchScene& s : edge_suite()) {
        edge_scene(s, o, timing, result.rows);
        const bool sized = std::any_of(s.scene.lights.begin(), s.scene.lights.end(), [](const Light& l) { return l.radius > 0.0; });
        if (sized && s.scene.objects.at(0).type == ObjectType::sphere) sized_sphere_rows(s, o, timing, result.rows);
    }
    result.view_edges = view_edge_rows(o.width, o.height, o.quick, timing.warmup, timing.min_reps, timing.max_reps,
                                       3 * timing.budget_s);
    for (const BenchScene& s : composition_suite(o.quick ? std::vector<int>{1, 4} : std::vector<int>{1, 4, 16}))
        composition_scene(s, o, timing, result.rows);
    for (const BenchScene& s : occlusion_suite()) occlusion_scene(s, o, timing, result.rows);
    result.footprints = footprint_rows(o.width, o.height, timing.warmup, timing.min_reps, timing.max_reps, 3 * timing.budget_s);
    result.equal = equal_error(result.rows);
    result.costs = bench_cost_table(result.costs_missing);  // GL-free: the shaders' SPIR-V
    if (result.costs_missing.empty()) attach_shader_costs(result.rows);
    result.aco = bench_aco_table(aco_shaders(o.quick, result.rows), o.quick);  // GL-free: RADV's compiler in a child process
    result.seconds = seconds_since(t0);
    return result;
}

}  // namespace srefl::bench
