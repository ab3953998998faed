// The camera's view (contract "What the camera sees"): the GPU's linear render (render_view_linear,
// what `render -o OUT.pfm` writes) against the double-precision ray tracer
// (ref::view_reference), on the same K x K ray grid a pixel, for perfect mirrors:
//  - rel-L1 = sum |GPU - ref| / sum ref over every pixel and channel <= 1e-3;
//  - the glare (a light sphere's image) in each mirror: the centroid of the pixels brighter than
//    half its radiance within a pixel of the reference's.
// Scenes: the paper's four (scenes/paper_fig*.json) seen from below the mirror; a light with a
// size under a chrome sphere; a polygon and a cylinder with two lights; two mirrors facing each
// other (the third reflection takes the environment); two cones; open tubes seen where their
// insides show. Small pictures (the CI budget): 48 x 36 at
// 3 x 3 rays a pixel, and smaller where the floor's reference integrates a sphere under a light
// with a size (ref::floor_irradiance's surface integral, the slow one).
//
// The tolerance's reason: both sides evaluate the same rays; what differs is float32 against
// double in the intersections and the floor's closed forms (measured ~1e-5 rel-L1 where no edge
// is seen), the floor pass's filtered edges (an area mean over each sub-pixel) against the
// reference's point samples at the sub-pixel centers, and the soft shadows' closed forms against
// the reference's quadrature over the light's directions (docs/physics.md "The camera's view").
// The measured values are printed; 1e-3 is the contract's figure for perfect mirrors.
#include "../support/gl_fixture.hpp"
#include "gl/view_pass.hpp"
#include "reference/camera_view.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using glm::dvec3;

std::string read_scene_file(const std::string& name) {
    std::ifstream in(std::string(SREFL_TEST_SCENES) + "/../../scenes/" + name);  // the project's scenes/
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

struct Pictures {
    std::vector<float> gpu, ref;
    int width, height;
};

Pictures render_both(const srefl::Scene& scene, int width, int height, int K) {
    srefl::ViewSettings settings;
    const srefl::LinearView gpu = srefl::render_view_linear(scene, settings, width, height, K);
    EXPECT_EQ(gpu.rays, K);
    return {gpu.rgb, srefl::ref::view_reference(scene, srefl::Method::exact, width, height, K), width, height};
}

double rel_l1(const Pictures& p) {
    double diff = 0.0, sum = 0.0;
    for (size_t i = 0; i < p.ref.size(); ++i) {
        EXPECT_TRUE(std::isfinite(p.gpu[i])) << "pixel value " << i;
        diff += std::abs(double(p.gpu[i]) - double(p.ref[i]));
        sum += std::abs(double(p.ref[i]));
    }
    return sum > 0.0 ? diff / sum : 0.0;
}

// rel-L1 over the pixels that see no light sphere (nor its edge): a lamp's radiance, 1e2 to 1e4
// times the floor's, would otherwise make the sum its own and any error elsewhere invisible.
double rel_l1_beside_lights(const srefl::Scene& scene, const Pictures& p) {
    const srefl::ref::CameraFrame frame = srefl::ref::camera_frame(scene.camera, p.width, p.height);
    const double pixel = 2.0 * frame.tan_half_fov / p.height;  // a pixel's angle, about
    double diff = 0.0, sum = 0.0;
    for (int j = 0; j < p.height; ++j)
        for (int i = 0; i < p.width; ++i) {
            const dvec3 d = frame.direction(i + 0.5, j + 0.5, p.width, p.height);
            bool lamp = false;
            for (const srefl::Light& l : scene.lights) {
                const dvec3 to = l.position - frame.eye;
                const double angle = std::acos(std::min(1.0, glm::dot(d, to) / glm::length(to)));
                lamp = lamp || (l.radius > 0.0 && angle < std::asin(l.radius / glm::length(to)) + 2.0 * pixel);
            }
            if (lamp) continue;
            for (int c = 0; c < 3; ++c) {
                const size_t k = (size_t(j) * p.width + i) * 3 + size_t(c);
                diff += std::abs(double(p.gpu[k]) - double(p.ref[k]));
                sum += std::abs(double(p.ref[k]));
            }
        }
    return sum > 0.0 ? diff / sum : 0.0;
}

void expect_close(const std::string& name, const srefl::Scene& scene, int width, int height, int K,
                  double bound = 1e-3) {
    const Pictures p = render_both(scene, width, height, K);
    const double e = rel_l1(p), beside = rel_l1_beside_lights(scene, p);
    std::printf("CameraView: %-34s %dx%d, %dx%d rays: rel-L1 %.3g, beside the lamps' images %.3g\n", name.c_str(),
                width, height, K, K, e, beside);
    EXPECT_LE(e, bound) << name;
    EXPECT_LE(beside, bound) << name;
    double peak = 0.0;
    for (float v : p.ref) peak = std::max(peak, double(v));
    EXPECT_GT(peak, 0.0) << name << ": a black picture proves nothing";
}

// The cones' and the open tubes' bounds: 4-5x what llvmpipe measures (1.9e-6 and 2.7e-6 at
// 32 x 24, 3 x 3 rays; the figures are float32 against double in the intersections and the
// floor's closed forms, as above), far below what a face drawn wrong costs (a tube's inside drawn
// black, or the cones casting no shadow: 1e-2 to 2e-2).
constexpr double kConeBound = 1e-5, kTubeBound = 1e-5;

// The paper's scenes seen from below and beside the mirror, looking up at it: the mirror shows the
// lit floor, the floor its patch.
srefl::Scene from_below(const std::string& file) {
    srefl::Scene s = srefl::parse_scene(read_scene_file(file));
    s.camera.position = dvec3(2.4, 0.45, 2.1);
    s.camera.target = dvec3(0.0, 1.6, 0.0);
    s.camera.fov_deg = 55.0;
    return s;
}

TEST(CameraView_GL, PaperScenesFromBelowMatchTheReference) {
    SREFL_REQUIRE_CONTEXT();
    for (const char* file : {"paper_fig3_circle_below.json", "paper_fig3_circle_offset.json",
                             "paper_fig4_sphere_below.json", "paper_fig4_sphere_offset.json"})
        expect_close(file, from_below(file), 48, 36, 3);
}

TEST(CameraView_GL, PolygonAndCylinderWithTwoLightsMatchTheReference) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::Scene s = srefl::parse_scene(R"({
      "lights": [{"position": [-0.6, 0.9, 0.2], "intensity": 1.0}, {"position": [0.8, 0.7, -0.3], "intensity": 0.6}],
      "objects": [
        {"type": "polygon", "vertices": [[-1.3, 1.9, -0.4], [-0.3, 2.1, -0.5], [-0.2, 2.0, 0.5], [-1.2, 1.8, 0.6]], "reflectance": 0.9},
        {"type": "cylinder", "center": [0.9, 1.6, 0.1], "axis": [1, 0.2, 0.3], "radius": 0.25, "height": 1.0}],
      "camera": {"position": [0.3, 0.4, 3.2], "target": [0.0, 1.5, 0.0], "fov_deg": 60}})");
    expect_close("polygon + cylinder, two lights", s, 48, 36, 3);
}

TEST(CameraView_GL, MirrorsFacingEachOtherMatchTheReference) {
    SREFL_REQUIRE_CONTEXT();
    // Two vertical discs facing each other: rays bounce between them; the third mirror hit takes the
    // environment times the two reflectances (a bright grey, so the test sees it).
    const srefl::Scene s = srefl::parse_scene(R"({
      "light": {"position": [0.0, 0.6, 0.0], "intensity": 1.0},
      "objects": [
        {"type": "circle", "center": [-0.8, 1.0, 0.0], "radius": 0.6, "normal": [1, 0, 0], "reflectance": 0.9},
        {"type": "circle", "center": [0.8, 1.0, 0.0], "radius": 0.6, "normal": [-1, 0, 0], "reflectance": 0.8}],
      "environment": [0.05, 0.05, 0.05],
      "camera": {"position": [0.5, 1.0, 1.2], "target": [-0.8, 0.95, 0.0], "fov_deg": 60}})");
    expect_close("two mirrors facing each other", s, 48, 36, 3);
}

// Cones (their outer face a mirror, the inside dark): a lamp shade open at both ends and a
// pointed cone on an oblique axis, seen from above and beside, each showing the lit floor and the
// other; the floor their reflections of the light below them and their shadows of the one above. "occlusion": false: the GPU's floor does not occlude with cones (the CLI's
// render takes the reference where it would); the direct light's shadows are on in both.
const char* kCones = R"({
  "lights": [{"position": [1.5, 1.0, 0.0], "intensity": 10.0}, {"position": [-0.6, 3.6, 0.9], "intensity": 4.0}],
  "objects": [
    {"type": "cone", "center": [0, 2, 0], "axis": [0, 1, 0], "height": 1.5, "radii": [0.3, 0.8], "reflectance": 0.9},
    {"type": "cone", "center": [1.3, 1.6, -0.9], "axis": [0.3, -1, 0.2], "height": 0.8, "radii": [0.35, 0.0]}],
  "occlusion": false,
  "environment": [0.02, 0.02, 0.02],
  "camera": {"position": [2.8, 1.5, 3.2], "target": [0.3, 1.0, -0.3], "fov_deg": 55}})";

TEST(CameraView_GL, ConesMatchTheReference) {
    SREFL_REQUIRE_CONTEXT();
    expect_close("two cones", srefl::parse_scene(kCones), 32, 24, 3, kConeBound);
}

// Open tubes seen at an angle where their insides show: one mirroring on both faces (a ray that
// enters reflects off the inner wall, up to the two reflections in all), one on its inner face
// alone (its outer face dark), one on its outer face alone (its inside dark).
const char* kTubes = R"({
  "light": {"position": [1.2, 0.7, -0.9], "intensity": 2.0},
  "objects": [
    {"type": "cylinder", "center": [0, 1.5, 0], "axis": [0.45, 0.25, 1], "radius": 0.4, "height": 1.0, "side": "both"},
    {"type": "cylinder", "center": [-1.1, 1.2, -0.4], "axis": [0.2, 0.3, 1], "radius": 0.3, "height": 0.7, "side": "inner", "reflectance": 0.8},
    {"type": "cylinder", "center": [1.2, 1.8, -0.3], "axis": [0.1, 0.2, 1], "radius": 0.3, "height": 0.8}],
  "environment": [0.03, 0.03, 0.03],
  "camera": {"position": [0.9, 1.0, 3.2], "target": [0.0, 1.4, 0.0], "fov_deg": 60}})";

TEST(CameraView_GL, OpenTubesInsideMatchTheReference) {
    SREFL_REQUIRE_CONTEXT();
    expect_close("open tubes, insides seen", srefl::parse_scene(kTubes), 32, 24, 3, kTubeBound);
}

// Fresnel in every kind that takes it on the GPU: a Schlick disc, a gold-like sphere (n, k), a
// glass plate and a glass tube on both faces, beside a disc without Fresnel (its kind's factor 1),
// seen from low and beside so that the angles run from near-normal to grazing.
const char* kFresnel = R"({
  "light": {"position": [0.2, 0.8, 0.3], "intensity": 3.0},
  "objects": [
    {"type": "circle", "center": [-1.0, 1.8, 0.0], "normal": [0.3, -1, 0], "radius": 0.5, "reflectance": 0.05, "fresnel": "schlick"},
    {"type": "circle", "center": [1.0, 2.4, -0.8], "normal": [0, -1, 0.2], "radius": 0.4, "reflectance": 0.7},
    {"type": "sphere", "center": [0.9, 1.7, 0.2], "radius": 0.45, "fresnel": {"ior": 0.2, "k": 3.4}},
    {"type": "polygon", "vertices": [[-0.5, 2.6, -0.9], [0.4, 2.5, -0.9], [0.4, 2.7, 0.0], [-0.5, 2.8, 0.0]], "fresnel": {"ior": 1.5}},
    {"type": "cylinder", "center": [-0.3, 1.2, 0.9], "axis": [1, 0.2, 0.4], "radius": 0.25, "height": 0.8, "side": "both", "fresnel": {"ior": 1.5}}],
  "environment": [0.2, 0.2, 0.2],
  "camera": {"position": [2.6, 0.6, 3.0], "target": [0.0, 1.9, 0.0], "fov_deg": 60}})";

TEST(CameraView_GL, FresnelInEachKindMatchesTheReference) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::Scene scene = srefl::parse_scene(kFresnel);
    expect_close("Fresnel in each kind", scene, 32, 24, 3, 1e-5);
    // The factor shows: without it the same picture differs by far more than the bound.
    srefl::Scene plain = scene;
    for (srefl::Object& o : plain.objects) o.fresnel = srefl::Fresnel{};
    const std::vector<float> with = srefl::ref::view_reference(scene, srefl::Method::exact, 32, 24, 3);
    const double apart = rel_l1({with, srefl::ref::view_reference(plain, srefl::Method::exact, 32, 24, 3), 32, 24});
    std::printf("CameraView: Fresnel against none: rel-L1 %.3g\n", apart);
    EXPECT_GT(apart, 1e-2);
}

// Fresnel on cones (floor/fresnel_cone.glsl, the trace's cone start): a glass lamp shade and a
// gold pointed cone beside it; no object blocks another (the GPU passes do not occlude with cones).
const char* kFresnelCones = R"({
  "light": {"position": [0.2, 0.8, 0.3], "intensity": 3.0},
  "occlusion": false,
  "objects": [
    {"type": "cone", "center": [-0.8, 1.9, 0.0], "axis": [0, 1, 0.2], "height": 0.7, "radii": [0.6, 0.25], "fresnel": {"ior": 1.5}},
    {"type": "cone", "center": [0.9, 1.6, -0.3], "axis": [0.3, 1, 0], "height": 0.9, "radii": [0.0, 0.4], "fresnel": {"ior": 0.43, "k": 2.45}}],
  "environment": [0.2, 0.2, 0.2],
  "camera": {"position": [2.6, 0.6, 3.0], "target": [0.0, 1.9, 0.0], "fov_deg": 60}})";

TEST(CameraView_GL, FresnelOnConesMatchesTheReference) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::Scene scene = srefl::parse_scene(kFresnelCones);
    expect_close("Fresnel on cones", scene, 32, 24, 3, 1e-5);
    srefl::Scene plain = scene;
    for (srefl::Object& o : plain.objects) o.fresnel = srefl::Fresnel{};
    const std::vector<float> with = srefl::ref::view_reference(scene, srefl::Method::exact, 32, 24, 3);
    const double apart = rel_l1({with, srefl::ref::view_reference(plain, srefl::Method::exact, 32, 24, 3), 32, 24});
    std::printf("CameraView: Fresnel on cones against none: rel-L1 %.3g\n", apart);
    EXPECT_GT(apart, 1e-2);
}

// A light with a size under a chrome sphere, the camera beside and below: the sphere shows the lamp
// (the glare) and the lit floor, the floor its soft shadow and the reflection.
const char* kChromeBall = R"({
  "light": {"position": [0.35, 0.9, 0.1], "intensity": 1.0, "radius": 0.12},
  "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}],
  "camera": {"position": [2.2, 0.7, 2.4], "target": [0.0, 1.9, 0.0], "fov_deg": 40}})";

TEST(CameraView_GL, SizedLightUnderAChromeSphereMatchesTheReference) {
    SREFL_REQUIRE_CONTEXT();
    expect_close("light with a size, chrome sphere", srefl::parse_scene(kChromeBall), 32, 24, 3);
}

// Soft shadows of the direct light (a light with a size): the GPU's closed forms
// (glsl/lib/*_light_visibility.glsl; the can shadows hard from the light's center) against the
// reference's quadrature over the light's directions. Not the contract's perfect-mirror figure:
// the closed forms' stated error (host/reference/light_visibility.hpp) over a picture of
// scenes/shadows.json with the light's radius 0.15 (rho/|L - F| ~ 0.1 over the shadows): measured
// rel-L1 2.5e-3 over the picture, 5.3e-3 beside the lamp's image (at 48 x 27, 3 x 3 rays: 2.8e-3;
// 1.7e-3 without the can), held at 8e-3.
TEST(CameraView_GL, SoftShadowsWithinTheClosedFormsError) {
    SREFL_REQUIRE_CONTEXT();
    std::string text = read_scene_file("shadows.json");
    const std::string point = "\"intensity\": 4}";
    ASSERT_NE(text.find(point), std::string::npos);
    text.replace(text.find(point), point.size(), "\"intensity\": 4, \"radius\": 0.15}");
    expect_close("soft shadows, scenes/shadows.json", srefl::parse_scene(text), 32, 18, 2, 8e-3);
}

// The glare of mirror `object`: the centroid (in pixels), weighted by radiance, of its pixels at
// least half as bright as its brightest (channel 0); z: that brightest value. A glare smaller
// than a pixel still has its brightest pixels where the rays meet it, on both sides alike.
dvec3 glare_centroid(const srefl::Scene& scene, const std::vector<float>& rgb, int width, int height, int object) {
    const srefl::ref::CameraFrame frame = srefl::ref::camera_frame(scene.camera, width, height);
    std::vector<int> mine;
    double peak = 0.0;
    for (int j = 0; j < height; ++j)
        for (int i = 0; i < width; ++i) {
            const dvec3 d = frame.direction(i + 0.5, j + 0.5, width, height);
            if (srefl::ref::view_first_object(scene, frame.eye, d) != object) continue;
            mine.push_back(j * width + i);
            peak = std::max(peak, double(rgb[size_t(j * width + i) * 3]));
        }
    double x = 0.0, y = 0.0, w = 0.0;
    for (int k : mine) {
        const double v = rgb[size_t(k) * 3];
        if (v < 0.5 * peak) continue;
        x += v * (k % width + 0.5), y += v * (k / width + 0.5), w += v;
    }
    return w > 0.0 ? dvec3(x / w, y / w, peak) : dvec3(0.0);
}

// The glare in each mirror where the light itself is out of the picture: a chrome ball and a
// tilted plate, a small bulb below both, the camera looking up past the bulb.
TEST(CameraView_GL, GlareInEachMirrorWithinAPixel) {
    SREFL_REQUIRE_CONTEXT();
    const srefl::Scene s = srefl::parse_scene(R"({
      "light": {"position": [0.0, 0.5, 0.0], "intensity": 1.0, "radius": 0.08},
      "objects": [
        {"type": "sphere", "center": [-0.6, 1.7, 0.3], "radius": 0.5},
        {"type": "polygon", "vertices": [[-0.1, 1.57, -1.0], [1.3, 1.99, -1.0], [1.3, 1.99, 1.0], [-0.1, 1.57, 1.0]]}],
      "camera": {"position": [1.5, 0.3, 2.0], "target": [0.2, 2.1, 0.0], "fov_deg": 50}})");
    const int W = 40, H = 30, K = 2;  // the reference's floor under the sized light is the slow part
    // The bulb is below the picture's bottom edge (so the brightest pixels are reflections).
    const srefl::ref::CameraFrame frame = srefl::ref::camera_frame(s.camera, W, H);
    const dvec3 to_light = glm::normalize(s.lights[0].position - frame.eye);
    const double vertical = glm::dot(to_light, frame.up) / glm::dot(to_light, frame.forward) / frame.tan_half_fov;
    ASSERT_LT(vertical, -1.1) << "the bulb must be out of the picture";
    const Pictures p = render_both(s, W, H, K);
    // A glare: far brighter than the lit floor a mirror shows (albedo/pi E ~ 1 here).
    const double Le = s.lights[0].intensity / (M_PI * 0.08 * 0.08);
    for (int object = 0; object < 2; ++object) {
        const dvec3 g = glare_centroid(s, p.gpu, W, H, object);
        const dvec3 r = glare_centroid(s, p.ref, W, H, object);
        std::printf("CameraView: glare in mirror %d: GPU (%.2f, %.2f) peak %.4g, reference (%.2f, %.2f) peak %.4g (Le %.4g)\n",
                    object, g.x, g.y, g.z, r.x, r.y, r.z, Le);
        ASSERT_GT(r.z, 0.05 * Le) << "no glare in mirror " << object;
        EXPECT_LT(glm::length(glm::dvec2(g.x - r.x, g.y - r.y)), 1.0) << "mirror " << object;
    }
    const double e = rel_l1(p), beside = rel_l1_beside_lights(s, p);
    std::printf("CameraView: glare scene rel-L1 %.3g, beside the lamp %.3g\n", e, beside);
    EXPECT_LE(e, 1e-3);
    EXPECT_LE(beside, 1e-3);
}

}  // namespace
