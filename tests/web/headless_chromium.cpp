#include "headless_chromium.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace srefl::test {

const char* const kHeadlessFlags =
    "--headless=new --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --no-first-run "
    "--disable-extensions --disable-background-networking --disable-component-update --disable-sync "
    "--mute-audio --hide-scrollbars";

namespace {

std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

}  // namespace

std::optional<std::string> find_chromium() {
    if (const char* env = std::getenv("SREFL_CHROMIUM"))
        return ::access(env, X_OK) == 0 ? std::optional<std::string>(env) : std::nullopt;
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':'))
        for (const char* name : {"chromium", "chromium-browser"}) {
            const std::filesystem::path p = std::filesystem::path(dir) / name;
            if (::access(p.c_str(), X_OK) == 0) return p.string();
        }
    return std::nullopt;
}

std::string dump_dom(const std::string& chromium, const std::string& url, int timeout_s, const std::string& extra_flags) {
    // A profile of its own: no state from a user's browser, none left behind.
    char profile[] = "/tmp/srefl-chromium-XXXXXX";
    if (!::mkdtemp(profile)) throw std::runtime_error("cannot make a Chromium profile directory");
    const std::string command = "timeout " + std::to_string(timeout_s) + " " + quoted(chromium) + " " + kHeadlessFlags + " " +
                                extra_flags + " --user-data-dir=" + profile + " --dump-dom " + quoted(url) + " 2>/dev/null";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
    if (!pipe) throw std::runtime_error("cannot run " + chromium);
    std::string out;
    char buffer[65536];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0) out.append(buffer, n);
    const int status = ::pclose(pipe.release());
    std::filesystem::remove_all(profile);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error(chromium + " --dump-dom " + url + " failed (status " +
                                 std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                                 (WIFEXITED(status) && WEXITSTATUS(status) == 124 ? ", timed out" : "") + ")");
    return out;
}

}  // namespace srefl::test
