#include "stability/catalog.hpp"
#include "scene_file.hpp"

#include "colour/channel_scenes.hpp"
#include "io/printable.hpp"

#include <nlohmann/json.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace srefl::stability {

namespace {

bool has_catalog(const std::string& dir) { return std::ifstream(dir + "/catalog.json").good(); }

std::string executable_dir() {
    char buf[4096];
    const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0) return "";
    std::string path(buf, static_cast<size_t>(n));
    return path.substr(0, path.rfind('/'));
}

}  // namespace

std::string find_catalog(const std::string& dir) {
    if (!dir.empty()) return has_catalog(dir) ? dir : "";
    if (has_catalog("tests/stability")) return "tests/stability";
    const std::string beside = executable_dir() + "/../tests/stability";
    return has_catalog(beside) ? beside : "";
}

namespace {

using json = nlohmann::json;

// Bad catalog input names its field as a scene's does: "FILE: cases[3].size: what is wrong".
struct CatalogField {
    const std::string& file;
    [[noreturn]] void fail(const std::string& field, const std::string& what) const {
        throw SceneError(printable(file + ": " + field + ": " + what));
    }
    const std::string& text(const json& c, const char* key, const std::string& at) const {
        if (!c.contains(key)) fail(at + "." + key, "missing");
        if (!c[key].is_string() || c[key].get_ref<const std::string&>().empty()) fail(at + "." + key, "must be a non-empty string");
        return c[key].get_ref<const std::string&>();
    }
    std::vector<double> numbers(const json& c, const char* key, const std::string& at, size_t count) const {
        if (!c.contains(key)) fail(at + "." + key, "missing");
        const json& a = c[key];
        if (!a.is_array() || a.size() != count) fail(at + "." + key, "must be an array of " + std::to_string(count) + " numbers");
        std::vector<double> v;
        for (size_t k = 0; k < count; ++k) {
            if (!a[k].is_number() || !std::isfinite(a[k].get<double>()))
                fail(at + "." + key + "[" + std::to_string(k) + "]", "must be a finite number");
            v.push_back(a[k].get<double>());
        }
        return v;
    }
};

}  // namespace

std::vector<Case> parse_catalog(const std::string& text, const std::string& file,
                                const std::function<Scene(const std::string& scene_name)>& load) {
    const CatalogField f{file};
    json j;
    try {
        j = json::parse(text);
    } catch (const json::exception& e) {
        throw SceneError(printable(file + ": not valid JSON: " + shortened_json_error(e.what())));
    }
    if (!j.is_object()) f.fail("cases", "the catalog must be an object {\"cases\": [...]}");
    for (const auto& item : j.items())
        if (item.key() != "cases") f.fail(shortened(item.key()), "unknown key");
    if (!j.contains("cases") || !j["cases"].is_array()) f.fail("cases", "must be an array");
    std::vector<Case> cases;
    for (size_t i = 0; i < j["cases"].size(); ++i) {
        const json& c = j["cases"][i];
        const std::string at = "cases[" + std::to_string(i) + "]";
        if (!c.is_object()) f.fail(at, "must be an object");
        for (const auto& item : c.items()) {
            bool known = false;
            for (const char* k : {"name", "what", "scene", "extent", "size", "bound", "bound_why", "point_bound", "filter"}) known = known || item.key() == k;
            if (!known) f.fail(at + "." + shortened(item.key()), "unknown key");
        }
        Case k;
        k.name = f.text(c, "name", at);
        k.what = f.text(c, "what", at);
        const std::string scene = f.text(c, "scene", at);
        const std::vector<double> e = f.numbers(c, "extent", at, 4);
        const std::vector<double> s = f.numbers(c, "size", at, 2);
        for (size_t a = 0; a < 2; ++a)
            if (!(s[a] >= 1 && s[a] <= kCatalogMaxSide && s[a] == std::floor(s[a])))
                f.fail(at + ".size[" + std::to_string(a) + "]", "must be an integer in [1, " + std::to_string(kCatalogMaxSide) + "]");
        for (size_t a = 0; a < 4; ++a)
            if (!(std::abs(e[a]) <= kSceneMaxLength))
                f.fail(at + ".extent[" + std::to_string(a) + "]", "must be in [-1e+07, 1e+07]");
        k.grid = {e[0], e[1], e[2], e[3], int(s[0]), int(s[1])};
        if (!(e[2] > e[0]) || !(e[3] > e[1]) || !(k.grid.dx() > 0.0) || !(k.grid.dz() > 0.0))
            f.fail(at + ".extent", "needs X1 > X0 and Z1 > Z0, by more than a pixel's rounding");
        if (!c.contains("bound")) f.fail(at + ".bound", "missing");
        if (!c["bound"].is_number() || !(c["bound"].get<double>() > 0.0 && c["bound"].get<double>() <= 1.0))
            f.fail(at + ".bound", "must be a number in (0, 1]");
        k.bound = c["bound"].get<double>();
        k.bound_why = f.text(c, "bound_why", at);
        if (c.contains("point_bound")) {
            if (!c["point_bound"].is_number() || !(c["point_bound"].get<double>() > 0.0 && c["point_bound"].get<double>() <= 1.0))
                f.fail(at + ".point_bound", "must be a number in (0, 1]");
            k.point_bound = c["point_bound"].get<double>();
        }
        if (c.contains("filter")) {
            if (!c["filter"].is_boolean()) f.fail(at + ".filter", "must be true or false");
            k.filter = c["filter"].get<bool>();
        }
        try {
            k.scene = load(scene);
        } catch (const SceneError& err) {
            throw SceneError(printable(file + ": " + at + ".scene: " + err.what()));
        }
        cases.push_back(std::move(k));
    }
    return cases;
}

std::vector<Case> load_catalog(const std::string& dir) {
    const std::string file = dir + "/catalog.json";
    std::string text;
    try {
        text = read_scene_text(file);
    } catch (const SceneError& e) {
        throw SceneError(printable(file + ": " + e.what()));
    }
    return parse_catalog(text, file, [&](const std::string& scene) {
        const std::string path = dir + "/" + scene;
        try {
            // A colour scene's table is its channel 0's (colour/channel_scenes.hpp): the grey
            // pipeline each channel runs.
            const Scene s = load_scene(path);
            return s.colour ? channel_scene(s, 0) : s;
        } catch (const SceneError& e) {
            throw SceneError(dir + "/" + shortened(scene) + ": " + e.what());
        }
    });
}

}  // namespace srefl::stability
