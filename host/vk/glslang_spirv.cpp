#include "vk/glslang_spirv.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <sys/wait.h>

namespace srefl::vk {

std::vector<uint32_t> compile_spirv(const std::string& glsl, const char* stage) {
    namespace fs = std::filesystem;
    char dir[] = "/tmp/srefl-spirv-XXXXXX";
    if (!::mkdtemp(dir)) throw std::runtime_error("cannot make a temporary directory");
    struct Remove {
        const char* d;
        ~Remove() { std::error_code e; fs::remove_all(d, e); }
    } remove{dir};
    const fs::path src = fs::path(dir) / (std::string("shader.") + stage), spv = fs::path(dir) / "shader.spv";
    std::ofstream(src) << glsl;
    const std::string command = "glslangValidator -V -o " + spv.string() + " " + src.string() + " 2>&1";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
    if (!pipe) throw std::runtime_error("cannot run glslangValidator");
    std::string messages;
    char buffer[4096];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0) messages.append(buffer, n);
    const int status = ::pclose(pipe.release());
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127) throw NoGlslang("no glslangValidator (install glslang-tools)");
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
        throw std::runtime_error(std::string("glslangValidator -V rejects the ") + stage + " shader: " + messages);
    std::ifstream in(spv, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (bytes.empty() || bytes.size() % 4) throw std::runtime_error("glslangValidator wrote no SPIR-V");
    std::vector<uint32_t> words(bytes.size() / 4);
    std::memcpy(words.data(), bytes.data(), bytes.size());
    return words;
}

}  // namespace srefl::vk
