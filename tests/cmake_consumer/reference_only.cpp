// Uses srefl::reference alone (no OpenGL linked, none found): the scene parser, the double
// reference's closed form and the composed shader's text, through the prefixed headers.
#include <srefl/draw/draw_list.hpp>
#include <srefl/compose/shader_compose.hpp>
#include <srefl/reference/circle.hpp>
#include <srefl/scene_file.hpp>

#include <cstdio>

int main() {
    const srefl::Scene scene = srefl::parse_scene(
        R"({"light": {"position": [0.5, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})");
    // h = d - yl = 1: xs = -d xl/h = -1, r1 = r (2d - yl)/h = 1.5 (docs/physics.md, "Circle").
    const auto patch = srefl::ref::circle_patch_paper(scene.lights[0].position, scene.objects[0].center, 0.5);
    srefl::FloorVariant variant;
    variant.circles = 1;
    variant.horizontal_circles = 1;
    const std::string shader = srefl::compose_floor_shader(variant, srefl::FloorStage::map_fragment, srefl::Target::es300);
    const bool composed = shader.rfind("#version 300 es", 0) == 0;
    std::printf("patch (%g, %g) r %g; shader %zu characters%s\n", patch.x, patch.y, patch.z, shader.size(),
                composed ? "" : " NOT COMPOSED");
    return patch.x == -1.0 && patch.y == 0.0 && patch.z == 1.5 && composed ? 0 : 1;
}
