// `srefl view`: the interactive window (contract; issue 7). Keys: host/viewer/viewer_state.hpp.
// --keys replays keys one per frame; --screenshot OUT.png saves frame --frames N (default: one
// after the last key) and exits, printing the state line; --frames alone runs N frames and exits;
// --sphere-table N reads the exact spheres from N x N tables (host/gl/sphere_tables.hpp).
#include "cli.hpp"
#include "colour/channel_scenes.hpp"
#include "viewer/viewer_state.hpp"
#include "scene_file.hpp"

#include <cstdio>
#ifdef SREFL_HAS_WINDOW
#include "window/viewer.hpp"
#endif

namespace srefl::cli {

bool ends_with(const std::string& s, const std::string& suffix);  // floor_command.cpp

int view_command(Args args) {
#ifdef SREFL_HAS_WINDOW
    ViewerOptions options;
    if (auto s = args.integers("--size", 2, 1, 8192)) options.width = (*s)[0], options.height = (*s)[1];
    options.method = method_arg(args);
    if (auto keys = args.value("--keys")) {
        for (char c : *keys) {
            if (c == ' ') continue;
            if (!ViewerState::is_key(c))
                throw UsageError(std::string("--keys: '") + c + "' is not a key (K L O Y X C A S D V B N M G H 1 2 3 R E)");
            options.keys.push_back(c);
        }
    }
    if (auto shot = args.value("--screenshot")) {
        if (!ends_with(*shot, ".png")) throw UsageError("--screenshot: the file must end in .png");
        options.screenshot = output_arg("--screenshot", *shot);
    }
    if (auto n = args.integer("--frames", 1, 1'000'000)) {
        if (*n < (long long)options.keys.size())
            throw UsageError("--frames: " + std::to_string(*n) + " is fewer than the " +
                             std::to_string(options.keys.size()) + " --keys (one key a frame)");
        options.frames = int(*n);
    }
    if (auto n = args.integer("--sphere-table", 16, 4096)) options.sphere_table = int(*n);
    const std::string path = args.positional("SCENE.json");
    const Scene scene = load_scene_arg(path);
    args.expect_empty();
    refuse_cones_beyond_gpu_in_view(path, scene);
    // Key 2 switches to the exact method at any frame: its limits, whatever the --method. The
    // window's context comes later: its pair blocks are the pass's to check.
    check_gpu_limits(path, scene, Method::exact, false);
    note_paper_ignores_roughness(scene, options.method);
    if (has_rough_objects(scene))
        std::fputs("srefl: view: note: the camera view draws rough mirrors and their light as perfect mirrors in "
                   "this build (floor and probe take roughness)\n", stderr);
    if (scene.colour) {
        // The window draws one grey pass a frame: a colour scene's green channel (render writes
        // the three channels).
        std::fputs("srefl view: note: a colour scene is shown in its green channel (srefl render draws all three)\n", stderr);
        return run_viewer(channel_scene(scene, 1), options);
    }
    return run_viewer(scene, options);
#else
    (void)args;
    throw std::runtime_error("view: this build has no window support (GLFW was not found at configure time)");
#endif
}

}  // namespace srefl::cli
