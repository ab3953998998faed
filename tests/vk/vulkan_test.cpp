// Vulkan, proven by pixels (issue 14): the offscreen client host/vk/offscreen_renderer on the
// first Vulkan device (lavapipe here), shaders compiled to SPIR-V by glslangValidator -V.
//   interface: a shader of the test's own with two blocks at bindings 0 and 3 and the project's
//              full-screen vertex shader (vk450): every texel holds exactly its gl_FragCoord and
//              the blocks' values (bindings, std140 offsets, readback order);
//   maps:      `srefl shader SCENE --target vk450` (and its --vertex) as printed, compiled to
//              SPIR-V, its blocks filled with pack_floor_blocks' bytes (what the OpenGL host
//              uploads), against ref::floor_map at the same sub-sample points (tests/support/client_maps.hpp).
// Exit 0 pass, 1 fail, 77 skip (no Vulkan device or no glslang; a failure under SREFL_REQUIRE_GL=1).
// Usage: srefl_vulkan_test SREFL SOURCE_DIR
#include "../support/client_maps.hpp"
#include "../support/client_skip.hpp"
#include "vk/glslang_spirv.hpp"
#include "compose/shader_compose.hpp"
#include "reference/map_error.hpp"
#include "vk/offscreen_renderer.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

std::vector<unsigned char> bytes_of(const std::vector<float>& v) {
    std::vector<unsigned char> out(v.size() * sizeof(float));
    std::memcpy(out.data(), v.data(), out.size());
    return out;
}

// Exact values: gl_FragCoord is the pixel center (i + 0.5, j + 0.5) and the blocks' floats pass
// through unchanged, so every texel must be equal, not close.
bool interface_case(srefl::vk::OffscreenRenderer& vk, const std::vector<uint32_t>& vertex) {
    const std::string fragment =
        "#version 450\n"
        "layout(std140, binding = 0) uniform First { vec4 first; };\n"
        "layout(std140, binding = 3) uniform Second { vec4 second[2]; };\n"
        "layout(location = 0) out vec4 color;\n"
        "void main() { color = vec4(gl_FragCoord.xy, first.x + second[1].y, first.w * second[0].z); }\n";
    const std::vector<float> first{1.25f, 0.0f, 0.0f, 3.0f}, second{0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 100.0f, 0.0f, 0.0f};
    const int w = 7, h = 5;
    const std::vector<float> t = vk.draw(vertex, srefl::vk::compile_spirv(fragment, "frag"),
                                         {{0, bytes_of(first)}, {3, bytes_of(second)}}, w, h);
    int wrong = 0;
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const float* p = &t[4 * (size_t(j) * w + i)];
            if (p[0] != i + 0.5f || p[1] != j + 0.5f || p[2] != 101.25f || p[3] != 1.5f) {
                if (wrong++ < 3)
                    std::printf("  texel (%d, %d): (%g, %g, %g, %g), want (%g, %g, 101.25, 1.5)\n", i, j, p[0], p[1],
                                p[2], p[3], i + 0.5, j + 0.5);
            }
        }
    std::printf("%s interface               %d of %d texels wrong\n", wrong ? "FAIL" : "ok  ", wrong, w * h);
    return wrong == 0;
}

bool map_case(srefl::vk::OffscreenRenderer& vk, const srefl::test::ClientMap& m) {
    std::vector<srefl::vk::UniformBytes> blocks;
    for (const srefl::PackedBlock& b : m.blocks) blocks.push_back({b.binding, b.bytes});
    const std::vector<float> texels =
        vk.draw(srefl::vk::compile_spirv(m.vertex, "vert"), srefl::vk::compile_spirv(m.fragment, "frag"), blocks,
                m.grid.width, m.grid.height);
    const srefl::Image map = srefl::test::red_channel(texels, m.grid.width, m.grid.height);
    const srefl::MapError e = srefl::compare_maps(map, m.reference);
    double sum = 0.0;
    for (float v : m.reference.pixels) sum += v;
    const bool ok = e.finite && sum > 0.0 && e.rel_l1 <= srefl::test::kClientMaxRelL1;
    std::printf("%s %-28s rel-L1 %.2e  max %.2e  IoU %.5f%s\n", ok ? "ok  " : "FAIL", m.name.c_str(), e.rel_l1,
                e.rel_max, e.iou, !e.finite ? "  (not finite)" : sum > 0.0 ? "" : "  (nothing lit)");
    return ok;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 3) {
        std::fprintf(stderr, "usage: srefl_vulkan_test SREFL SOURCE_DIR\n");
        return 2;
    }
    std::setvbuf(stdout, nullptr, _IOLBF, 0);  // each line as it comes: ctest shows what ran before a crash
    try {
        srefl::vk::OffscreenRenderer vk;
        std::printf("Vulkan device: %s\n", vk.device_name().c_str());
        const std::vector<uint32_t> vertex = srefl::vk::compile_spirv(
            srefl::compose_floor_shader({}, srefl::FloorStage::fullscreen_vertex, srefl::Target::vk450), "vert");
        bool ok = interface_case(vk, vertex);
        for (const srefl::test::ClientMap& m : srefl::test::client_maps(argv[1], argv[2], srefl::Target::vk450))
            ok = map_case(vk, m) && ok;
        return ok ? 0 : 1;
    } catch (const srefl::vk::NoVulkanDevice& e) {
        return srefl::test::cannot_start(e.what());
    } catch (const srefl::vk::NoGlslang& e) {
        return srefl::test::cannot_start(e.what());
    } catch (const std::exception& e) {
        std::printf("FAIL: %s\n", e.what());
        return 1;
    }
}
