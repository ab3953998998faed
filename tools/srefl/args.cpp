#include "cli.hpp"
#include "scene_file.hpp"

#include "io/atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace srefl::cli {
namespace {

bool is_option(const std::string& s) { return s.size() > 1 && s[0] == '-'; }

double parse_number(const std::string& s, const std::string& option) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw UsageError(option + ": \"" + s + "\" is not a finite number");
    return v;
}

long long parse_integer(const std::string& s, const std::string& option, long long min, long long max) {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno == ERANGE)
        throw UsageError(option + ": \"" + s + "\" is not an integer");
    if (v < min || v > max)
        throw UsageError(option + ": " + s + " is out of range [" + std::to_string(min) + ", " +
                         std::to_string(max) + "]");
    return v;
}

}  // namespace

std::string Args::positional(const char* what) {
    auto it = std::find_if(args_.begin(), args_.end(), [](const std::string& a) { return !is_option(a); });
    if (it == args_.end()) throw UsageError(std::string("missing ") + what);
    std::string v = *it;
    args_.erase(it);
    return v;
}

bool Args::flag(const char* name) {
    auto it = std::find(args_.begin(), args_.end(), std::string(name));
    if (it == args_.end()) return false;
    args_.erase(it);
    return true;
}

std::optional<std::string> Args::value(const char* name) {
    const std::string option = name;
    auto it = std::find(args_.begin(), args_.end(), option);
    if (it == args_.end()) return std::nullopt;
    if (it + 1 == args_.end()) throw UsageError(option + " needs a value");
    std::string v = *(it + 1);
    args_.erase(it, it + 2);
    return v;
}

std::optional<std::vector<double>> Args::numbers(const char* name, int count) {
    const std::string option = name;
    auto it = std::find(args_.begin(), args_.end(), option);
    if (it == args_.end()) return std::nullopt;
    if (args_.end() - it <= count) throw UsageError(option + " needs " + std::to_string(count) + " numbers");
    std::vector<double> v;
    for (int k = 1; k <= count; ++k) v.push_back(parse_number(*(it + k), option));
    args_.erase(it, it + count + 1);
    return v;
}

std::optional<std::vector<int>> Args::integers(const char* name, int count, int min, int max) {
    const std::string option = name;
    auto it = std::find(args_.begin(), args_.end(), option);
    if (it == args_.end()) return std::nullopt;
    if (args_.end() - it <= count) throw UsageError(option + " needs " + std::to_string(count) + " integers");
    std::vector<int> v;
    for (int k = 1; k <= count; ++k) v.push_back(static_cast<int>(parse_integer(*(it + k), option, min, max)));
    args_.erase(it, it + count + 1);
    return v;
}

std::optional<long long> Args::integer(const char* name, long long min, long long max) {
    auto v = value(name);
    if (!v) return std::nullopt;
    return parse_integer(*v, std::string(name), min, max);
}

void Args::expect_empty() {
    if (!args_.empty()) throw UsageError("unexpected argument \"" + args_.front() + "\"");
}

Scene load_scene_arg(const std::string& path) {
    try {
        return load_scene(path);
    } catch (const SceneError& e) {
        throw SceneFileError(path + ": " + e.what());
    }
}

std::string output_arg(const char* option, const std::string& path) {
    try {
        check_output_path(path);
    } catch (const IoError& e) {
        throw UsageError(std::string(option) + ": " + e.what());
    }
    return path;
}

void note_paper_ignores_roughness(const Scene& scene, Method method) {
    static bool said = false;
    if (method != Method::paper || said || !has_rough_objects(scene)) return;
    said = true;
    std::fprintf(stderr, "srefl: note: the paper method ignores roughness: its rough mirrors are drawn as perfect "
                         "ones (--method exact takes it)\n");
}

Method method_arg(Args& args) {
    const auto name = args.value("--method");
    if (!name) return Method::exact;
    const auto m = parse_method(*name);
    if (!m) throw UsageError("--method: \"" + *name + "\" is not paper, exact or splat");
    return *m;
}

}  // namespace srefl::cli
