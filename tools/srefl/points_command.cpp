// `srefl points`: the characteristic points of every object's reflection, as JSON (contract).
#include "cli.hpp"
#include "points.hpp"
#include "scene_file.hpp"

#include <iostream>

namespace srefl::cli {

int points_command(Args args) {
    const Scene scene = load_scene_arg(args.positional("SCENE.json"));
    args.expect_empty();
    std::cout << points_json(scene).dump(2) << "\n";
    return 0;
}

}  // namespace srefl::cli
