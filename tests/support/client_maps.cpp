#include "client_maps.hpp"

#include "draw/draw_list.hpp"
#include "gl/map_pass.hpp"
#include "reference/floor_map.hpp"
#include "scene_file.hpp"

#include <cstdio>
#include <memory>
#include <stdexcept>

namespace srefl::test {
namespace {

struct MapScene {
    const char* name;
    const char* scene;  // under the source root
    FloorGrid grid;
};

// 64 x 64: small enough for SwiftShader and lavapipe on two shared cores (the sub-sampled exact
// sphere costs 25 evaluations a pixel, 1024 at an edge), large enough that a disc patch's edge
// crosses ~75 pixels (r1 = 1.5 at 1/8 a pixel), each refined by the 32 x 32 grid.
const MapScene kScenes[] = {
    {"fig3_circle_below", "scenes/paper_fig3_circle_below.json", {-4, -4, 4, 4, 64, 64}},
    {"fig3_circle_offset", "scenes/paper_fig3_circle_offset.json", {-4, -4, 4, 4, 64, 64}},
    {"fig4_sphere_below", "scenes/paper_fig4_sphere_below.json", {-4, -4, 4, 4, 64, 64}},
    {"fig4_sphere_offset", "scenes/paper_fig4_sphere_offset.json", {-4, -4, 4, 4, 64, 64}},
    {"circle_tilted", "tests/scenes/circle/tilted.json", {-3, -3, 3, 3, 64, 64}},
    {"sphere_beside_light", "tests/scenes/sphere/outside_xl.json", {-6, -4, 2, 4, 64, 64}},  // the sphere beside the light
};

std::string run(const std::string& command) {
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(::popen(command.c_str(), "r"), ::pclose);
    if (!pipe) throw std::runtime_error("cannot run " + command);
    std::string out;
    char buffer[65536];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe.get())) > 0) out.append(buffer, n);
    if (::pclose(pipe.release()) != 0) throw std::runtime_error(command + " failed");
    return out;
}

}  // namespace

std::vector<ClientMap> client_maps(const std::string& srefl, const std::string& source, Target target) {
    std::vector<ClientMap> out;
    for (const MapScene& s : kScenes) {
        const std::string path = source + "/" + s.scene;
        const Scene scene = load_scene(path);
        for (Method method : {Method::exact, Method::paper}) {
            ClientMap m;
            m.name = std::string(s.name) + " " + to_string(method);
            m.grid = s.grid;
            const FloorGrid& g = s.grid;
            char grid_args[160];
            std::snprintf(grid_args, sizeof grid_args, " --extent %.17g %.17g %.17g %.17g --size %d %d", g.x0, g.z0, g.x1,
                          g.z1, g.width, g.height);
            const std::string shader = srefl + " shader " + path + " --target " + to_string(target) + grid_args;
            m.fragment = run(shader + " --method " + to_string(method));
            m.vertex = run(shader + " --vertex");
            // The draw list `srefl shader` and `srefl floor` compose for (map_draw_list), so the
            // blocks' sizes match its arrays; positions relative to the grid's center, as the map pass's.
            const DrawList drawn = map_draw_list(scene, method, s.grid);
            const glm::dvec3 origin{(s.grid.x0 + s.grid.x1) / 2, 0.0, (s.grid.z0 + s.grid.z1) / 2};
            m.blocks = pack_floor_blocks(drawn, origin);
            m.blocks.push_back(pack_grid_block(s.grid, origin));
            m.reference = ref::floor_map(scene, method, s.grid);
            out.push_back(std::move(m));
        }
    }
    return out;
}

Image red_channel(const std::vector<float>& rgba, int width, int height) {
    if (rgba.size() != size_t(width) * height * 4) throw std::runtime_error("texel count is not the map's");
    Image map(width, height);
    for (size_t k = 0; k < map.pixels.size(); ++k) map.pixels[k] = rgba[4 * k];
    return map;
}

}  // namespace srefl::test
