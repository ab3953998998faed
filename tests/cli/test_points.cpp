// `srefl points` end to end: the JSON it prints against an independent computation of the
// characteristic points (the law of reflection applied to the rays through the disc's center and
// rim; the tangency circle from |T - C| = r and (T - L).(T - C) = 0), to 1e-9 relative.
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include "../support/mirror_landing.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>

namespace {

using glm::dvec3;
using json = nlohmann::json;

json run_points(const std::string& scene_json, int* rc = nullptr) {
    // One file per test process: ctest -j runs these tests side by side.
    const std::string path = testing::TempDir() + "srefl_points_" + std::to_string(getpid()) + ".json";
    std::ofstream(path) << scene_json;
    FILE* pipe = popen((std::string(SREFL_BINARY) + " points " + path + " 2>/dev/null").c_str(), "r");
    std::string out;
    std::array<char, 4096> buf;
    while (size_t n = std::fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
    const int status = pclose(pipe);
    if (rc) *rc = WEXITSTATUS(status);
    return out.empty() ? json() : json::parse(out);
}

dvec3 vec(const json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

std::string num(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}
std::string arr(dvec3 v) { return "[" + num(v.x) + ", " + num(v.y) + ", " + num(v.z) + "]"; }

// Where the ray from L through Q lands after a horizontal mirror at Q (normal -y).
dvec3 landing(dvec3 L, dvec3 Q) { return srefl::test::mirror_landing(L, Q, {0, -1, 0}); }

TEST(CliPoints, CircleMatchesReflectedRays) {
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 20; ++trial) {
        const dvec3 P{5 * u(rng), 2 + u(rng), 5 * u(rng)};
        const double r = 0.3 + 0.2 * u(rng);
        const dvec3 L{P.x + u(rng), P.y * (0.5 + 0.4 * u(rng)), P.z + u(rng)};
        const json j = run_points(R"({"light": {"position": )" + arr(L) + R"(}, "objects": [{"type": "circle", "center": )" +
                                  arr(P) + R"(, "radius": )" + num(r) + "}]}");
        const json& o = j[0];
        ASSERT_TRUE(o["reflects"].get<bool>());
        const dvec3 center = landing(L, P);
        const dvec3 rim = landing(L, P + dvec3(r, 0, 0));
        const double r1 = std::hypot(rim.x - center.x, rim.z - center.z);
        const double scale = std::abs(r1) + glm::length(center);
        EXPECT_NEAR(vec(o["center"]).x, center.x, 1e-9 * scale);
        EXPECT_NEAR(vec(o["center"]).z, center.z, 1e-9 * scale);
        EXPECT_EQ(vec(o["center"]).y, 0.0);
        EXPECT_NEAR(o["radius"].get<double>(), r1, 1e-9 * r1);
        const dvec3 Lv = vec(o["virtual_light"]);
        EXPECT_NEAR(glm::length(Lv - dvec3(L.x, 2 * P.y - L.y, L.z)), 0.0, 1e-12 * glm::length(Lv));
    }
}

TEST(CliPoints, NoReflectionSaysWhy) {
    const json j = run_points(R"({"light": {"position": [0, 3, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})");
    EXPECT_FALSE(j[0]["reflects"].get<bool>());
    EXPECT_FALSE(j[0]["reason"].get<std::string>().empty());
    const json k = run_points(R"({"light": {"position": [0, -1, 0]}, "objects": [{"type": "sphere", "center": [0, 2, 0], "radius": 0.5}]})");
    EXPECT_FALSE(k[0]["reflects"].get<bool>());
}

TEST(CliPoints, SphereTangencyCircle) {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int trial = 0; trial < 20; ++trial) {
        const dvec3 C{3 * u(rng), 2 + u(rng), 3 * u(rng)};
        const double r = 0.5 + 0.3 * u(rng);
        const dvec3 L{C.x + 2 * u(rng), 0.5 + 0.3 * u(rng), C.z + 2 * u(rng)};
        const json j = run_points(R"({"light": {"position": )" + arr(L) + R"(}, "objects": [{"type": "sphere", "center": )" +
                                  arr(C) + R"(, "radius": )" + num(r) + "}]}");
        const json& t = j[0]["tangency"];
        const dvec3 Ct = vec(t["center"]), n = vec(t["normal"]);
        const double rt = t["radius"].get<double>();
        // Any point of the tangency circle: on the sphere, and its tangent ray passes through L.
        const dvec3 e = glm::normalize(glm::cross(n, dvec3(0.3, 1, 0.2)));
        for (double a = 0; a < 6.28; a += 0.7) {
            const dvec3 T = Ct + rt * (std::cos(a) * e + std::sin(a) * glm::cross(n, e));
            EXPECT_NEAR(glm::length(T - C), r, 1e-9 * r);
            EXPECT_NEAR(glm::dot(T - L, T - C) / (glm::length(T - L) * r), 0.0, 1e-9);
        }
        EXPECT_NEAR(glm::length(n - glm::normalize(L - C)), 0.0, 1e-12);
        ASSERT_TRUE(j[0].contains("paper_patch"));
        ASSERT_TRUE(j[0].contains("virtual_light"));
    }
}

TEST(CliPoints, InvalidSceneExits2) {
    int rc = 0;
    run_points(R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": -1}]})", &rc);
    EXPECT_EQ(rc, 2);
}

}  // namespace
