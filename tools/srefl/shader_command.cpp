// `srefl shader`: the floor fragment shader composed for a scene, as the target needs it: the
// variant `srefl floor` compiles for the same scene, --extent and --size (the same draw list,
// map_draw_list, so the same culling). --realtime: the camera view's one-pass floor that `render`
// and `view` compile by default instead (view_floor: the same culling and variant; --size W H the
// view's, default theirs, 960 540). --trace: the camera view's rays drawn over that floor
// (view_trace: every object, the mirrors and what they show). --vertex: any of these' vertex shader.
#include "cli.hpp"
#include "gl/map_pass.hpp"
#include "compose/shader_compose.hpp"
#include "scene_file.hpp"
#include "view/prepared_view.hpp"

#include <iostream>

namespace srefl::cli {

int shader_command(Args args) {
    Target target = Target::gl330;
    if (auto t = args.value("--target")) {
        auto parsed = parse_target(*t);
        if (!parsed) throw UsageError("--target: \"" + *t + "\" is not gl330, es300 or vk450");
        target = *parsed;
    }
    auto vertex = args.flag("--vertex");
    if (args.flag("--trace")) {  // the camera view's rays (view_trace), drawn over the floor
        ViewSettings settings;
        settings.method = method_arg(args);
        const Scene scene = load_scene_arg(args.positional("SCENE.json"));
        args.expect_empty();
        const FloorVariant v = view_trace(scene, settings).variant;
        std::cout << compose_floor_shader(v, vertex ? FloorStage::fullscreen_vertex : FloorStage::view_trace_fragment, target);
        return 0;
    }
    if (args.flag("--realtime")) {
        int width = 960, height = 540;
        if (auto s = args.integers("--size", 2, 1, 8192)) width = (*s)[0], height = (*s)[1];
        ViewSettings settings;
        settings.method = method_arg(args);
        const Scene scene = load_scene_arg(args.positional("SCENE.json"));
        args.expect_empty();
        const FloorVariant v = view_floor(scene, settings, width, height).variant;
        std::cout << compose_floor_shader(v, vertex ? FloorStage::view_vertex : FloorStage::view_fragment, target);
        return 0;
    }
    const FloorGrid grid = grid_args(args);
    const Method method = method_arg(args);
    // The splat has no floor fragment shader of its own (its photons are a separate pass).
    if (method == Method::splat) throw UsageError("--method: paper or exact (splat has no floor shader)");
    const std::string path = args.positional("SCENE.json");
    const Scene scene = load_scene_arg(path);
    args.expect_empty();
    const FloorVariant v = variant_of(map_draw_list(scene, method, grid), method);
    std::cout << compose_floor_shader(v, vertex ? FloorStage::fullscreen_vertex : FloorStage::map_fragment, target);
    return 0;
}

}  // namespace srefl::cli
