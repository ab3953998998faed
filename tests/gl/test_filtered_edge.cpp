// The real-time pass's filtered patch edges (issue 11 item 3, docs/physics.md "Filtered edges"):
// the map pass of one evaluation a pixel (MapPassOptions{subsamples = 1}) with and without
// FloorVariant::filtered_edges, against the floor map's pixel means (MapPass with the default
// subsamples: a 5 x 5 lattice a pixel, edge pixels refined to 32 x 32; the contract's exact
// coverage) of the same scene and grid.
//
// Edge pixels: those whose reference mean, over the unclipped point formula of the virtual light
// at the pixel's center (ref::point_irradiance: the mirror's whole field), is a partial coverage in
// (1e-3, 1 - 1e-3); interior pixels: coverage >= 1 - 1e-3 with all eight neighbours so (the
// curvature of the field over a pixel is ~1e-5 of it at these sizes, well inside the band).
// Figures: sum |map - ref| / sum ref over the edge pixels ("edge") and over all ("whole").
// Measured on llvmpipe (float32), edge pixels, filtered / unfiltered:
//   scene              256^2           512^2           1024^2          2048^2
//   disc_horizontal    1.77e-2/4.10e-1 1.79e-2/3.98e-1 1.76e-2/3.98e-1 1.85e-2/4.07e-1
//   disc_tilted        1.82e-2/3.80e-1 1.73e-2/4.05e-1 1.78e-2/3.93e-1 1.82e-2/4.03e-1
//   polygon_tilted     1.51e-2/4.07e-1 1.50e-2/4.07e-1 1.49e-2/4.08e-1 1.49e-2/4.08e-1
//   sphere_paper       1.93e-2/3.99e-1 1.91e-2/4.07e-1 1.91e-2/4.06e-1 1.87e-2/4.06e-1
// whole map, 256^2 -> 2048^2: disc 1.1e-4 -> 1.4e-5 (unfiltered 2.5e-3 -> 3.0e-4), tilted 1.9e-4 ->
// 2.1e-5 (3.4e-3 -> 4.5e-4), polygon 2.7e-4 -> 3.3e-5 (7.2e-3 -> 9.0e-4), paper sphere 3.3e-4 ->
// 3.9e-5 (6.2e-3 -> 8.2e-4); interior pixels change by <= 4e-7. (The polygon's corners, clipped
// exactly since srefl_disc_polygon_overlap, had the losses counted twice: 1.52e-2 and 1.54e-2 at
// 256^2 and 512^2, the same at the larger maps, where corner pixels are fewer still.) (With the lens area for every
// trace size, before the straight-rim branch, the disc's edge grew with the map from 3 % to 18 %:
// float32 and llvmpipe's acos in the lens's segment of the mirror disc.)
// The unfiltered edge sits near 50 % at every size (a point sample is 0 or 1 where the mean is
// the covered fraction: mean |step - c| over c uniform is 1/4 of a mean coverage of 1/2). The
// filtered edge's error is the shape of the disc's chord profile against the pixel's box (same
// variance, docs/physics.md "Filtered edges"), the same at every size: bound 2 % (the issue's
// target). Interior pixels are the same function's point formula: bound 1e-5 relative (float32's
// rounding of two routes to it).
//
// The camera view at grazing angles: FilteredEdge_GL.ViewGrazing renders the reflected term alone
// (linear in E before the tone curve, which the test inverts) and compares each edge pixel with
// the mean of a 32 x 32 grid of rays through the pixel onto the floor, evaluated in double.
#include "../support/gl_fixture.hpp"
#include "../support/glsl_eval.hpp"
#include "gl/map_pass.hpp"
#include "gl/view_pass.hpp"
#include "reference/circle.hpp"
#include "reference/filtered_edge.hpp"
#include "reference/floor_map.hpp"
#include "reference/sphere.hpp"
#include "scene_file.hpp"

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <gtest/gtest.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>

// The camera view's edge bound: the map's 2 % plus the 8-bit output's rounding, ~0.5 % of E at
// the patch's edge values (the test reads back sRGB bytes, not floats).
constexpr double kViewEdgeBound = 0.025;
// The grazing views (10 degrees down to 1, the tilted disc at 6): the target, 2 %. A footprint
// longer than 3 times its width is split into strips of the screen placed by the view's
// homography (glsl/floor/pixel_footprint.glsl). Measured on llvmpipe, filtered, edge pixels:
//   view            split + homography   one evaluation (before)   unfiltered
//   above_45deg     2.00e-2 (not split)  2.01e-2                   5.0e-1
//   grazing_10deg   1.15e-2              2.08e-2                   5.8e-1
//   grazing_3deg    1.04e-2              3.84e-2                   6.1e-1
//   grazing_2deg    8.9e-3               4.81e-2                   5.5e-1
//   grazing_1deg    9.4e-3               1.10e-1                   5.9e-1
//   tilted_grazing  8.8e-3               2.82e-2                   5.8e-1
// The split alone (strips spaced evenly on the floor along dFdy, the coarse derivatives) reached
// only 2.1 % at 3 degrees and 1.9 % tilted: there the step grows by ~10 % from one pixel to the
// next, and a chord for the step misplaces the far strips by more than the filter gains.
constexpr double kGrazingBound = 0.02;
// 16 samples a pixel, each filtered over its share: measured 2.2e-2 to 2.6e-2 (the shares of the
// golden-ratio points do not tile the pixel, so they gain little on one filtered sample).
constexpr double kSamplesBound = 0.03;

namespace {

using srefl::FloorGrid;
using srefl::Image;

// The mirror's whole field at a floor point (no aperture): what a fully covered pixel holds.
using Field = std::function<double(glm::dvec3)>;

struct EdgeFigures {
    double edge = 0.0, whole = 0.0, interior_change = 0.0;  // rel-L1 at edge pixels, over all; interior max
    int edge_pixels = 0, interior_pixels = 0;
};

// Coverage of pixel (i, j): the reference over the field at the pixel's center.
double coverage(const Image& ref, const FloorGrid& g, const Field& field, int i, int j) {
    const double dx = (g.x1 - g.x0) / g.width, dz = (g.z1 - g.z0) / g.height;
    const double full = field(glm::dvec3(g.x0 + (i + 0.5) * dx, 0.0, g.z0 + (j + 0.5) * dz));
    return full > 0.0 ? ref.at(i, j) / full : 0.0;
}

EdgeFigures measure(const Image& map, const Image& ref, const Image& unfiltered, const FloorGrid& g, const Field& field) {
    EdgeFigures f;
    std::vector<double> c(ref.pixels.size());
    for (int j = 0; j < g.height; ++j)
        for (int i = 0; i < g.width; ++i) c[size_t(j) * g.width + i] = coverage(ref, g, field, i, j);
    double edge_err = 0, edge_sum = 0, err = 0, sum = 0;
    for (int j = 0; j < g.height; ++j) {
        for (int i = 0; i < g.width; ++i) {
            const double r = ref.at(i, j), m = map.at(i, j);
            err += std::abs(m - r), sum += r;
            const double cij = c[size_t(j) * g.width + i];
            if (cij > 1e-3 && cij < 1.0 - 1e-3) {
                edge_err += std::abs(m - r), edge_sum += r, ++f.edge_pixels;
            } else if (cij >= 1.0 - 1e-3 && i > 0 && j > 0 && i + 1 < g.width && j + 1 < g.height) {
                bool inside = true;
                for (int b = -1; b <= 1; ++b)
                    for (int a = -1; a <= 1; ++a) inside = inside && c[size_t(j + b) * g.width + i + a] >= 1.0 - 1e-3;
                if (inside) {
                    ++f.interior_pixels;
                    f.interior_change = std::max(f.interior_change, std::abs(m - unfiltered.at(i, j)) / r);
                }
            }
        }
    }
    f.edge = edge_sum > 0 ? edge_err / edge_sum : 0.0;
    f.whole = sum > 0 ? err / sum : 0.0;
    return f;
}

struct EdgeCase {
    const char* name;
    const char* json;
    double x0, z0, x1, z1;
    srefl::Method method = srefl::Method::exact;
};

// The field of a flat mirror (center P, unit normal n) or the paper's sphere: R I cos/d^2 from L'.
Field flat_field(glm::dvec3 L, double I, glm::dvec3 P, glm::dvec3 n, double R) {
    const glm::dvec3 Lv = srefl::ref::mirror_virtual_light(L, P, n);
    return [=](glm::dvec3 F) { return srefl::ref::point_irradiance(F, Lv, R * I); };
}

Field case_field(const srefl::Scene& s) {
    const srefl::Object& o = s.objects.at(0);
    const srefl::Light& l = s.lights.at(0);
    if (o.type == srefl::ObjectType::sphere) {
        const srefl::ref::TangencyCircle t = srefl::ref::sphere_tangency(l.position, o.center, o.radius);
        return flat_field(l.position, l.intensity, t.center, t.normal, o.reflectance);
    }
    return flat_field(l.position, l.intensity, o.center, o.normal, o.reflectance);
}

class FilteredEdge_GL : public ::testing::TestWithParam<EdgeCase> {};

TEST_P(FilteredEdge_GL, EdgePixelsMatchTheRefinedMap) {
    SREFL_REQUIRE_CONTEXT();
    const EdgeCase c = GetParam();
    const srefl::Scene scene = srefl::parse_scene(c.json);
    const Field field = case_field(scene);
    for (int size : {256, 512, 1024, 2048}) {
        const FloorGrid grid{c.x0, c.z0, c.x1, c.z1, size, size};
        const Image ref = srefl::MapPass(scene, c.method, grid).render();
        srefl::MapPassOptions one;
        one.subsamples = 1;
        const Image unfiltered = srefl::MapPass(scene, c.method, grid, one).render();
        one.filtered_edges = true;
        const Image filtered = srefl::MapPass(scene, c.method, grid, one).render();
        const EdgeFigures f = measure(filtered, ref, unfiltered, grid, field);
        const EdgeFigures u = measure(unfiltered, ref, unfiltered, grid, field);
        std::printf("%-22s %4d^2: edge %.2e (unfiltered %.2e) whole %.2e (%.2e), %d edge px; interior %d px, "
                    "max change %.1e\n",
                    c.name, size, f.edge, u.edge, f.whole, u.whole, f.edge_pixels, f.interior_pixels, f.interior_change);
        ASSERT_GT(f.edge_pixels, 100) << "the patch's edge must be in the extent";
        ASSERT_GT(f.interior_pixels, 100);
        EXPECT_GT(u.edge, 0.3) << "the unfiltered point sample must show the staircase (else the measure is blind)";
        EXPECT_LE(f.edge, 0.02) << c.name << " " << size;
        EXPECT_LE(f.interior_change, 1e-5) << c.name << " " << size;
        EXPECT_LT(f.whole, u.whole);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, FilteredEdge_GL,
    ::testing::Values(
        EdgeCase{"disc_horizontal",
                 R"({"light": {"position": [0.4, 1.2, 0.3]}, "objects": [{"type": "circle", "center": [0.2, 2, -0.1], "radius": 0.5}]})",
                 -1.5, -1.7, 1.5, 1.3},
        EdgeCase{"disc_tilted",
                 R"({"light": {"position": [0.3, 1.05, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1, "normal": [0.3, -1, 0.2]}]})",
                 -6, -5, 4, 5},
        EdgeCase{"polygon_tilted",
                 R"({"light": {"position": [0.2, 1.0, 0.1]}, "objects": [{"type": "polygon", "vertices": [[-0.6, 2.1, -0.5], [0.7, 1.9, -0.3], [0.1, 2.2, 0.8]]}]})",
                 -3, -3, 3, 3},
        EdgeCase{"sphere_paper",
                 R"({"light": {"position": [0.3, 1.0, 0.2]}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})",
                 -3, -3, 3, 3, srefl::Method::paper}),
    [](const auto& info) { return std::string(info.param.name); });

// The camera view's reflected term at pixel value v (0..255): sRGB decoded, Reinhard inverted,
// over albedo/pi * exposure. The 8-bit step is ~0.5 % of E where the patch is bright.
double view_irradiance(int v, double albedo, double exposure) {
    const double c = v / 255.0;
    const double y = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    const double x = y < 1.0 ? y / (1.0 - y) : 1e30;
    return x / (albedo * 0.31830988618 * exposure);
}

// The byte the view writes for E (the view's tone curve, rounded).
int view_byte(double E, double albedo, double exposure) {
    const double x = albedo * 0.31830988618 * exposure * E, y = x / (1.0 + x);
    const double c = y <= 0.0031308 ? 12.92 * y : 1.055 * std::pow(y, 1.0 / 2.4) - 0.055;
    return int(std::lround(std::clamp(c, 0.0, 1.0) * 255.0));
}

struct ViewCase {
    const char* name;
    const char* json;
    double bound = kViewEdgeBound;  // the filtered edge's, one sample a pixel
};

class FilteredEdgeView_GL : public ::testing::TestWithParam<ViewCase> {};

// Each pixel of the view against the mean of a 32 x 32 grid of rays through it onto the floor,
// evaluated by the double exact disc (ref::circle_irradiance_exact): the view's own projection
// (view_clip_matrix, view_origin), no derivative, no filter.
TEST_P(FilteredEdgeView_GL, EdgePixelsMatchTheRaysMean) {
    SREFL_REQUIRE_CONTEXT();
    const ViewCase vc = GetParam();
    const srefl::Scene scene = srefl::parse_scene(vc.json);
    const int W = 320, H = 180;
    const srefl::Light& l = scene.lights.at(0);
    const srefl::Object& o = scene.objects.at(0);
    const glm::dvec3 Lv = srefl::ref::mirror_virtual_light(l.position, o.center, o.normal);
    // Exposure: the patch's brightest point at x = 3 on the Reinhard curve (display 0.75).
    double peak = 0.0;
    for (int k = 0; k <= 400; ++k)
        for (int m = 0; m <= 400; ++m) {
            const glm::dvec3 F(-4 + 0.02 * k, 0, -4 + 0.02 * m);
            peak = std::max(peak, srefl::ref::circle_irradiance_exact(F, l.position, l.intensity, o.center, o.normal,
                                                                       o.radius, o.reflectance));
        }
    ASSERT_GT(peak, 0.0);
    const double exposure = 3.0 / (scene.floor_albedo * 0.31830988618 * peak);
    srefl::ViewSettings settings;
    settings.reflection_only = true;
    settings.exposure = exposure;
    // [0] unfiltered, [1] filtered, [2] filtered with 16 shading samples a pixel (render --samples 16).
    std::vector<std::uint8_t> shot[3];
    for (int f = 0; f < 3; ++f) {
        settings.filtered_edges = f >= 1;
        settings.shading_samples = f == 2 ? 16 : 1;
        srefl::ViewPass pass(W, H);
        pass.draw(scene, settings);
        shot[f] = pass.read_rgb();
    }
    const glm::dvec3 origin = srefl::view_origin(scene);
    const glm::dmat4 unclip = glm::inverse(srefl::view_clip_matrix(scene.camera, origin, W, H));
    // (mean E, mean unclipped field) over a k x k grid of rays through pixel (i, j), row 0 at the top.
    auto rays = [&](int i, int j, int k) {
        double e = 0, full = 0;
        for (int b = 0; b < k; ++b)
            for (int a = 0; a < k; ++a) {
                const double x = 2.0 * (i + (a + 0.5) / k) / W - 1.0, y = 1.0 - 2.0 * (j + (b + 0.5) / k) / H;
                glm::dvec4 n = unclip * glm::dvec4(x, y, -1, 1), f = unclip * glm::dvec4(x, y, 1, 1);
                const glm::dvec3 p0 = glm::dvec3(n) / n.w, p1 = glm::dvec3(f) / f.w;
                if (!(p0.y > 0.0 && p1.y < 0.0)) continue;  // the ray does not reach the floor
                const glm::dvec3 F = origin + p0 + (p1 - p0) * (p0.y / (p0.y - p1.y));
                e += srefl::ref::circle_irradiance_exact(F, l.position, l.intensity, o.center, o.normal, o.radius,
                                                         o.reflectance);
                full += srefl::ref::point_irradiance(F, Lv, o.reflectance * l.intensity);
            }
        return std::pair<double, double>(e / (k * k), full / (k * k));
    };
    std::vector<double> mean(size_t(W) * H), cover(size_t(W) * H);
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
            const auto coarse = rays(i, j, 4);
            const bool mixed = coarse.first > 0.0 && coarse.first < coarse.second * (1.0 - 1e-9);
            const auto fine = mixed ? rays(i, j, 32) : coarse;
            mean[size_t(j) * W + i] = fine.first;
            cover[size_t(j) * W + i] = fine.second > 0.0 ? fine.first / fine.second : 0.0;
        }
    double err[3] = {0, 0, 0}, sum = 0, interior_change = 0, quantized = 0;
    int edge = 0, interior = 0;
    for (int j = 1; j + 1 < H; ++j)
        for (int i = 1; i + 1 < W; ++i) {
            const double c = cover[size_t(j) * W + i], e = mean[size_t(j) * W + i];
            const size_t at = 3 * (size_t(j) * W + i);
            bool inside = true;  // it and its eight neighbours fully lit: the edge a pixel away or more
            for (int b = -1; b <= 1; ++b)
                for (int a = -1; a <= 1; ++a) inside = inside && cover[size_t(j + b) * W + i + a] >= 1.0 - 1e-3;
            if (c > 1e-3 && c < 1.0 - 1e-3) {
                ++edge, sum += e;
                for (int f = 0; f < 3; ++f) err[f] += std::abs(view_irradiance(shot[f][at], scene.floor_albedo, exposure) - e);
                quantized += std::abs(view_irradiance(view_byte(e, scene.floor_albedo, exposure), scene.floor_albedo, exposure) - e);
            } else if (inside) {
                ++interior;
                interior_change = std::max(interior_change, double(std::abs(int(shot[1][at]) - int(shot[0][at]))));
            }
        }
    std::printf("%-18s %dx%d: edge %.2e (unfiltered %.2e, 16 samples %.2e; the reference's own 8-bit rounding "
                "%.1e), %d edge px; interior %d px, max change %.0f/255\n",
                vc.name, W, H, err[1] / sum, err[0] / sum, err[2] / sum, quantized / sum, edge, interior,
                interior_change);
    const glm::dvec3 o0 = srefl::view_origin(scene);
    const double aspect = srefl::view_footprint_aspect(glm::dmat4(glm::mat4(srefl::view_clip_matrix(scene.camera, o0, W, H))),
                                                       srefl::view_floor_half(scene, o0), W, H);
    std::printf("%-18s longest footprint %.1f times its width: %s\n", vc.name, aspect,
                srefl::view_splits_footprints(scene, W, H) ? "split" : "one evaluation");
    if (vc.bound == kGrazingBound) { EXPECT_TRUE(srefl::view_splits_footprints(scene, W, H)) << "a grazing view splits"; }
    ASSERT_GT(edge, 50);
    ASSERT_GT(interior, 50);
    EXPECT_GT(err[0] / sum, 0.3);
    EXPECT_LE(err[1] / sum, vc.bound) << vc.name;
    EXPECT_LE(err[2] / sum, kSamplesBound) << "16 samples a pixel, each filtered over its share";
    EXPECT_LE(interior_change, 1.0) << "interior pixels: the same value but for one 8-bit step of rounding";
}

INSTANTIATE_TEST_SUITE_P(
    Views, FilteredEdgeView_GL,
    ::testing::Values(
        ViewCase{"above_45deg",
                 R"({"light": {"position": [0.4, 1.2, 0.3]}, "objects": [{"type": "circle", "center": [0.2, 2, -0.1], "radius": 0.5}],
                     "camera": {"position": [0, 3.2, 3.5], "target": [-0.3, 0, -1.1], "fov_deg": 30}})"},
        ViewCase{"grazing_10deg",
                 R"({"light": {"position": [0.4, 1.2, 0.3]}, "objects": [{"type": "circle", "center": [0.2, 2, -0.1], "radius": 0.5}],
                     "camera": {"position": [0, 0.9, 4], "target": [-0.3, 0, -1.1], "fov_deg": 30}})", kGrazingBound},
        ViewCase{"grazing_3deg",
                 R"({"light": {"position": [0.4, 1.2, 0.3]}, "objects": [{"type": "circle", "center": [0.2, 2, -0.1], "radius": 0.5}],
                     "camera": {"position": [0, 0.27, 4], "target": [-0.3, 0, -1.1], "fov_deg": 30}})", kGrazingBound},
        ViewCase{"grazing_2deg",
                 R"({"light": {"position": [0.4, 1.2, 0.3]}, "objects": [{"type": "circle", "center": [0.2, 2, -0.1], "radius": 0.5}],
                     "camera": {"position": [0, 0.18, 4], "target": [-0.3, 0, -1.1], "fov_deg": 30}})", kGrazingBound},
        ViewCase{"grazing_1deg",
                 R"({"light": {"position": [0.4, 1.2, 0.3]}, "objects": [{"type": "circle", "center": [0.2, 2, -0.1], "radius": 0.5}],
                     "camera": {"position": [0, 0.09, 4], "target": [-0.3, 0, -1.1], "fov_deg": 30}})", kGrazingBound},
        ViewCase{"tilted_grazing",
                 R"({"light": {"position": [0.3, 1.05, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1, "normal": [0.3, -1, 0.2]}],
                     "camera": {"position": [3, 0.6, 6], "target": [-1, 0, 0], "fov_deg": 40}})", kGrazingBound}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace

namespace {

// The GLSL functions against their double twins (host/reference/filtered_edge.hpp) at random
// pixels about the patch's edge: footprints from 1 mm to 5 cm (any direction, anisotropic),
// light radii 0, 0.01 and 0.1. Measured max |GLSL - double| over the largest value, llvmpipe:
// polygon (printed), disc 7.5e-4, paper sphere 1.7e-3. The disc's worst points are large traces
// (rho = 0.1, h ~ 0.04 r), where srefl_disc_overlap_fraction's segment of the mirror disc,
// r^2 (acos c - c sqrt(1 - c^2)), is ~1 % of the lens and llvmpipe's acos (absolute error
// ~1e-5) moves it by ~0.2 %; the straight-rim branch (h < r/50) has no such term.
// Bound 3e-3 of the peak, with ~2x to spare.
TEST(FilteredEdgeTwins_GL, DiscPolygonAndPaperSphereMatchTheirTwins) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f), size(0.001f, 0.05f);
    const float rhos[] = {0.0f, 0.01f, 0.1f};
    std::vector<srefl::test::GlslInput> in;
    for (int k = 0; k < 3000; ++k) {
        const glm::vec3 F(2.5f * unit(rng), 0.0f, 2.5f * unit(rng));
        const glm::vec3 Fx(size(rng) * unit(rng), 0.0f, size(rng) * unit(rng)), Fy(size(rng) * unit(rng), 0.0f, size(rng) * unit(rng));
        const glm::vec3 L(0.3f + 0.1f * unit(rng), 1.0f + 0.05f * unit(rng), 0.1f * unit(rng));
        in.push_back({glm::vec4(F, rhos[k % 3]), glm::vec4(Fx, 1.0f), glm::vec4(Fy, 0.0f), glm::vec4(L, 0.0f)});
    }
    const glm::dvec3 P(0, 2, 0), n = glm::normalize(glm::dvec3(0.3, -1, 0.2));
    const std::array<glm::dvec3, 16> V = {glm::dvec3(-0.6, 2.1, -0.5), glm::dvec3(0.7, 1.9, -0.3), glm::dvec3(0.1, 2.2, 0.8)};
    const glm::dvec3 Pv = (V[0] + V[1] + V[2]) / 3.0, nv = glm::normalize(glm::cross(V[1] - V[0], V[2] - V[0]));
    char disc[400], polygon[600];
    std::snprintf(disc, sizeof disc,
                  "srefl_circle_irradiance_filtered(in0.xyz, vec3(0.0, 1.0, 0.0), in1.xyz, in2.xyz, in3.xyz, in1.w, in0.w, "
                  "vec3(0.0, 2.0, 0.0), vec3(%.9g, %.9g, %.9g), 1.0, 0.9)", n.x, n.y, n.z);
    std::snprintf(polygon, sizeof polygon,
                  "srefl_polygon_irradiance_filtered(in0.xyz, vec3(0.0, 1.0, 0.0), in1.xyz, in2.xyz, in3.xyz, "
                  "in1.w, in0.w, TEST_P, vec3(%.9g, %.9g, %.9g), TEST_V, 3, 0.9)", nv.x, nv.y, nv.z);
    char polygon_defines[600];
    std::snprintf(polygon_defines, sizeof polygon_defines,
                  "#define TEST_P vec3(%.9g, %.9g, %.9g)\n#define TEST_V vec4[16](vec4(%.9g, %.9g, %.9g, 0.0), "
                  "vec4(%.9g, %.9g, %.9g, 0.0), vec4(%.9g, %.9g, %.9g, 0.0), vec4(0.0), vec4(0.0), "
                  "vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), "
                  "vec4(0.0), vec4(0.0))\n",
                  Pv.x, Pv.y, Pv.z, V[0].x, V[0].y, V[0].z, V[1].x, V[1].y, V[1].z, V[2].x, V[2].y, V[2].z);
    const auto g_disc = srefl::test::eval_glsl_at_points(disc, {"lib/circle_irradiance_filtered.glsl"}, in);
    const auto g_poly = srefl::test::eval_glsl_at_points(polygon, {"lib/polygon_irradiance_filtered.glsl"}, in, polygon_defines);
    const auto g_sphere = srefl::test::eval_glsl_at_points(
        "srefl_sphere_irradiance_paper_filtered(in0.xyz, in1.xyz, in2.xyz, in3.xyz, in1.w, in0.w, vec3(0.0, 2.0, 0.0), 0.5, 0.9)",
        {"lib/sphere_irradiance_paper_filtered.glsl"}, in);
    double peak[3] = {0, 0, 0}, worst[3] = {0, 0, 0};
    int partial[3] = {0, 0, 0};
    for (size_t k = 0; k < in.size(); ++k) {
        const glm::dvec3 F(in[k][0]), Fx(in[k][1]), Fy(in[k][2]), L(in[k][3]);
        const double rho = in[k][0].w;
        const double c[3] = {
            srefl::ref::circle_irradiance_filtered(F, {0, 1, 0}, Fx, Fy, L, 1.0, rho, P, n, 1.0, 0.9),
            srefl::ref::polygon_irradiance_filtered(F, {0, 1, 0}, Fx, Fy, L, 1.0, rho, Pv, nv, V, 3, 0.9),
            srefl::ref::sphere_irradiance_paper_filtered(F, Fx, Fy, L, 1.0, rho, P, 0.5, 0.9)};
        const double g[3] = {g_disc[k].x, g_poly[k].x, g_sphere[k].x};
        for (int f = 0; f < 3; ++f) {
            peak[f] = std::max(peak[f], c[f]);
            worst[f] = std::max(worst[f], std::abs(g[f] - c[f]));
            if (c[f] > 0.0) ++partial[f];
        }
    }
    for (int f = 0; f < 3; ++f) {
        std::printf("%s: max |GLSL - double| %.1e of the peak %.3g (%d lit points)\n",
                    f == 0 ? "disc" : f == 1 ? "polygon" : "paper sphere", worst[f] / peak[f], peak[f], partial[f]);
        EXPECT_GT(partial[f], 100);
        EXPECT_LE(worst[f], 3e-3 * peak[f]);
    }
}

}  // namespace

namespace {

// Lights with a size: the filtered one-sample pass against the double EXACT integral
// (ref::floor_map, Method::exact: the cone quadrature, sized_light_exact.hpp) on a strip of
// pixels across the patch's edge, at the pixel sizes of 256^2 and 2048^2 maps of the horizontal
// disc's scene. rho 0.003: a penumbra ~1.3 pixels wide at 256^2, ~10 at 2048^2 (where the pixel's
// blur and the light's in quadrature matter most); rho 0.03: the true penumbra, 13 to 100 pixels.
// (The refined map of the sized closed form is no reference here: in float its lens area's
// segment of the mirror disc, a difference of near-equal terms, is off by 0.7 % at rho 0.003.)
// Measured rel-L1 over the strip, llvmpipe: filtered / the refined closed form / unfiltered
//   rho 0.003, 256^2:  8.0e-3 / 4.3e-3 / 3.4e-2      2048^2:  5.9e-4 / 6.9e-3 / 7.1e-3
//   rho 0.03,  256^2:  1.2e-3 / 8.8e-4 / 1.1e-3      2048^2:  1.7e-3 / 1.3e-3 / 1.3e-3
// (rho 0.03: the closed form's own error, its header's table.) Bound: the edge target, 2 %.
TEST(FilteredEdgeSized_GL, PenumbraMatchesTheExactIntegral) {
    SREFL_REQUIRE_CONTEXT();
    for (const char* rho : {"0.003", "0.03"}) {
        const srefl::Scene scene = srefl::parse_scene(
            std::string(R"({"light": {"position": [0.4, 1.2, 0.3], "radius": )") + rho +
            R"(}, "objects": [{"type": "circle", "center": [0.2, 2, -0.1], "radius": 0.5}]})");
        const glm::dvec3 spot = srefl::ref::circle_patch_paper(scene.lights[0].position, scene.objects[0].center, 0.5);
        for (int size : {256, 2048}) {
            const double w = 3.0 / size, xe = spot.x + spot.z;  // the patch's rightmost point
            const bool wide = std::string(rho) == "0.03";
            const int n = size == 256 ? (wide ? 30 : 8) : (wide ? 160 : 40);  // the penumbra and a pixel each side
            const FloorGrid g{xe - n / 2 * w, spot.y - 0.5 * w, xe + n / 2 * w, spot.y + 0.5 * w, n, 1};
            srefl::MapPassOptions one;
            one.subsamples = 1, one.filtered_edges = true;
            const Image filtered = srefl::MapPass(scene, srefl::Method::exact, g, one).render();
            const Image exact = srefl::ref::floor_map(scene, srefl::Method::exact, g);
            double err = 0, sum = 0;
            for (int i = 0; i < n; ++i) err += std::abs(filtered.at(i, 0) - exact.at(i, 0)), sum += exact.at(i, 0);
            std::printf("rho %-5s %4d^2: filtered against the exact integral, rel-L1 %.2e over %d pixels\n", rho, size,
                        err / sum, n);
            ASSERT_GT(sum, 0.0);
            EXPECT_LE(err / sum, 0.02) << rho << " " << size;
        }
    }
}

}  // namespace

namespace {

// glsl/floor/pixel_footprint.glsl's split of a long footprint, with a stand-in for the pass's
// srefl_floor_reflected: in0.w = 0, a smooth field f(F) (the mean of the strips against the pixel's
// mean through the homography, a 256 x 256 midpoint grid of the screen in double); in0.w = 1, the
// strip's footprint area |Jx x Jy| (K times the strips' mean against the exact area of the
// pixel's image, the quadrilateral of its corners' images: a homography keeps lines straight).
// Random pixels: F in [-3, 3]^2, the shorter step 1 mm to 5 cm, the longer up to 60 times longer
// (a 1-degree view's) at any angle to it; g as a view's: along the longer step up to 0.01 of the
// aspect (a camera's pixel of ~0.5 mrad... 10 mrad: g ~ the pixel's angle / tan(elevation)), along
// the shorter 0.002 (no roll: a screen row is at one depth).
constexpr const char* kFootprintStandIn =
    "float srefl_floor_reflected(vec3 F) {\n"
    "    return in0.w < 0.5 ? 1.0 + 0.3 * sin(3.0 * F.x) + 0.2 * F.z * F.z\n"
    "                       : length(cross(srefl_pixel_footprint_x, srefl_pixel_footprint_y));\n"
    "}\n";

// The view's split, as the view pass composes it where it grazes.
const std::string kFootprintStrips = "#define SREFL_HOST_FOOTPRINT_MAX_STRIPS " + std::to_string(srefl::kFootprintMaxStrips) +
                                     "\n#define SREFL_HOST_FOOTPRINT_STRIP_ASPECT " + std::to_string(srefl::kFootprintStripAspect) + "\n";

double stand_in_field(glm::dvec3 F) { return 1.0 + 0.3 * std::sin(3.0 * F.x) + 0.2 * F.z * F.z; }

glm::dvec3 homography(glm::dvec3 F, glm::dvec3 Fx, glm::dvec3 Fy, glm::dvec2 g, double sx, double sy) {
    return F + (sx * Fx + sy * Fy) / (1.0 + sx * g.x + sy * g.y);
}

TEST(PixelFootprint_GL, StripsTileThePixelsImage) {
    SREFL_REQUIRE_CONTEXT();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0), angle(0.0, 6.283185307179586);
    std::vector<srefl::test::GlslInput> in;
    struct Pixel {
        glm::dvec3 F, Fx, Fy;
        glm::dvec2 g;
    };
    std::vector<Pixel> px;
    for (int k = 0; k < 400; ++k) {
        const double wx = std::exp(std::log(1e-3) + (unit(rng) + 1.0) * 0.5 * std::log(50.0));
        const double aspect = std::exp((unit(rng) + 1.0) * 0.5 * std::log(60.0));
        const double a = angle(rng), b = a + 0.3 + 2.5 * (unit(rng) + 1.0) * 0.5;  // skewed up to ~nearly parallel
        Pixel p{glm::dvec3(3 * unit(rng), 0, 3 * unit(rng)), wx * glm::dvec3(std::cos(a), 0, std::sin(a)),
                std::min(0.5, wx * aspect) * glm::dvec3(std::cos(b), 0, std::sin(b)),
                glm::dvec2(0.002 * unit(rng), 0.01 * aspect * unit(rng))};
        if (k % 2) std::swap(p.Fx, p.Fy), std::swap(p.g.x, p.g.y);  // the longer step along either axis
        px.push_back(p);
        for (float mode : {0.0f, 1.0f})
            in.push_back({glm::vec4(glm::vec3(p.F), mode), glm::vec4(glm::vec3(p.Fx), float(p.g.x)),
                          glm::vec4(glm::vec3(p.Fy), float(p.g.y)), glm::vec4(0.0f)});
    }
    const auto out = srefl::test::eval_glsl_at_points("srefl_floor_reflected_filtered(in0.xyz, in1.xyz, in2.xyz, vec2(in1.w, in2.w))",
                                                      {"floor/pixel_footprint.glsl"}, in, kFootprintStrips, kFootprintStandIn);
    double worst_field = 0.0, worst_area = 0.0, split_sum = 0.0, center_sum = 0.0;
    int split = 0;
    for (size_t k = 0; k < px.size(); ++k) {
        const Pixel& p = px[k];
        const int n = 256;
        double mean = 0.0;
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                mean += stand_in_field(homography(p.F, p.Fx, p.Fy, p.g, (i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5));
        mean /= double(n) * n;
        // The strips' count, as the file's rule: ceil(aspect / 3), at most 8.
        const double longer2 = std::max(glm::dot(p.Fx, p.Fx), glm::dot(p.Fy, p.Fy));
        const double taps = std::clamp(std::ceil(longer2 / glm::length(glm::cross(p.Fx, p.Fy)) / srefl::kFootprintStripAspect),
                                       1.0, double(srefl::kFootprintMaxStrips));
        glm::dvec3 c[4];
        for (int q = 0; q < 4; ++q) c[q] = homography(p.F, p.Fx, p.Fy, p.g, (q == 1 || q == 2) ? 0.5 : -0.5, q >= 2 ? 0.5 : -0.5);
        const double area = 0.5 * std::abs(glm::cross(c[2] - c[0], c[3] - c[1]).y);
        const double field = out[2 * k].x, strips_area = out[2 * k + 1].x * taps;
        worst_field = std::max(worst_field, std::abs(field - mean) / mean);
        worst_area = std::max(worst_area, std::abs(strips_area - area) / area);
        if (taps >= 4) split_sum += std::abs(field - mean), center_sum += std::abs(stand_in_field(p.F) - mean), ++split;
    }
    std::printf("strips against the pixel's mean: max rel %.1e (field), %.1e (area); at %d pixels of 4+ strips "
                "mean |error| %.1e, one evaluation at the center %.1e\n",
                worst_field, worst_area, split, split_sum / split, center_sum / split);
    // Measured 9.8e-4 and 6.0e-3: the midpoint rule's error over 8 strips of the screen, ~(1/8)^2/24
    // of the second derivative along the strips of f(F(s)) and of the area's density det J / D^3
    // (~12 g^2: 2.8e-3 at g = 0.6). Bounds 2e-3 and 1e-2; the split must gain 10x on one
    // evaluation where it takes 4 strips or more (measured 40x).
    EXPECT_GT(split, 50);
    EXPECT_LE(worst_field, 2e-3);
    EXPECT_LE(worst_area, 1e-2);
    EXPECT_LT(split_sum, 0.1 * center_sum);
}

// Footprints no camera should give, yet a pixel at the horizon or a degenerate derivative can:
// zero steps, parallel steps (the strips' width 0), a pixel across the horizon (D < 0 at its far
// strips: held at 1/8), huge steps. The result stays finite; with zero steps it is f(F).
TEST(PixelFootprint_GL, DegenerateFootprintsStayFinite) {
    SREFL_REQUIRE_CONTEXT();
    const glm::vec3 F(0.4f, 0.0f, -1.3f), zero(0.0f), a(0.02f, 0.0f, 0.01f);
    struct Case {
        glm::vec3 Fx, Fy;
        glm::vec2 g;
    };
    const Case cases[] = {{zero, zero, glm::vec2(0.0f)},
                          {zero, zero, glm::vec2(0.0f, 5.0f)},
                          {a, 3.0f * a, glm::vec2(0.0f)},
                          {a, -40.0f * a, glm::vec2(0.0f, 0.3f)},
                          {zero, 40.0f * a, glm::vec2(0.0f, 4.0f)},
                          {a, glm::vec3(0.0f, 0.0f, 2.0f), glm::vec2(0.0f, 3.0f)},
                          {a, glm::vec3(0.0f, 0.0f, 2.0f), glm::vec2(0.0f, -3.0f)},
                          {glm::vec3(1e4f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1e4f), glm::vec2(0.0f)},
                          {glm::vec3(0.01f, 0.0f, 0.0f), glm::vec3(0.0f, 0.0f, 1e5f), glm::vec2(0.0f, 1.9f)}};
    std::vector<srefl::test::GlslInput> in;
    for (const Case& c : cases)
        for (float mode : {0.0f, 1.0f})
            in.push_back({glm::vec4(F, mode), glm::vec4(c.Fx, c.g.x), glm::vec4(c.Fy, c.g.y), glm::vec4(0.0f)});
    const auto out = srefl::test::eval_glsl_at_points("srefl_floor_reflected_filtered(in0.xyz, in1.xyz, in2.xyz, vec2(in1.w, in2.w))",
                                                      {"floor/pixel_footprint.glsl"}, in, kFootprintStrips, kFootprintStandIn);
    for (size_t k = 0; k < out.size(); ++k) EXPECT_TRUE(std::isfinite(out[k].x)) << "case " << k / 2 << " mode " << k % 2;
    const double f = stand_in_field(glm::dvec3(F));
    EXPECT_NEAR(out[0].x, f, 1e-6 * f);
    EXPECT_NEAR(out[2].x, f, 1e-6 * f);
    EXPECT_EQ(out[1].x, 0.0f);
}

}  // namespace

namespace {

// Which views compile the split (view_splits_footprints): not one from above nor the bench's 45
// degrees (the top row's rays at 30 degrees: footprints 2 times longer than wide), every one
// whose floor reaches grazing rays.
TEST(PixelFootprint, ViewsSplitWhereFootprintsAreLong) {
    auto view = [](const char* camera) {
        return srefl::parse_scene(std::string(R"({"light": {"position": [0.4, 1.2, 0.3]}, "objects": [{"type": "circle", )"
                                              R"("center": [0.2, 2, -0.1], "radius": 0.5}], "camera": )") + camera + "}");
    };
    EXPECT_FALSE(srefl::view_splits_footprints(view(R"({"position": [0, 6, 0.01], "target": [0, 0, 0], "fov_deg": 40})"), 640, 360));
    EXPECT_FALSE(srefl::view_splits_footprints(view(R"({"position": [0, 5.11, 4], "target": [-0.3, 0, -1.1], "fov_deg": 30})"), 1920, 1080));
    EXPECT_TRUE(srefl::view_splits_footprints(view(R"({"position": [0, 0.27, 4], "target": [-0.3, 0, -1.1], "fov_deg": 30})"), 1920, 1080));
    EXPECT_TRUE(srefl::view_splits_footprints(view(R"({"position": [0, 4, 8], "target": [0, 0, 0], "fov_deg": 45})"), 640, 360))
        << "the default camera sees the floor up to the quad's far edge, 50 beyond the scene";
}

}  // namespace
