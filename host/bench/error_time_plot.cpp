#include "bench/error_time_plot.hpp"

#include "bench/canvas.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace srefl::bench {
namespace {

constexpr Rgb kWhite{255, 255, 255}, kBlack{0, 0, 0}, kGrid{225, 225, 225}, kGrey{120, 120, 120};

Rgb method_colour(const std::string& m) {
    if (m == "splat") return {31, 119, 180};
    if (m == "paper") return {230, 110, 0};
    if (m == "table") return {150, 60, 180};  // the exact sphere tabulated (variant table_N)
    return {30, 150, 30};  // exact
}

Rgb lighten(Rgb c, double f) {  // f = 0: c, f = 1: white
    auto mix = [f](int v) { return std::uint8_t(v + (255 - v) * f); };
    return {mix(c.r), mix(c.g), mix(c.b)};
}

const Marker kSceneMarkers[] = {Marker::circle, Marker::square, Marker::triangle, Marker::diamond};

struct Axes {
    int x0, y0, x1, y1;           // the plot area in pixels (y0 top)
    double lx0, lx1, ly0, ly1;    // log10 ranges
    double px(double t) const { return x0 + (std::log10(t) - lx0) / (lx1 - lx0) * (x1 - x0); }
    double py(double e) const { return y1 - (std::log10(e) - ly0) / (ly1 - ly0) * (y1 - y0); }
};

std::string decade(int e) { return "10^" + std::to_string(e); }

void panel(Canvas& c, const Axes& a, const std::string& kind, const std::vector<BenchRow>& rows) {
    std::vector<std::string> scenes;
    std::vector<double> baselines;
    for (const BenchRow& r : rows) {
        if (r.kind != kind || r.variant != "composed") continue;
        if (std::find(scenes.begin(), scenes.end(), r.scene) == scenes.end()) scenes.push_back(r.scene);
        if (r.method == "baseline") baselines.push_back(r.time.median_ms);
    }
    // Grid and decade labels.
    for (int e = int(std::ceil(a.lx0)); e <= int(std::floor(a.lx1)); ++e) {
        const double x = a.px(std::pow(10.0, e));
        c.line(x, a.y0, x, a.y1, kGrid);
        c.text(int(x) - Canvas::text_width(decade(e)) / 2, a.y1 + 8, decade(e), kBlack);
    }
    for (int e = int(std::ceil(a.ly0)); e <= int(std::floor(a.ly1)); ++e) {
        const double y = a.py(std::pow(10.0, e));
        c.line(a.x0, y, a.x1, y, kGrid);
        c.text(a.x0 - Canvas::text_width(decade(e)) - 6, int(y) - 7, decade(e), kBlack);
    }
    c.line(a.x0, a.y1, a.x1, a.y1, kBlack, 2);
    c.line(a.x0, a.y0, a.x0, a.y1, kBlack, 2);
    c.text(a.x0, a.y0 - 26, kind == "circle" ? "CIRCLE (DISC): REL-L1" : "SPHERE: REL-L1", kBlack, 3);
    c.text((a.x0 + a.x1) / 2 - Canvas::text_width("MS PER FRAME") / 2, a.y1 + 30, "MS PER FRAME", kBlack);
    if (!baselines.empty()) {
        std::sort(baselines.begin(), baselines.end());
        const double x = a.px(baselines[baselines.size() / 2]);
        c.line(x, a.y0, x, a.y1, kGrey, 2, 6);
        c.text(int(x) + 4, a.y0 + 4, "BASELINE", kGrey);
    }
    auto clamp_e = [&](double e) { return std::max(e, std::pow(10.0, a.ly0)); };
    for (size_t s = 0; s < scenes.size(); ++s) {
        const double shade = 0.45 * s / std::max<size_t>(1, scenes.size() - 1);
        const Marker mk = kSceneMarkers[s % 4];
        std::vector<const BenchRow*> splat, table;
        for (const BenchRow& r : rows)
            if (r.scene == scenes[s] && r.has_error) {
                if (r.method == "splat") splat.push_back(&r);
                else if (r.variant.rfind("table_", 0) == 0) table.push_back(&r);
                else  // paper larger, under exact: both stay visible where they coincide
                    c.marker(a.px(r.time.median_ms), a.py(clamp_e(r.error.rel_l1)), mk, r.method == "paper" ? 10 : 6,
                             lighten(method_colour(r.method), shade));
            }
        std::sort(splat.begin(), splat.end(), [](auto* p, auto* q) { return p->samples < q->samples; });
        const Rgb col = lighten(method_colour("splat"), shade);
        for (size_t k = 0; k < splat.size(); ++k) {
            const double x = a.px(splat[k]->time.median_ms), y = a.py(clamp_e(splat[k]->error.rel_l1));
            if (k > 0)
                c.line(a.px(splat[k - 1]->time.median_ms), a.py(clamp_e(splat[k - 1]->error.rel_l1)), x, y, col, 2);
            c.marker(x, y, mk, 5, col);
        }
        // The tables in the order of their side, joined (rows come so): error against time as n grows.
        for (size_t k = 0; k < table.size(); ++k) {
            const double x = a.px(table[k]->time.median_ms), y = a.py(clamp_e(table[k]->error.rel_l1));
            if (k > 0)
                c.line(a.px(table[k - 1]->time.median_ms), a.py(clamp_e(table[k - 1]->error.rel_l1)), x, y,
                       lighten(method_colour("table"), shade), 2);
            c.marker(x, y, mk, 5, lighten(method_colour("table"), shade));
        }
        // Legend: the scene's marker and name.
        const int ly = a.y1 + 60 + 22 * int(s);  // under the panel, clear of the data
        c.marker(a.x0 + 8, ly + 6, mk, 6, kGrey);
        c.text(a.x0 + 20, ly, scenes[s], kBlack);
    }
}

}  // namespace

void write_error_time_plot(const std::string& path, const std::vector<BenchRow>& rows) {
    const int W = 1500, H = 800;
    Canvas c(W, H, kWhite);
    const char* kinds[2] = {"circle", "sphere"};
    for (int p = 0; p < 2; ++p) {
        double t_lo = 1e300, t_hi = 0, e_lo = 1e300, e_hi = 0;
        for (const BenchRow& r : rows) {
            if (r.kind != kinds[p]) continue;
            t_lo = std::min(t_lo, r.time.median_ms), t_hi = std::max(t_hi, r.time.median_ms);
            if (r.has_error && r.error.rel_l1 > 0) e_lo = std::min(e_lo, r.error.rel_l1), e_hi = std::max(e_hi, r.error.rel_l1);
        }
        if (t_hi <= 0) t_lo = 1, t_hi = 10;
        if (e_hi <= 0) e_lo = 1e-3, e_hi = 1;
        Axes a{110 + p * (W / 2), 80, (p + 1) * (W / 2) - 30, H - 160,
               std::floor(std::log10(t_lo)), std::ceil(std::log10(t_hi) + 1e-9),
               std::floor(std::log10(e_lo)), std::ceil(std::log10(e_hi) + 1e-9)};
        if (a.lx1 - a.lx0 < 1) a.lx1 = a.lx0 + 1;
        if (a.ly1 - a.ly0 < 1) a.ly1 = a.ly0 + 1;
        panel(c, a, kinds[p], rows);
    }
    // Method legend along the top.
    int x = 20;
    c.text(x, 12, "REL-L1 AGAINST THE DOUBLE EXACT MAP VS MS PER FRAME:", kBlack);
    x += Canvas::text_width("REL-L1 AGAINST THE DOUBLE EXACT MAP VS MS PER FRAME:") + 16;
    for (const char* m : {"splat", "paper", "exact", "table"}) {
        const std::string what = std::string(m) == "splat"   ? "splat (N = 1E3, 1E4, ...)"
                                 : std::string(m) == "table" ? "sphere table (N = 64 ... 1024, lit floor)"
                                                             : m;
        c.fill_rect(x, 12, x + 14, 26, method_colour(m));
        c.text(x + 20, 12, what, kBlack);
        x += 20 + Canvas::text_width(what) + 24;
    }
    c.write_png(path);
}

}  // namespace srefl::bench
