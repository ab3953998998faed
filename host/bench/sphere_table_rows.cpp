#include "bench/sphere_table_rows.hpp"

#include "bench/frame_timer.hpp"
#include "gl/map_pass.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace srefl::bench {
namespace {

MapPassOptions lit_floor(int sphere_table) {
    MapPassOptions o;
    o.subsamples = 1;  // real time: one evaluation a fragment
    o.direct_light = true;
    o.sphere_table = sphere_table;
    return o;
}

std::string fmt(const char* f, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

}  // namespace

std::vector<int> sphere_table_sides(bool quick) {
    return quick ? std::vector<int>{64, 256} : std::vector<int>{64, 128, 256, 512, 1024};
}

void append_sphere_table_rows(const BenchScene& s, const FloorGrid& grid, const FloorGrid& error_grid,
                              const Image& reference, bool quick, const InterleavedTimer& time,
                              std::vector<BenchRow>& rows) {
    Scene empty = s.scene;
    empty.objects.clear();
    const std::vector<int> sides = sphere_table_sides(quick);
    MapPass lit(empty, Method::exact, grid, lit_floor(0)), solve(s.scene, Method::exact, grid, lit_floor(0));
    std::vector<std::unique_ptr<MapPass>> tables;
    std::vector<std::function<void()>> draws = {[&] { lit.draw(); }, [&] { solve.draw(); }};
    for (int n : sides) {
        tables.push_back(std::make_unique<MapPass>(s.scene, Method::exact, grid, lit_floor(n)));
        MapPass* p = tables.back().get();
        draws.push_back([p] { p->draw(); });
    }
    const std::vector<FrameTime> times = time(draws);
    auto row = [&](const std::string& variant, const MapPass& pass, const FrameTime& t) {
        BenchRow r;
        r.scene = s.name, r.kind = s.kind, r.method = "exact", r.variant = variant;
        r.objects = int(s.scene.objects.size());
        r.drawn_spheres = pass.variant().spheres;
        r.width = grid.width, r.height = grid.height;
        r.time = t;
        r.baseline_ms = times[0].median_ms;
        r.shader = pass.variant();
        return r;
    };
    rows.push_back(row("lit_floor", lit, times[0]));
    rows.push_back(row("solve", solve, times[1]));
    for (size_t k = 0; k < sides.size(); ++k) {
        BenchRow r = row("table_" + std::to_string(sides[k]), *tables[k], times[2 + k]);
        r.fill = time_frames([&] { tables[k]->fill_sphere_tables(); }, 1, 3, 5, 0.0);
        MapPassOptions mean;  // the floor command's pixel means, the table read at every sub-sample
        mean.sphere_table = sides[k];
        r.error = compare_maps(MapPass(s.scene, Method::exact, error_grid, mean).render(), reference);
        r.has_error = true;
        r.error_width = error_grid.width, r.error_height = error_grid.height;
        std::fprintf(stderr, "[bench] %-18s exact    %-10s %8.2f ms (x%.2f of the lit floor %.2f ms; the solve x%.2f), "
                             "fill %.2f ms, rel-L1 %.3g\n",
                     s.name.c_str(), r.variant.c_str(), r.time.median_ms, r.ratio(), r.baseline_ms,
                     times[1].median_ms / times[0].median_ms, r.fill.median_ms, r.error.rel_l1);
        rows.push_back(r);
    }
}

void write_sphere_table_section(std::ostream& out, const std::vector<BenchRow>& rows) {
    out << "\n## The exact sphere in one fetch\n\n"
        << "The exact sphere's field tabulated per light x sphere over the warped floor uv = 1/2 + e/(2 (1 + |e|)), e = d/c "
           "(docs/physics.md, \"The sphere in one fetch\"), filled by the exact solver on the GPU, read with one "
           "bilinear fetch a fragment. Lit floor: the real-time pass with the lights' direct irradiance and no "
           "reflection; solve: the same with the exact sphere solved per fragment (the default); table n: the "
           "same read from n x n tables. Fill: filling every table once (what a moved light or sphere costs, not "
           "paid while they stand still). rel-L1: the floor command's map with the table against the double "
           "reference.\n\n"
        << "| scene | variant | ms / frame | x lit floor | fill ms | rel-L1 |\n|---|---|---|---|---|---|\n";
    for (const BenchRow& r : rows) {
        const bool table = r.variant.rfind("table_", 0) == 0;
        if (!table && r.variant != "lit_floor" && r.variant != "solve") continue;
        out << "| " << r.scene << " | " << (table ? "table " + r.variant.substr(6) : r.variant) << " | "
            << fmt("%.2f", r.time.median_ms) << " | " << fmt("%.2f", r.ratio()) << " | "
            << (table ? fmt("%.2f", r.fill.median_ms) : "") << " | " << (r.has_error ? fmt("%.3g", r.error.rel_l1) : "")
            << " |\n";
    }
}

}  // namespace srefl::bench
