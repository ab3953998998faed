// Writes every composed shader of host/compose/shader_catalog for every target into a folder, one
// file each (NAME.TARGET.STAGE), for tests/glsl/validate.sh to run through glslang:
//   dump_shaders DIR           the catalog (floor, view, library for gl330, es300, vk450;
//                              compute for gl430, vk450)
//   dump_shaders --broken DIR  one shader broken on purpose at a known line of a library file;
//                              prints that "glsl/FILE:LINE"
//   dump_shaders --name-lines  stdin (a glslang log) to stdout with "K:N" named "glsl/FILE:N"
#include "compose/glsl_sources.hpp"
#include "compose/shader_catalog.hpp"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

int main(int argc, char** argv) {
    if (argc == 2 && std::strcmp(argv[1], "--name-lines") == 0) {
        std::string log((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
        std::cout << srefl::name_glsl_lines(log);
        return 0;
    }
    if (argc == 3 && std::strcmp(argv[1], "--broken") == 0) {
        // inversesqrt is on a line of lib/point_irradiance_at.glsl alone: defined away, that line fails.
        const std::string file = "lib/point_irradiance_at.glsl";
        std::istringstream lines(srefl::glsl_sources().at(file));
        std::string line;
        int n = 0, at = 0;
        while (std::getline(lines, line) && at == 0)
            if (++n, line.find("inversesqrt(") != std::string::npos && line.find("//") > line.find("inversesqrt(")) at = n;
        std::ofstream(std::string(argv[2]) + "/broken.gl330.frag")
            << srefl::compose_shader("#define inversesqrt )\n", file, srefl::Target::gl330)
            << "out vec4 srefl_check;\nvoid main() { srefl_check = vec4(0.0); }\n";
        std::printf("glsl/%s:%d\n", file.c_str(), at);
        return at > 0 ? 0 : 1;
    }
    if (argc != 2) {
        std::fprintf(stderr, "usage: dump_shaders DIR | --broken DIR | --name-lines\n");
        return 2;
    }
    int count = 0;
    auto write = [&](const srefl::CatalogShader& s, const char* target) {
        std::ofstream(std::string(argv[1]) + "/" + s.name + "." + target + "." + s.stage) << s.source;
        ++count;
    };
    for (srefl::Target t : {srefl::Target::gl330, srefl::Target::es300, srefl::Target::vk450})
        for (const srefl::CatalogShader& s : srefl::shader_catalog(t)) write(s, srefl::to_string(t));
    for (srefl::ComputeTarget t : {srefl::ComputeTarget::gl430, srefl::ComputeTarget::vk450})
        for (const srefl::CatalogShader& s : srefl::compute_shader_catalog(t)) write(s, srefl::to_string(t));
    std::printf("%d shaders\n", count);
    return count > 0 ? 0 : 1;
}
