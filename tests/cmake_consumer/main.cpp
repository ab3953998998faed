// Uses srefl's host library and finds its GLSL: the scene parser, the reference's closed form,
// a library file on disk. Exit 0 when all three answer as docs/physics.md says.
#include <srefl/reference/circle.hpp>
#include <srefl/scene_file.hpp>

#include <cstdio>
#include <fstream>

int main() {
    const srefl::Scene scene = srefl::parse_scene(
        R"({"light": {"position": [0.5, 1, 0]}, "objects": [{"type": "circle", "center": [0, 2, 0], "radius": 0.5}]})");
    // h = d - yl = 1: xs = -d xl/h = -1, r1 = r (2d - yl)/h = 1.5 (docs/physics.md, "Circle").
    const auto patch = srefl::ref::circle_patch_paper(scene.lights[0].position, scene.objects[0].center, 0.5);
    std::ifstream glsl(SREFL_GLSL_DIR "/lib/circle_irradiance_exact.glsl");
    std::printf("patch (%g, %g) r %g; GLSL at %s: %s\n", patch.x, patch.y, patch.z, SREFL_GLSL_DIR,
                glsl ? "found" : "MISSING");
    return patch.x == -1.0 && patch.y == 0.0 && patch.z == 1.5 && glsl ? 0 : 1;
}
