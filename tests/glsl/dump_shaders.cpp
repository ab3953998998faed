// Writes every composed shader of host/gl/shader_catalog for every target into a folder, one
// file each (NAME.TARGET.STAGE), for tests/glsl/validate.sh to run through glslang.
#include "gl/shader_catalog.hpp"

#include <cstdio>
#include <fstream>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: dump_shaders DIR\n");
        return 2;
    }
    int count = 0;
    for (srefl::Target t : {srefl::Target::gl330, srefl::Target::es300, srefl::Target::vk450})
        for (const srefl::CatalogShader& s : srefl::shader_catalog(t)) {
            std::ofstream(std::string(argv[1]) + "/" + s.name + "." + srefl::to_string(t) + "." + s.stage) << s.source;
            ++count;
        }
    std::printf("%d shaders\n", count);
    return count > 0 ? 0 : 1;
}
