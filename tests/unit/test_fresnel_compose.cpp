// Fresnel composed per scene (docs/physics.md "Fresnel"): a scene without Fresnel compiles none of
// it (no word "fresnel" in any stage, target, floor or probe shader, comments included); a scene
// with it compiles the formulas it uses only (Schlick's, the complex index's) and the reflection
// point solvers of the kinds that have it.
#include "draw/draw_list.hpp"
#include "compose/shader_compose.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <algorithm>
#include <cctype>
#include <string>

namespace {

using namespace srefl;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

FloorVariant variant(const Scene& scene, Method method) {
    const FloorGrid grid{-4, -4, 4, 4, 64, 64};
    DrawListOptions o;
    o.method = method;
    o.extent = &grid;
    return variant_of(make_draw_list(scene, o), method);
}

const char* kEveryKind = R"({"type": "circle", "center": [-1.5, 1.6, 0], "radius": 0.5, "normal": [-0.3, -1, 0] FD},
    {"type": "circle", "center": [-1.5, 2.6, 0], "radius": 0.5 FD},
    {"type": "sphere", "center": [0.9, 1.5, 0], "radius": 0.4 FS},
    {"type": "polygon", "vertices": [[-0.5, 2.2, -0.5], [0.5, 2.2, -0.5], [0.5, 2.2, 0.5], [-0.5, 2.2, 0.5]] FP},
    {"type": "cylinder", "center": [0, 1.4, -1.2], "axis": [1, 0, 0], "radius": 0.25, "height": 2 FY})";

Scene scene_with(const std::string& fd, const std::string& fs, const std::string& fp, const std::string& fy,
                 const char* light = R"({"position": [0, 1, 0.1]})") {
    std::string o = kEveryKind;
    for (auto [key, value] : {std::pair<std::string, std::string>{" FD", fd}, {" FS", fs}, {" FP", fp}, {" FY", fy}})
        for (size_t at; (at = o.find(key)) != std::string::npos;) o.replace(at, key.size(), value);
    return parse_scene(std::string(R"({"light": )") + light + R"(, "objects": [)" + o + "]}");
}

std::vector<std::string> shaders(const Scene& scene) {
    std::vector<std::string> out;
    for (Method m : {Method::exact, Method::paper}) {
        const FloorVariant v = variant(scene, m);
        for (Target t : {Target::gl330, Target::es300, Target::vk450}) {
            for (FloorStage st : {FloorStage::map_fragment, FloorStage::view_fragment})
                out.push_back(lower(compose_floor_shader(v, st, t)));
            out.push_back(lower(compose_probe_shader(v, t, 0)));
        }
    }
    return out;
}

TEST(FresnelCompose, NoFresnelCompilesNone) {
    for (const char* light : {R"({"position": [0, 1, 0.1]})", R"({"position": [0, 1, 0.1], "radius": 0.05})"}) {
        const Scene plain = scene_with("", "", "", "", light);
        for (const std::string& s : shaders(plain)) EXPECT_EQ(s.find("fresnel"), std::string::npos) << light;
        // A colour scene without Fresnel: its channels' shaders neither.
        const Scene colour = parse_scene(std::string(R"({"light": {"position": [0, 1, 0], "color": [1, 0.5, 0.2]},
            "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5, "reflectance": [1, 0.5, 0]}]})"));
        for (const std::string& s : shaders(colour)) EXPECT_EQ(s.find("fresnel"), std::string::npos);
    }
}

TEST(FresnelCompose, OnlyTheFormulasAndKindsInUse) {
    const std::string glass = R"(, "fresnel": {"ior": 1.5})", schlick = R"(, "fresnel": "schlick")";
    // The sphere alone with the complex index: its solver's factor, no Schlick, no flat or cylinder form.
    for (const std::string& s : shaders(scene_with("", glass, "", ""))) {
        EXPECT_NE(s.find("srefl_fresnel_complex("), std::string::npos);
        EXPECT_EQ(s.find("srefl_fresnel_schlick"), std::string::npos);
        EXPECT_NE(s.find("srefl_floor_fresnel_sphere("), std::string::npos);
        EXPECT_EQ(s.find("srefl_floor_fresnel_cylinder("), std::string::npos);
        EXPECT_EQ(s.find("srefl_floor_fresnel_flat("), std::string::npos);
    }
    // Discs with Schlick's: the flat form (and the horizontal disc's through its virtual light).
    for (const std::string& s : shaders(scene_with(schlick, "", "", ""))) {
        EXPECT_NE(s.find("srefl_fresnel_schlick("), std::string::npos);
        EXPECT_EQ(s.find("srefl_fresnel_complex"), std::string::npos);
        EXPECT_NE(s.find("srefl_floor_fresnel_flat("), std::string::npos);
        EXPECT_EQ(s.find("srefl_floor_fresnel_sphere("), std::string::npos);
    }
    // Every kind, both formulas.
    for (const std::string& s : shaders(scene_with(schlick, glass, glass, schlick))) {
        for (const char* f : {"srefl_fresnel_schlick(", "srefl_fresnel_complex(", "srefl_floor_fresnel_flat(",
                              "srefl_floor_fresnel_sphere(", "srefl_floor_fresnel_cylinder("})
            EXPECT_NE(s.find(f), std::string::npos) << f;
    }
}

}  // namespace
