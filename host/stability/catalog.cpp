#include "stability/catalog.hpp"

#include <nlohmann/json.hpp>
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

std::vector<Case> load_catalog(const std::string& dir) {
    std::ifstream in(dir + "/catalog.json");
    if (!in) throw SceneError(dir + "/catalog.json: cannot open the file");
    std::ostringstream text;
    text << in.rdbuf();
    std::vector<Case> cases;
    try {
        const nlohmann::json j = nlohmann::json::parse(text.str());
        for (const auto& c : j.at("cases")) {
            Case k;
            k.name = c.at("name").get<std::string>();
            k.what = c.at("what").get<std::string>();
            const std::string file = dir + "/" + c.at("scene").get<std::string>();
            try {
                k.scene = load_scene(file);
            } catch (const SceneError& e) {
                throw SceneError(file + ": " + e.what());
            }
            const auto e = c.at("extent").get<std::vector<double>>();
            const auto s = c.at("size").get<std::vector<int>>();
            if (e.size() != 4 || s.size() != 2) throw SceneError(k.name + ": extent needs 4 numbers, size 2");
            k.grid = {e[0], e[1], e[2], e[3], s[0], s[1]};
            k.bound = c.at("bound").get<double>();
            k.bound_why = c.at("bound_why").get<std::string>();
            cases.push_back(std::move(k));
        }
    } catch (const nlohmann::json::exception& e) {
        throw SceneError(dir + "/catalog.json: " + e.what());
    }
    return cases;
}

}  // namespace srefl::stability
