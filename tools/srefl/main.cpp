// srefl: the reflection a mirror object throws onto the floor from a light below it.
// Exit codes (contract): 0 success, 2 bad input or usage, 3 no OpenGL context; 1 anything else.
#include "cli.hpp"
#include "gl/egl_context.hpp"
#include "gl/loop_budget.hpp"
#include "io/atomic_file.hpp"
#include "io/printable.hpp"

#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <unistd.h>

namespace {

const char* kUsage =
    "usage: srefl <command> ...\n"
    "  floor  SCENE.json -o OUT.pfm|OUT.png --extent X0 Z0 X1 Z1 --size W H [--method paper|exact|splat]\n"
    "         [--samples N] [--cpu]\n"
    "  render SCENE.json -o OUT.png|OUT.pfm [--size W H] [--method ...] [--samples N] [--rays K] [--cpu]\n"
    "  points SCENE.json\n"
    "  probe  SCENE.json --points FILE [--method paper|exact] [--cpu]   (E at receivers x y z nx ny nz)\n"
    "  shader SCENE.json [--target gl330|es300|vk450] [--method paper|exact]\n"
    "  bench  [--out DIR] [--quick] [--size W H]\n"
    "  view   SCENE.json [--keys KEYS] [--screenshot OUT.png --frames N]\n"
    "  stability [--out docs/stability.md] [--catalog DIR] [--cpu] [--only CASE]\n"
    "  compare MAP.pfm REFERENCE.pfm   (rel-L1, max relative error, IoU of the lit masks)\n"
    "Exit codes: 0 success, 2 bad input or usage, 3 no OpenGL context, 1 anything else (a failed write).\n";

// One line on stderr, whatever the message quotes from the input (issue 16).
void report(const std::string& message) { std::fprintf(stderr, "srefl: %s\n", srefl::printable(message).c_str()); }

}  // namespace

int main(int argc, char** argv) {
    using namespace srefl::cli;
    // Output to a file or pipe is held until the end (up to 1 MiB), so that a failed write is
    // seen by the final flush with its reason (errno) rather than lost in an early one.
    // (glibc ignores setvbuf's size without a buffer of the caller's; a static array outlives
    // the stdio cleanup at exit, which a destructed object would not.)
    // A file size limit (ulimit -f) would kill the process on SIGXFSZ mid-write, leaving the
    // atomic writer's temporary file; ignored, the write fails with EFBIG and the writer cleans up.
    std::signal(SIGXFSZ, SIG_IGN);
    static char stdout_buffer[1 << 20];
    if (!isatty(STDOUT_FILENO)) std::setvbuf(stdout, stdout_buffer, _IOFBF, sizeof stdout_buffer);
    const std::map<std::string, int (*)(Args)> commands = {
        {"floor", floor_command}, {"points", points_command}, {"render", render_command},
        {"shader", shader_command}, {"bench", bench_command},   {"view", view_command},
        {"stability", stability_command},
        {"compare", compare_command}, {"probe", probe_command}};
    std::string names;
    for (const auto& c : commands) names += (names.empty() ? "" : ", ") + c.first;
    if (argc >= 2 && (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))) {
        std::fputs(kUsage, stdout);
        try {
            srefl::finish_stdout();
        } catch (const std::exception& e) {
            report(e.what());
            return 1;
        }
        return 0;
    }
    if (argc < 2) {  // the contract's one line; the usage itself on --help
        report("usage: srefl COMMAND ... (commands: " + names + "; srefl --help for each one's options)");
        return 2;
    }
    auto command = commands.find(argv[1]);
    if (command == commands.end()) {
        report("unknown command \"" + std::string(argv[1]) + "\" (commands: " + names + ")");
        return 2;
    }
    try {
        const int code = command->second(Args(std::vector<std::string>(argv + 2, argv + argc)));
        srefl::finish_stdout();  // what went to stdout went out whole, or the exit says it did not
        return code;
    } catch (const UsageError& e) {
        report(std::string(argv[1]) + " " + e.what());
        return 2;
    } catch (const SceneFileError& e) {
        report(e.what());
        return 2;
    } catch (const srefl::LoopBudgetError& e) {  // a scene the driver's loop cap cannot draw: bad input here
        report((argc >= 3 ? std::string(argv[2]) + ": " : std::string()) + e.what());
        return 2;
    } catch (const srefl::ContextError& e) {
        report(e.what());
        return 3;
    } catch (const srefl::IoError& e) {
        report(e.what());
        return 1;
    } catch (const std::exception& e) {
        report(std::string("error: ") + e.what());
        return 1;
    }
}
