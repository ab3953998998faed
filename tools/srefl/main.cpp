// srefl: the reflection a mirror object throws onto the floor from a light below it.
// Exit codes (contract): 0 success, 2 bad input or usage, 3 no OpenGL context; 1 anything else.
#include "cli.hpp"
#include "gl/egl_context.hpp"

#include <cstdio>
#include <cstring>
#include <exception>
#include <map>

namespace {

const char* kUsage =
    "usage: srefl <command> ...\n"
    "  floor  SCENE.json -o OUT.pfm|OUT.png --extent X0 Z0 X1 Z1 --size W H [--method paper|exact|splat]\n"
    "         [--samples N] [--cpu]\n"
    "  render SCENE.json -o OUT.png [--size W H] [--method ...] [--samples N]\n"
    "  points SCENE.json\n"
    "  probe  SCENE.json --points FILE [--method paper|exact] [--cpu]   (E at receivers x y z nx ny nz)\n"
    "  shader SCENE.json [--target gl330|es300|vk450] [--method paper|exact]\n"
    "  bench  [--out DIR] [--quick] [--size W H]\n"
    "  view   SCENE.json [--keys KEYS] [--screenshot OUT.png --frames N]\n"
    "  stability [--out docs/stability.md] [--catalog DIR] [--cpu] [--only CASE]\n"
    "  compare MAP.pfm REFERENCE.pfm   (rel-L1, max relative error, IoU of the lit masks)\n";

}  // namespace

int main(int argc, char** argv) {
    using namespace srefl::cli;
    const std::map<std::string, int (*)(Args)> commands = {
        {"floor", floor_command}, {"points", points_command}, {"render", render_command},
        {"shader", shader_command}, {"bench", bench_command},   {"view", view_command},
        {"stability", stability_command},
        {"compare", compare_command}, {"probe", probe_command}};
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
        std::fputs(kUsage, argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    auto command = commands.find(argv[1]);
    if (command == commands.end()) {
        std::fprintf(stderr, "srefl: unknown command \"%s\" (floor, render, points, probe, shader, bench, view)\n", argv[1]);
        return 2;
    }
    try {
        return command->second(Args(std::vector<std::string>(argv + 2, argv + argc)));
    } catch (const UsageError& e) {
        std::fprintf(stderr, "srefl: %s %s\n", argv[1], e.what());
        return 2;
    } catch (const SceneFileError& e) {
        std::fprintf(stderr, "srefl: %s\n", e.what());
        return 2;
    } catch (const srefl::ContextError& e) {
        std::fprintf(stderr, "srefl: %s\n", e.what());
        return 3;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "srefl: error: %s\n", e.what());
        return 1;
    }
}
