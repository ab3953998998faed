// WebGL 2, proven by pixels (issue 14): headless Chromium (ANGLE on SwiftShader) loads
// tests/web/harness.html, which
//   lib:  compiles a fragment shader of its own that #includes glsl/lib functions through the
//         page's JavaScript include resolution (web/glsl_include.js), evaluates them at float32
//         floor points given here, and returns E's bits (RGBA32UI);
//   map:  compiles `srefl shader SCENE --target es300` (and its --vertex) as printed, fills its
//         uniform blocks with pack_floor_blocks' bytes (what the OpenGL host uploads) and draws
//         the floor map into an RGBA32F target (tests/support/client_maps.hpp);
// and compares every value with the double-precision reference (host/reference, srefl::ref) at
// the very same points (lib: with the same float32-rounded parameters; map: ref::floor_map's
// sub-samples). Exit 0 pass, 1 fail, 77 skip (no Chromium; a failure under SREFL_REQUIRE_GL=1).
// Usage: srefl_webgl_test SREFL SOURCE_DIR [WORK_DIR]
#include "base64.hpp"
#include "../support/client_maps.hpp"
#include "../support/client_skip.hpp"
#include "headless_chromium.hpp"
#include "reference/circle.hpp"
#include "reference/map_error.hpp"
#include "reference/sphere.hpp"
#include "scene_file.hpp"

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
using srefl::test::from_base64;
using srefl::test::to_base64;

// rel-L1 bound of the issue. The float32 evaluation's own error is ~1e-7 relative
// (glsl/lib/sphere_irradiance_exact.glsl: ~2e-7 for the solver); SwiftShader's highp division
// and inversesqrt are within the few ULP the GLSL ES precision tables allow.
constexpr double kMaxRelL1 = 1e-5;
constexpr int kPointsPerSide = 64;

// A library function at a grid of floor points of one scene's first light and object.
struct LibCase {
    const char* name;
    const char* scene;  // under SOURCE_DIR
    const char* function;  // the GLSL function the page's shader calls (srefl_ omitted)
    double x0, z0, x1, z1;  // the points: pixel centers of a kPointsPerSide^2 grid
};

const LibCase kLibCases[] = {
    {"fig3_circle_offset", "scenes/paper_fig3_circle_offset.json", "circle_irradiance_exact", -4, -4, 4, 4},
    {"circle_tilted", "tests/scenes/circle/tilted.json", "circle_irradiance_exact", -3, -3, 3, 3},
    {"fig4_sphere_below", "scenes/paper_fig4_sphere_below.json", "sphere_irradiance_exact", -4, -4, 4, 4},
    {"fig4_sphere_offset", "scenes/paper_fig4_sphere_offset.json", "sphere_irradiance_exact", -4, -4, 4, 4},
    {"sphere_beside_light", "tests/scenes/sphere/outside_xl.json", "sphere_irradiance_exact", -6, -4, 2, 4},
};

glm::dvec3 as_float(glm::dvec3 v) { return glm::dvec3(glm::vec3(v)); }
double as_float(double v) { return double(float(v)); }

struct Expected {
    nlohmann::json fixture;           // what the page gets
    std::vector<double> reference;    // E per point, double
    std::vector<bool> compared;       // false: within kEdgeMargin of a lit region's edge
};

// Where E jumps from 0 to its value (a patch's or the shadow's edge), float32 rounding of F and of
// the parameters moves the edge by ~1e-6 scene units; a point that close to it tests the rounding,
// not the function. Points with an edge within this distance (seen by the double reference at
// F +- margin in x and z) are left out, and counted.
constexpr double kEdgeMargin = 1e-4;

Expected lib_case(const LibCase& c, const fs::path& source) {
    const srefl::Scene scene = srefl::load_scene((source / c.scene).string());
    const srefl::Light& light = scene.lights.at(0);
    const srefl::Object& o = scene.objects.at(0);
    const glm::dvec3 L = as_float(light.position), P = as_float(o.center), n = as_float(o.normal);
    const double I = as_float(light.intensity), r = as_float(o.radius), R = as_float(o.reflectance);
    const bool circle = std::strcmp(c.function, "circle_irradiance_exact") == 0;
    auto E = [&](glm::dvec3 F) {
        return circle ? srefl::ref::circle_irradiance_exact(F, L, I, P, n, r, R)
                      : srefl::ref::sphere_irradiance_exact(F, L, I, P, r, R);
    };
    Expected out;
    std::vector<float> points;
    const int N = kPointsPerSide;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            const float x = float(c.x0 + (i + 0.5) * (c.x1 - c.x0) / N), z = float(c.z0 + (j + 0.5) * (c.z1 - c.z0) / N);
            points.insert(points.end(), {x, 0.0f, z, 1.0f});
            const glm::dvec3 F(x, 0.0, z);
            const double e = E(F);
            bool near_edge = false;
            for (glm::dvec3 d : {glm::dvec3(kEdgeMargin, 0, 0), glm::dvec3(0, 0, kEdgeMargin)})
                near_edge = near_edge || (E(F + d) > 0.0) != (e > 0.0) || (E(F - d) > 0.0) != (e > 0.0);
            out.reference.push_back(e);
            out.compared.push_back(!near_edge);
        }
    out.fixture = {{"name", c.name},
                   {"function", c.function},
                   {"width", N},
                   {"height", N},
                   {"points", to_base64(points.data(), points.size() * sizeof(float))},
                   {"light", {float(L.x), float(L.y), float(L.z)}},
                   {"intensity", float(I)},
                   {"center", {float(P.x), float(P.y), float(P.z)}},
                   {"normal", {float(n.x), float(n.y), float(n.z)}},
                   {"radius", float(r)},
                   {"reflectance", float(R)}};
    return out;
}

std::vector<float> floats(const std::string& base64) {
    const std::vector<unsigned char> bytes = from_base64(base64);
    std::vector<float> out(bytes.size() / sizeof(float));
    std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
    return out;
}

// sum |E - E_ref| / sum E_ref over the compared points; false when a value is missing or not finite.
bool compare(const char* name, const std::vector<float>& got, const Expected& want) {
    if (got.size() != want.reference.size()) {
        std::printf("FAIL %-22s %zu values back, %zu expected\n", name, got.size(), want.reference.size());
        return false;
    }
    double diff = 0.0, sum = 0.0, worst = 0.0;
    int left_out = 0, lit = 0;
    for (size_t k = 0; k < got.size(); ++k) {
        if (!std::isfinite(got[k])) {
            std::printf("FAIL %-22s value %zu is %g\n", name, k, double(got[k]));
            return false;
        }
        if (!want.compared[k]) {
            ++left_out;
            continue;
        }
        diff += std::abs(got[k] - want.reference[k]);
        sum += want.reference[k];
        lit += want.reference[k] > 0.0;
        if (want.reference[k] > 0.0) worst = std::max(worst, std::abs(got[k] - want.reference[k]) / want.reference[k]);
    }
    const double rel_l1 = sum > 0.0 ? diff / sum : diff;
    const bool ok = sum > 0.0 && rel_l1 <= kMaxRelL1;
    std::printf("%s %-22s rel-L1 %.2e  max rel %.2e  (%d lit points, %d at an edge left out)%s\n", ok ? "ok  " : "FAIL",
                name, rel_l1, worst, lit, left_out, sum > 0.0 ? "" : ": nothing lit");
    return ok;
}

bool compare_map(const srefl::test::ClientMap& m, const std::vector<float>& E) {
    if (E.size() != m.reference.pixels.size()) {
        std::printf("FAIL %-28s %zu values back, %zu expected\n", m.name.c_str(), E.size(), m.reference.pixels.size());
        return false;
    }
    srefl::Image map(m.grid.width, m.grid.height);
    map.pixels = E;
    const srefl::MapError e = srefl::compare_maps(map, m.reference);
    double sum = 0.0;
    for (float v : m.reference.pixels) sum += v;
    const bool ok = e.finite && sum > 0.0 && e.rel_l1 <= srefl::test::kClientMaxRelL1;
    std::printf("%s %-28s rel-L1 %.2e  max %.2e  IoU %.5f%s\n", ok ? "ok  " : "FAIL", m.name.c_str(), e.rel_l1,
                e.rel_max, e.iou, !e.finite ? "  (not finite)" : sum > 0.0 ? "" : "  (nothing lit)");
    return ok;
}

nlohmann::json map_fixture(const srefl::test::ClientMap& m) {
    nlohmann::json blocks = nlohmann::json::array();
    for (const srefl::PackedBlock& b : m.blocks)
        blocks.push_back({{"name", b.name}, {"binding", b.binding}, {"bytes", to_base64(b.bytes.data(), b.bytes.size())}});
    return {{"name", m.name},         {"vertex", m.vertex},          {"fragment", m.fragment},
            {"width", m.grid.width}, {"height", m.grid.height}, {"blocks", blocks}};
}

int run(const std::string& srefl, const fs::path& source, const fs::path& work) {
    const auto chromium = srefl::test::find_chromium();
    if (!chromium) return srefl::test::cannot_start("no Chromium (set SREFL_CHROMIUM or install chromium)");

    std::vector<Expected> lib;
    nlohmann::json fixture = {{"lib", nlohmann::json::array()}, {"maps", nlohmann::json::array()}};
    for (const LibCase& c : kLibCases) {
        lib.push_back(lib_case(c, source));
        fixture["lib"].push_back(lib.back().fixture);
    }
    const std::vector<srefl::test::ClientMap> maps = srefl::test::client_maps(srefl, source.string(), srefl::Target::es300);
    for (const auto& m : maps) fixture["maps"].push_back(map_fixture(m));

    fs::create_directories(work);
    const fs::path fixture_js = fs::absolute(work / "webgl_fixture.js");
    std::ofstream(fixture_js) << "window.SREFL_FIXTURE = " << fixture.dump() << ";\n";
    const std::string url = "file://" + fs::absolute(source / "tests/web/harness.html").string() + "?fixture=file://" +
                            fixture_js.string();
    std::string dom;
    try {
        dom = srefl::test::dump_dom(*chromium, url);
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
    } catch (const std::exception& e) {
        std::printf("FAIL: the page's result is not JSON: %s\n", dom.substr(a + open.size(), 200).c_str());
        return 1;
    }
    if (result.contains("error")) {
        std::printf("FAIL: the page reports: %s\n", result["error"].get<std::string>().c_str());
        return 1;
    }
    std::printf("WebGL 2 renderer: %s\n", result.value("renderer", "?").c_str());
    bool ok = result["lib"].size() == lib.size();
    for (size_t k = 0; k < lib.size() && k < result["lib"].size(); ++k)
        ok = compare(kLibCases[k].name, floats(result["lib"][k]["values"]), lib[k]) && ok;
    ok = ok && result["maps"].size() == maps.size();
    for (size_t k = 0; k < maps.size() && k < result["maps"].size(); ++k)
        ok = compare_map(maps[k], floats(result["maps"][k]["values"])) && ok;
    return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: srefl_webgl_test SREFL SOURCE_DIR [WORK_DIR]\n");
        return 2;
    }
    try {
        return run(argv[1], argv[2], argc > 3 ? argv[3] : fs::temp_directory_path() / "srefl_webgl_test");
    } catch (const std::exception& e) {
        std::printf("FAIL: %s\n", e.what());
        return 1;
    }
}
