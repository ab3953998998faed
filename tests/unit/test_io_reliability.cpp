// Issue 16 at the library level: AtomicFile keeps the old file through a failure or a kill at
// any moment of a write; printable() keeps messages one printable line; the PFM reader checks
// its header against the bytes there are; the scene parser's overflow marking is linear and
// touches numbers only; one reach decision at the edge of validity.
#include "io/atomic_file.hpp"
#include "io/image_io.hpp"
#include "io/printable.hpp"
#include "reference/floor_map.hpp"
#include "reference/reach.hpp"
#include "shader_interface.hpp"
#include "scene_file.hpp"

#include <gtest/gtest.h>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace {

std::string temp_dir() {
    char dir[] = "/tmp/srefl_io_XXXXXX";
    return mkdtemp(dir);
}

std::string contents(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

size_t entries(const std::string& dir) {
    size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(dir)) n += !e.path().empty();
    return n;
}

TEST(AtomicFile, WithoutCommitTheOldFileStaysAndNoTemporaryIsLeft) {
    const std::string dir = temp_dir(), path = dir + "/out.txt";
    srefl::write_file_atomic(path, "old");
    {
        srefl::AtomicFile f(path);
        f.write("new, half written");
    }  // an exception between the writes and the commit ends here
    EXPECT_EQ(contents(path), "old");
    EXPECT_EQ(entries(dir), 1u);
    srefl::write_file_atomic(path, "new");
    EXPECT_EQ(contents(path), "new");
    EXPECT_EQ(entries(dir), 1u);
}

// A child killed with SIGKILL after each of several amounts of a 1 MiB write: the target holds
// the old bytes every time (the new ones only through the rename, after the last write).
TEST(AtomicFile, KillNineAtAnyMomentOfTheWriteLeavesTheOldFile) {
    const std::string dir = temp_dir(), path = dir + "/map.pfm";
    srefl::write_file_atomic(path, "old");
    const std::string chunk(64 * 1024, 'x');
    for (int written : {0, 1, 7, 15, 16}) {  // of 16 chunks; 16: all written, not yet committed
        const pid_t pid = fork();
        ASSERT_GE(pid, 0);
        if (pid == 0) {
            srefl::AtomicFile f(path);
            for (int k = 0; k < written; ++k) f.write(chunk);
            raise(SIGKILL);
        }
        int status = 0;
        waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
        EXPECT_EQ(contents(path), "old") << "killed after " << written << " chunks";
    }
    // And a child that commits: the whole new file.
    const pid_t pid = fork();
    if (pid == 0) {
        srefl::AtomicFile f(path);
        for (int k = 0; k < 16; ++k) f.write(chunk);
        f.commit();
        raise(SIGKILL);
    }
    waitpid(pid, nullptr, 0);
    EXPECT_EQ(contents(path).size(), 16u * chunk.size());
}

TEST(AtomicFile, AFullDeviceIsAnErrorNamingThePath) {
    try {
        srefl::AtomicFile f("/dev/full");
        f.write("x");
        f.commit();
        FAIL() << "a write to /dev/full succeeded";
    } catch (const srefl::IoError& e) {
        EXPECT_EQ(std::string(e.what()), "/dev/full: cannot write: No space left on device");
    }
}

TEST(AtomicFile, TheOutputIsCheckedBeforeTheWork) {
    const std::string dir = temp_dir();
    EXPECT_THROW(srefl::check_output_path(dir + "/none/x.pfm"), srefl::IoError);
    EXPECT_THROW(srefl::check_output_path(dir), srefl::IoError);  // a folder
    EXPECT_NO_THROW(srefl::check_output_path(dir + "/x.pfm"));
    EXPECT_EQ(entries(dir), 0u);  // the probe leaves nothing
}

TEST(Printable, EscapesControlsNulEscapesAndBadUtf8KeepsUtf8) {
    using namespace std::string_literals;
    EXPECT_EQ(srefl::printable("a\nb\0c\x1b[2J\r\t"s), "a\\nb\\0c\\x1B[2J\\r\\t");
    EXPECT_EQ(srefl::printable("\xff\xfe \xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80"), "\\xFF\\xFE \xc3\xa9 \xe2\x82\xac \xf0\x9f\x98\x80");
    EXPECT_EQ(srefl::printable("\xc2\x85 \xed\xa0\x80 \xc0\xaf"), "\\xC2\\x85 \\xED\\xA0\\x80 \\xC0\\xAF");  // C1, surrogate, overlong
    const std::string once = srefl::printable("k\n\x1b\xff"s);
    EXPECT_EQ(srefl::printable(once), once);
}

TEST(Pfm, TheHeaderIsCheckedAgainstTheBytesThereAre) {
    const std::string pixels(16, '\0');
    EXPECT_EQ(srefl::decode_pfm("Pf\n2 2\n-1.0\n" + pixels, "m").width, 2);
    EXPECT_THROW(srefl::decode_pfm("Pf\n65536 65536\n-1\n", "m"), srefl::IoError);   // 16 GiB asked
    EXPECT_THROW(srefl::decode_pfm("Pf\n16384 16384\n-1\n" + pixels, "m"), srefl::IoError);
    EXPECT_THROW(srefl::decode_pfm("Pf\n2 2\n-1.0\n" + pixels + "x", "m"), srefl::IoError);
    EXPECT_THROW(srefl::decode_pfm("Pf\n2 2\n1.0\n" + pixels, "m"), srefl::IoError);  // big endian
    EXPECT_THROW(srefl::decode_pfm("Pf\n-2 2\n-1.0\n" + pixels, "m"), srefl::IoError);
    EXPECT_THROW(srefl::decode_pfm(std::string(4096, '\0'), "m"), srefl::IoError);
    const std::string dir = temp_dir();
    std::ofstream(dir + "/liar.pfm") << "Pf\n16384 16384\n-1.0\n" << std::string(40, '\0');
    try {
        srefl::read_pfm(dir + "/liar.pfm");
        FAIL();
    } catch (const srefl::IoError& e) {
        EXPECT_NE(std::string(e.what()).find("the file has 60"), std::string::npos) << e.what();
    }
}

std::string scene_error(const std::string& json) {
    try {
        srefl::parse_scene(json);
    } catch (const srefl::SceneError& e) {
        return e.what();
    }
    return "";
}

TEST(SceneParser, OverflowingNumbersAreNamedInLinearTimeAndKeysAreNotTouched) {
    const std::string head = R"({"light": {"position": [0, 1, 0]}, "objects": [], )";
    EXPECT_EQ(scene_error(head + R"("k1e999": 1})"), "k1e999: unknown key");
    EXPECT_EQ(scene_error(head + R"("s": "1e999 and 2e999"})"), "s: unknown key");
    std::string distinct = head + R"("d": [)";
    for (int k = 1; k <= 200; ++k) distinct += (k > 1 ? ", " : "") + std::to_string(k) + "e999";
    EXPECT_EQ(scene_error(distinct + "]}"), "d: unknown key");  // past the old cap of 64
    EXPECT_EQ(scene_error(R"({"light": {"position": [0, -1e999, 0]}, "objects": []})"), "light.position[1]: must be finite");
    EXPECT_EQ(scene_error(R"({"light": {"position": [0, 1e999x, 0]}, "objects": []})").rfind("not valid JSON", 0), 0u);
    // Many copies, each replaced (the time of 1e6 copies, linear against quadratic, is
    // tests/cli/bad_input.sh's row).
    std::string many = head + R"("m": [)";
    for (int k = 0; k < 20000; ++k) many += k ? ", 1e999" : "1e999";
    EXPECT_EQ(scene_error(many + "]}"), "m: unknown key");
}

TEST(SceneParser, RangesAndCountsAreRefusedAtLoadNamingTheField) {
    EXPECT_EQ(scene_error(R"({"light": {"position": [0, 1, 0], "intensity": 1e308}, "objects": []})"),
              "light.intensity: must be in [0, 1e+12], is 1e+308");
    EXPECT_EQ(scene_error(R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "sphere", "center": [0, 1e308, 0], "radius": 1}]})"),
              "objects[0].center[1]: must be in [-1e+07, 1e+07], is 1e+308");
    std::string lights = R"({"lights": [)";
    for (size_t k = 0; k <= srefl::kMaxLights; ++k) lights += (k ? ", " : "") + std::string(R"({"position": [0, 1, 0]})");
    EXPECT_EQ(scene_error(lights + R"(], "objects": []})"), "lights: at most 1024 lights, has 1025");
    EXPECT_EQ(scene_error(R"({"light": {"position": [0, 1, 0]}, "objects": [], "k\n\u001b": 1})"), "k\\n\\x1B: unknown key");
    // A normal of any finite length is a direction.
    EXPECT_EQ(scene_error(R"({"light": {"position": [0, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 1, "normal": [0, -1e300, 1e300]}]})"), "");
}

// The light 2^-52 under a disc at y = 2: it reflects (h = 2^-52 > 0), and the --cpu map follows
// the same decision (lit), where forming L'.y = 2d - yl first rounded it to d and said it did not.
TEST(Reach, ALightOneUlpUnderTheDiscReflectsOnEveryPath) {
    const srefl::Light light{{0.0, 2.0 - std::ldexp(1.0, -52), 0.0}, 1.0};
    srefl::Object disc;
    disc.type = srefl::ObjectType::circle, disc.center = {0.0, 2.0, 0.0}, disc.radius = 0.5;
    disc.reflectance = 1.0, disc.normal = {0.0, -1.0, 0.0};
    EXPECT_TRUE(srefl::ref::reflection_reach(light, disc).reflects);
    const srefl::Light at{{0.0, 2.0, 0.0}, 1.0};
    EXPECT_FALSE(srefl::ref::reflection_reach(at, disc).reflects);
    srefl::Scene scene;
    scene.lights = {at};
    scene.objects = {disc};
    EXPECT_EQ(srefl::ref::floor_irradiance(scene, srefl::Method::exact, {0.3, 0.0, 0.1}), 0.0);
    scene.lights = {light};
    EXPECT_GT(srefl::ref::floor_irradiance(scene, srefl::Method::exact, {0.3, 0.0, 0.1}), 0.0);
}

}  // namespace
