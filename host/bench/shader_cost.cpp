#include "bench/shader_cost.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace srefl::bench {
namespace fs = std::filesystem;
namespace {

bool on_path(const std::string& tool) {
    const char* path = std::getenv("PATH");
    std::istringstream dirs(path ? path : "");
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
        std::error_code ec;
        const fs::path p = fs::path(dir.empty() ? "." : dir) / tool;
        if (fs::is_regular_file(p, ec) && (fs::status(p, ec).permissions() & fs::perms::owner_exec) != fs::perms::none)
            return true;
    }
    return false;
}

// A fresh folder under the system's temporary one, removed with its files on scope exit.
struct TempFolder {
    fs::path path;
    TempFolder() {
        std::string pattern = (fs::temp_directory_path() / "srefl_spirv_XXXXXX").string();
        if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary folder");
        path = pattern;
    }
    ~TempFolder() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    TempFolder(const TempFolder&) = delete;
    TempFolder& operator=(const TempFolder&) = delete;
};

std::string read_text(const fs::path& p) {
    std::ifstream in(p);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Runs `command` (paths inside the temporary folder only, quoted) with its output into log;
// throws with the log's first lines unless it exits 0.
void run(const std::string& tool, const std::string& arguments, const fs::path& log) {
    const std::string command = tool + " " + arguments + " > '" + log.string() + "' 2>&1";
    const int status = std::system(command.c_str());
    if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::string text = read_text(log);
        if (text.size() > 600) text.resize(600);
        throw std::runtime_error(tool + " failed (exit " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                                 "): " + text);
    }
}

std::vector<std::uint32_t> read_words(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.empty() || bytes.size() % 4 != 0)
        throw std::runtime_error(p.filename().string() + ": not a SPIR-V binary (" + std::to_string(bytes.size()) +
                                 " bytes)");
    std::vector<std::uint32_t> words(bytes.size() / 4);
    for (std::size_t i = 0; i < words.size(); ++i)
        for (int b = 0; b < 4; ++b) words[i] |= std::uint32_t(static_cast<unsigned char>(bytes[4 * i + b])) << (8 * b);
    return words;
}

void write_words(const fs::path& p, const std::vector<std::uint32_t>& words) {
    std::ofstream out(p, std::ios::binary);
    for (std::uint32_t w : words)
        for (int b = 0; b < 4; ++b) out.put(char((w >> (8 * b)) & 0xff));
    if (!out) throw std::runtime_error(p.string() + ": cannot write");
}

}  // namespace

std::string spirv_tools_missing() {
    std::string missing;
    for (const char* tool : {"glslangValidator", "spirv-opt"})
        if (!on_path(tool)) missing += std::string(missing.empty() ? "" : " and ") + tool;
    return missing.empty() ? "" : missing + " not found on PATH (Debian: glslang-tools, spirv-tools)";
}

std::vector<std::uint32_t> optimized_spirv(const std::string& glsl, const std::string& stage, Loops loops) {
    if (const std::string missing = spirv_tools_missing(); !missing.empty()) throw std::runtime_error(missing);
    if (stage != "frag" && stage != "vert" && stage != "comp") throw std::invalid_argument("stage " + stage);
    TempFolder dir;
    const fs::path source = dir.path / ("shader." + stage), raw = dir.path / "raw.spv",
                   marked = dir.path / "marked.spv", optimized = dir.path / "optimized.spv",
                   log = dir.path / "log.txt";
    {
        std::ofstream out(source);
        out << glsl;
        if (!out) throw std::runtime_error(source.string() + ": cannot write");
    }
    run("glslangValidator", "-V -S " + stage + " -o '" + raw.string() + "' '" + source.string() + "'", log);
    std::vector<std::uint32_t> words = read_words(raw);
    if (loops == Loops::unrolled) mark_loops_unroll(words);
    write_words(marked, words);
    run("spirv-opt", "-O '" + marked.string() + "' -o '" + optimized.string() + "'", log);
    return read_words(optimized);
}

SpirvCost shader_cost(const std::string& glsl, const std::string& stage, Loops loops) {
    return count_spirv(optimized_spirv(glsl, stage, loops));
}

}  // namespace srefl::bench
