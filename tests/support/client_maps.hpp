// The floor maps every client test (WebGL 2 in tests/web, Vulkan in tests/vk) draws and what it
// needs for each: the composed shader as `srefl shader SCENE --target T [--vertex]` prints it, the
// uniform blocks' bytes from the one packing function (draw/pack_blocks.hpp, what the OpenGL host
// uploads), and the double-precision reference map at the same sub-sample points
// (ref::floor_map). The paper's four scenes, a tilted disc and a sphere beside the light, both methods.
#pragma once
#include "draw/pack_blocks.hpp"
#include "floor_grid.hpp"
#include "compose/shader_compose.hpp"
#include "method.hpp"

#include <string>
#include <vector>

namespace srefl::test {

struct ClientMap {
    std::string name;      // scene and method
    FloorGrid grid;
    std::string fragment;  // srefl shader SCENE --target T --method M
    std::string vertex;    // srefl shader SCENE --target T --vertex
    std::vector<PackedBlock> blocks;  // pack_floor_blocks, then pack_grid_block
    Image reference;       // ref::floor_map
};

// rel-L1 bound of issue 14. Both sides evaluate E at the same points (floor_map.hpp); they differ
// by float32 rounding (~1e-7 relative a point, glsl/lib's error statements) and where rounding
// moves a lattice point across an edge, which moves one of ~1000 sub-samples of an edge pixel.
// The OpenGL host measures <= 1.4e-6 on llvmpipe at 256^2 (tests/gl/test_floor_pixels.cpp).
constexpr double kClientMaxRelL1 = 1e-5;

// srefl: the built tool (build/srefl); source: the repository root. Throws on a failed command.
std::vector<ClientMap> client_maps(const std::string& srefl, const std::string& source, Target target);

// The map's red channel from RGBA texels, row y = 0 first (row j = y of the map).
Image red_channel(const std::vector<float>& rgba, int width, int height);

}  // namespace srefl::test
