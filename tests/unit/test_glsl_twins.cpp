// Every function of the GLSL library (glsl/lib) has its double twin in host/reference, of the
// same name without the srefl_ prefix (README: "same names and parameter order as the GLSL"),
// and a twin test: a test source that runs the GLSL function (names srefl_NAME) and calls its
// twin (names NAME) on the same inputs. The functions without one today are listed in
// kWithoutTwinTest with where they are checked instead; the list can only shrink: a listed
// function that gains its twin and twin test fails here until its entry is removed.
#include <gtest/gtest.h>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

// name (without srefl_) -> where it is checked today.
const std::map<std::string, std::string> kWithoutTwinTest = {
    // Helpers reached through their callers' twin tests (test_mirror_twins, test_sphere_exact_glsl,
    // test_occlusion_twins, test_filtered_edge, test_probe_kinds), not on their own.
    {"sphere_sized_ray", "through srefl_sphere_irradiance_exact_sized (test_sphere_sized_glsl, test_header_errors)"},
    // The concave face's solver steps: through srefl_cylinder_inner_irradiance, which sums
    // srefl_cylinder_inner_paths (test_cylinder_inner_glsl: root counts and E against the twin).
    {"cylinder_inner_g", "through srefl_cylinder_inner_irradiance (test_cylinder_inner_glsl, test_header_errors)"},
    {"cylinder_inner_root", "through srefl_cylinder_inner_irradiance (test_cylinder_inner_glsl, test_header_errors)"},
    {"cylinder_inner_crosses", "through srefl_cylinder_inner_irradiance (test_cylinder_inner_glsl, test_header_errors)"},
    {"cylinder_inner_paths", "its sum is srefl_cylinder_inner_irradiance (test_cylinder_inner_glsl, test_header_errors)"},
};

std::string root() { return std::string(SREFL_TEST_SCENES) + "/../.."; }

std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The text without its // comments: a name in a comment is no declaration.
std::string code_of(const std::string& text) {
    std::string out;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) out += line.substr(0, line.find("//")) + "\n";
    return out;
}

std::vector<fs::path> files(const fs::path& dir, const std::string& ext, bool recursive) {
    std::vector<fs::path> out;
    auto add = [&](const fs::directory_entry& e) {
        if (e.is_regular_file() && e.path().extension() == ext) out.push_back(e.path());
    };
    if (recursive)
        for (const auto& e : fs::recursive_directory_iterator(dir)) add(e);
    else
        for (const auto& e : fs::directory_iterator(dir)) add(e);
    return out;
}

// The srefl_ functions each library file defines (a return type at the start of the line).
std::vector<std::string> library_functions() {
    const std::regex def(R"(^\s*(float|int|bool|void|[iu]?vec[234]|mat[234])\s+srefl_(\w+)\s*\()");
    std::vector<std::string> out;
    for (const fs::path& p : files(root() + "/glsl/lib", ".glsl", false)) {
        std::istringstream lines(code_of(read(p)));
        std::string line;
        std::smatch m;
        while (std::getline(lines, line))
            if (std::regex_search(line, m, def)) out.push_back(m[2]);
    }
    return out;
}

// NAME( as a whole name: "srefl_NAME(" has no word boundary before NAME, so it does not count.
bool calls(const std::string& text, const std::string& name) {
    return std::regex_search(text, std::regex("\\b" + name + "\\s*\\("));
}

TEST(GlslTwins, EveryLibraryFunctionHasItsTwinAndTwinTest) {
    const std::vector<std::string> functions = library_functions();
    ASSERT_GT(functions.size(), 40u) << "glsl/lib not found under " << root();
    std::string reference;
    for (const fs::path& p : files(root() + "/host/reference", ".hpp", false)) reference += code_of(read(p));
    std::vector<std::string> tests;
    for (const fs::path& p : files(root() + "/tests", ".cpp", true))
        if (p.filename() != "test_glsl_twins.cpp") tests.push_back(read(p));  // its allow-list names them all

    for (const std::string& name : functions) {
        const bool twin = calls(reference, name);
        bool twin_test = false;
        for (const std::string& t : tests)
            twin_test = twin_test || (t.find("srefl_" + name + "(") != std::string::npos && calls(t, name));
        if (kWithoutTwinTest.count(name))
            EXPECT_FALSE(twin && twin_test) << name << " now has its twin and a twin test: remove it from kWithoutTwinTest";
        else {
            EXPECT_TRUE(twin) << "srefl_" << name << " (glsl/lib) has no twin " << name << " in host/reference";
            EXPECT_TRUE(twin_test) << "srefl_" << name << " (glsl/lib) has no test that runs it against ref::" << name;
        }
    }
    for (const auto& [name, why] : kWithoutTwinTest)
        EXPECT_NE(std::find(functions.begin(), functions.end(), name), functions.end())
            << name << " is in kWithoutTwinTest but no longer in glsl/lib: remove it";
}

}  // namespace
