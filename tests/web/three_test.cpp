// The three.js drop-in (web/three/srefl_three.js) proven by pixels: headless Chromium loads
// tests/web/three_harness.html, where three's WebGLRenderer draws a MeshStandardMaterial floor
// with srefl's term in probe mode (a disc and a sphere over the floor, a point light below them)
// into a float render target; each pixel comes back as (E, F.x, F.z) and E is compared with the
// double reference (host/reference) at that very floor point F, with the same float32-rounded
// parameters. The same pixels must also fail against the reference of a light moved by 1e-2:
// the bound can see a misplaced light.
// Exit 0 pass, 1 fail, 77 skip (no Chromium, or three not installed by tools/setup.sh; a failure
// under SREFL_REQUIRE_GL=1).
// Usage: srefl_three_test SOURCE_DIR [WORK_DIR]
#include "base64.hpp"
#include "../support/client_skip.hpp"
#include "headless_chromium.hpp"
#include "reference/circle.hpp"
#include "reference/sphere.hpp"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// The bound; float32 against double is ~1e-7 relative (tests/web/webgl_test.cpp).
constexpr double kMaxRelL1 = 1e-5;
constexpr int kSide = 64;                            // pixels a side
constexpr double kX0 = -6, kZ0 = -5, kX1 = 4, kZ1 = 5;  // the floor rectangle drawn
// A point this close to a lit region's edge tests float32 rounding, not the term: left out
// (as tests/web/webgl_test.cpp's kEdgeMargin).
constexpr double kEdgeMargin = 1e-4;

// The scene, float32-rounded once: the page gets these floats, the reference the same values.
struct Disc { glm::dvec3 center, normal; double radius, reflectance; };
struct Sphere { glm::dvec3 center; double radius, reflectance; };
struct Scene {
    glm::dvec3 light;
    double intensity;
    Disc disc;
    Sphere sphere;
};

glm::dvec3 f32(glm::dvec3 v) { return glm::dvec3(glm::vec3(v)); }
double f32(double v) { return double(float(v)); }

Scene scene() {
    // The disc faces down and a little toward the light; the sphere beside it. The light below both.
    return {f32(glm::dvec3(0.0, 0.8, 0.0)), f32(10.0),
            {f32(glm::dvec3(-1.2, 1.6, 0.0)), f32(glm::normalize(glm::dvec3(0.25, -1.0, 0.0))), f32(0.5), f32(0.9)},
            {f32(glm::dvec3(1.2, 1.5, 0.3)), f32(0.5), f32(0.8)}};
}

// The disc's E and the sphere's at F.
glm::dvec2 terms(const Scene& s, glm::dvec3 F) {
    return {srefl::ref::circle_irradiance_exact(F, s.light, s.intensity, s.disc.center, s.disc.normal, s.disc.radius,
                                                s.disc.reflectance),
            srefl::ref::sphere_irradiance_exact(F, s.light, s.intensity, s.sphere.center, s.sphere.radius,
                                                s.sphere.reflectance)};
}

nlohmann::json v3(glm::dvec3 v) { return {float(v.x), float(v.y), float(v.z)}; }

nlohmann::json fixture(const Scene& s) {
    return {{"light", v3(s.light)},
            {"intensity", float(s.intensity)},
            {"discs", {{{"center", v3(s.disc.center)}, {"normal", v3(s.disc.normal)}, {"radius", float(s.disc.radius)},
                        {"reflectance", float(s.disc.reflectance)}}}},
            {"spheres", {{{"center", v3(s.sphere.center)}, {"radius", float(s.sphere.radius)},
                          {"reflectance", float(s.sphere.reflectance)}}}},
            {"floor", {kX0, kZ0, kX1, kZ1}},
            {"width", kSide},
            {"height", kSide}};
}

struct Error { double rel_l1 = 0.0, max_rel = 0.0; int lit = 0, disc_lit = 0, left_out = 0; };

// sum |E - E_ref| / sum E_ref over the pixels (E, F.x, F.z, 1), the reference that of `s`.
Error compare(const std::vector<float>& px, const Scene& s) {
    Error e;
    double diff = 0.0, sum = 0.0;
    for (size_t k = 0; k + 3 < px.size(); k += 4) {
        const glm::dvec3 F(px[k + 1], 0.0, px[k + 2]);
        const glm::dvec2 e_ref = terms(s, F);
        const double want = e_ref.x + e_ref.y;
        // Each term's edge: the sphere's light, lit all over, would hide the disc's.
        const glm::bvec2 lit = glm::greaterThan(e_ref, glm::dvec2(0.0));
        bool near_edge = false;
        for (glm::dvec3 d : {glm::dvec3(kEdgeMargin, 0, 0), glm::dvec3(0, 0, kEdgeMargin)})
            near_edge = near_edge || glm::greaterThan(terms(s, F + d), glm::dvec2(0.0)) != lit ||
                        glm::greaterThan(terms(s, F - d), glm::dvec2(0.0)) != lit;
        if (near_edge) {
            ++e.left_out;
            continue;
        }
        diff += std::abs(px[k] - want);
        sum += want;
        e.lit += want > 0.0;
        e.disc_lit += lit.x;
        if (want > 0.0) e.max_rel = std::max(e.max_rel, std::abs(px[k] - want) / want);
    }
    e.rel_l1 = sum > 0.0 ? diff / sum : INFINITY;
    return e;
}

int run(const fs::path& source, const fs::path& work) {
    const auto chromium = srefl::test::find_chromium();
    if (!chromium) return srefl::test::cannot_start("no Chromium (set SREFL_CHROMIUM or install chromium)");
    if (!fs::exists(source / "web/three/node_modules/three/build/three.module.js"))
        return srefl::test::cannot_start("three.js not installed in web/three/node_modules (run tools/setup.sh)");

    const Scene s = scene();
    fs::create_directories(work);
    const fs::path fixture_js = fs::absolute(work / "three_fixture.js");
    std::ofstream(fixture_js) << "window.SREFL_THREE_FIXTURE = " << fixture(s).dump() << ";\n";
    const std::string url = "file://" + fs::absolute(source / "tests/web/three_harness.html").string() +
                            "?fixture=file://" + fixture_js.string();
    std::string dom;
    try {
        dom = srefl::test::dump_dom(*chromium, url, 120, "--allow-file-access-from-files");
    } catch (const std::exception& e) {
        return srefl::test::cannot_start(e.what());
    }
    const std::string open = "<pre id=\"result\">", close = "</pre>";
    const size_t a = dom.find(open), b = dom.find(close, a);
    if (a == std::string::npos || b == std::string::npos) {
        std::printf("FAIL: the page's DOM has no result (%zu bytes back)\n", dom.size());
        return 1;
    }
    nlohmann::json result;
    try {
        result = nlohmann::json::parse(dom.substr(a + open.size(), b - a - open.size()));
    } catch (const std::exception&) {
        std::printf("FAIL: the page's result is not JSON: %s\n", dom.substr(a + open.size(), 200).c_str());
        return 1;
    }
    if (result.contains("error")) {
        std::printf("FAIL: the page reports: %s\n", result["error"].get<std::string>().c_str());
        return 1;
    }
    std::printf("three.js r%s, WebGL 2 renderer: %s\n", result.value("three", "?").c_str(),
                result.value("renderer", "?").c_str());
    const std::vector<unsigned char> bytes = srefl::test::from_base64(result["values"].get<std::string>());
    std::vector<float> px(bytes.size() / sizeof(float));
    std::memcpy(px.data(), bytes.data(), px.size() * sizeof(float));
    if (px.size() != size_t(4 * kSide * kSide)) {
        std::printf("FAIL: %zu values back, %d expected\n", px.size(), 4 * kSide * kSide);
        return 1;
    }
    // Each pixel's F is its cell's center (the harness's camera); a finite E everywhere.
    const double dx = (kX1 - kX0) / kSide, dz = (kZ1 - kZ0) / kSide;
    for (int j = 0; j < kSide; ++j)
        for (int i = 0; i < kSide; ++i) {
            const float* p = &px[4 * (j * kSide + i)];
            const double x = kX0 + (i + 0.5) * dx, z = kZ1 - (j + 0.5) * dz;
            if (!std::isfinite(p[0]) || std::abs(p[1] - x) > 1e-3 * dx || std::abs(p[2] - z) > 1e-3 * dz) {
                std::printf("FAIL: pixel (%d, %d): E %g at F (%g, %g), its cell's center is (%g, %g)\n", i, j, p[0],
                            p[1], p[2], x, z);
                return 1;
            }
        }
    const Error e = compare(px, s);
    // Both mirrors must light some of the points compared, or a term could be missing unseen.
    const bool ok = e.disc_lit > 0 && e.lit > e.disc_lit && e.rel_l1 <= kMaxRelL1;
    std::printf("%s three_floor  rel-L1 %.2e  max rel %.2e  (%d lit points, %d by the disc, %d at an edge left out)\n",
                ok ? "ok  " : "FAIL", e.rel_l1, e.max_rel, e.lit, e.disc_lit, e.left_out);
    Scene moved = s;
    moved.light.x += 1e-2;
    const Error m = compare(px, moved);
    const bool sees = m.rel_l1 > kMaxRelL1;
    std::printf("%s the light moved by 1e-2 in x: rel-L1 %.2e (must exceed %.0e)\n", sees ? "ok  " : "FAIL",
                m.rel_l1, kMaxRelL1);
    return ok && sees ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: srefl_three_test SOURCE_DIR [WORK_DIR]\n");
        return 2;
    }
    try {
        return run(argv[1], argc > 2 ? argv[2] : fs::temp_directory_path() / "srefl_three_test");
    } catch (const std::exception& e) {
        std::printf("FAIL: %s\n", e.what());
        return 1;
    }
}
