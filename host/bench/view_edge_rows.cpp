#include "bench/view_edge_rows.hpp"

#include "compose/shader_compose.hpp"
#include "gl/view_pass.hpp"
#include "reference/floor_map.hpp"

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>

namespace srefl::bench {
namespace {

// The disc of tests/gl/test_filtered_edge.cpp's views: r 0.5 at (0.2, 2, -0.1), light (0.4, 1.2, 0.3).
Scene disc_scene(glm::dvec3 eye) {
    Scene s;
    s.lights = {Light{{0.4, 1.2, 0.3}, 1.0}};
    Object o;
    o.center = {0.2, 2.0, -0.1}, o.radius = 0.5;
    s.objects = {o};
    s.camera.position = eye, s.camera.target = {-0.3, 0.0, -1.1}, s.camera.fov_deg = 30.0;
    return s;
}

// Where the ray through window point (x, y) (pixels, row 0 at the top) meets the floor, relative
// to the view's origin; nullopt above the horizon.
std::optional<glm::dvec3> floor_hit(const glm::dmat4& unclip, double x, double y, int w, int h) {
    const double cx = 2.0 * x / w - 1.0, cy = 1.0 - 2.0 * y / h;
    const glm::dvec4 n = unclip * glm::dvec4(cx, cy, -1, 1), f = unclip * glm::dvec4(cx, cy, 1, 1);
    const glm::dvec3 p0 = glm::dvec3(n) / n.w, p1 = glm::dvec3(f) / f.w;
    if (!(p0.y > 0.0 && p1.y < 0.0)) return std::nullopt;
    return p0 + (p1 - p0) * (p0.y / (p0.y - p1.y));
}

// The view's tone curve (view/floor.frag.glsl) inverted: E at byte v.
double view_irradiance(int v, double albedo, double exposure) {
    const double c = v / 255.0;
    const double y = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    const double x = y < 1.0 ? y / (1.0 - y) : 1e30;
    return x / (albedo * 0.31830988618 * exposure);
}

// The strips glsl/floor/pixel_footprint.glsl takes at each floor pixel of a w x h view where the
// view splits (view_footprint_aspect): from the exact steps (central differences of the ray's
// hit, 1e-3 pixel), the same rule.
void count_strips(const Scene& scene, int w, int h, double& mean, double& share) {
    const glm::dvec3 origin = view_origin(scene);
    const glm::dmat4 unclip = glm::inverse(view_clip_matrix(scene.camera, origin, w, h));
    double strips = 0.0;
    long long floor = 0, split = 0;
    const double e = 1e-3;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const double x = i + 0.5, y = j + 0.5;
            const auto xm = floor_hit(unclip, x - e, y, w, h), xp = floor_hit(unclip, x + e, y, w, h);
            const auto ym = floor_hit(unclip, x, y - e, w, h), yp = floor_hit(unclip, x, y + e, w, h);
            if (!xm || !xp || !ym || !yp) continue;
            const glm::dvec3 Fx = (*xp - *xm) / (2 * e), Fy = (*yp - *ym) / (2 * e);
            const double longer2 = std::max(glm::dot(Fx, Fx), glm::dot(Fy, Fy)), area = glm::length(glm::cross(Fx, Fy));
            const double most = kFootprintMaxStrips;
            const double k = area > 0.0 ? std::clamp(std::ceil(longer2 / (kFootprintStripAspect * area)), 1.0, most) : most;
            strips += k, ++floor, split += k > 1.0;
        }
    mean = floor > 0 ? strips / double(floor) : 1.0;
    share = floor > 0 ? double(split) / double(floor) : 0.0;
}

// Rel-L1 of the unfiltered and filtered views over the partly lit pixels of a w x h view: those
// whose 4 x 4 rays see both lit and unlit floor, each against the mean of 32 x 32 rays.
void edge_errors(const Scene& scene, int w, int h, ViewEdgeRow& r) {
    const glm::dvec3 origin = view_origin(scene);
    const glm::dmat4 unclip = glm::inverse(view_clip_matrix(scene.camera, origin, w, h));
    auto rays = [&](int i, int j, int k, bool& lit, bool& dark) {
        double e = 0.0;
        for (int b = 0; b < k; ++b)
            for (int a = 0; a < k; ++a) {
                const auto F = floor_hit(unclip, i + (a + 0.5) / k, j + (b + 0.5) / k, w, h);
                const double v = F ? ref::floor_irradiance(scene, Method::exact, origin + *F) : 0.0;
                (v > 0.0 ? lit : dark) = true;
                e += v;
            }
        return e / (k * k);
    };
    std::vector<double> mean(size_t(w) * h, -1.0);  // -1: not an edge pixel
    double peak = 0.0;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            bool lit = false, dark = false;
            const double coarse = rays(i, j, 4, lit, dark);
            peak = std::max(peak, coarse);
            if (lit && dark) mean[size_t(j) * w + i] = rays(i, j, 32, lit, dark);
        }
    ViewSettings settings;
    settings.reflection_only = true;
    settings.exposure = peak > 0.0 ? 3.0 / (scene.floor_albedo * 0.31830988618 * peak) : 1.0;
    std::vector<std::uint8_t> shot[2];
    for (int f = 0; f < 2; ++f) {
        settings.filtered_edges = f == 1;
        ViewPass pass(w, h);
        pass.draw(scene, settings);
        shot[f] = pass.read_rgb();
    }
    double err[2] = {0.0, 0.0}, sum = 0.0;
    for (size_t p = 0; p < mean.size(); ++p) {
        if (mean[p] < 0.0) continue;
        ++r.edge_pixels, sum += mean[p];
        for (int f = 0; f < 2; ++f)
            err[f] += std::abs(view_irradiance(shot[f][3 * p], scene.floor_albedo, settings.exposure) - mean[p]);
    }
    r.error_width = w, r.error_height = h;
    r.edge_unfiltered = sum > 0.0 ? err[0] / sum : 0.0;
    r.edge_filtered = sum > 0.0 ? err[1] / sum : 0.0;
}

}  // namespace

std::vector<ViewEdgeRow> view_edge_rows(int width, int height, bool quick, int warmup, int min_reps, int max_reps,
                                        double budget_s) {
    struct View {
        const char* name;
        double eye_y;  // the eye at (0, eye_y, 4), the target (-0.3, 0, -1.1): 5.11 away on the floor
    };
    std::vector<View> views = {{"view_edge_45deg", 5.11}, {"view_edge_10deg", 0.9}, {"view_edge_3deg", 0.27},
                               {"view_edge_1deg", 0.09}};
    if (quick) views = {views[0], views[2]};
    std::vector<ViewEdgeRow> rows;
    for (const View& v : views) {
        const Scene scene = disc_scene({0.0, v.eye_y, 4.0});
        Scene empty = scene;
        empty.objects.clear();
        ViewEdgeRow r;
        r.scene = v.name;
        r.elevation_deg = std::atan2(v.eye_y, std::hypot(0.3, 5.1)) * 57.29577951308232;
        r.width = width, r.height = height;
        ViewSettings plain, filtered;
        plain.reflection_only = filtered.reflection_only = true;
        plain.exposure = filtered.exposure = 1.0;
        plain.filtered_edges = false;
        ViewPass base_pass(width, height), plain_pass(width, height), filtered_pass(width, height);
        const std::vector<FrameTime> t = time_interleaved(
            {[&] { base_pass.draw(empty, plain); }, [&] { plain_pass.draw(scene, plain); },
             [&] { filtered_pass.draw(scene, filtered); }},
            warmup, min_reps, max_reps, budget_s);
        r.baseline = t[0], r.unfiltered = t[1], r.filtered = t[2];
        r.view_splits = view_splits_footprints(scene, width, height);
        if (r.view_splits) count_strips(scene, width, height, r.strips_mean, r.split_share);
        edge_errors(scene, 320, 180, r);
        std::fprintf(stderr,
                     "[bench] view edge %-16s %4.1f deg: %s, %.2f strips a floor pixel (%.1f %% split); baseline %.2f ms, "
                     "unfiltered x%.3f, filtered x%.3f; edge rel-L1 %.2e (unfiltered %.2e) over %d px\n",
                     r.scene.c_str(), r.elevation_deg, r.view_splits ? "split compiled" : "one evaluation", r.strips_mean,
                     100.0 * r.split_share, r.baseline.median_ms,
                     r.unfiltered_ratio(), r.filtered_ratio(), r.edge_filtered, r.edge_unfiltered, r.edge_pixels);
        rows.push_back(r);
    }
    return rows;
}

}  // namespace srefl::bench
