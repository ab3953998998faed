// `srefl probe`: the reflected irradiance at receivers on any surface (contract: "Light on any
// surface"; docs/usage.md, "probe").
#include "cli.hpp"
#include "colour/channel_scenes.hpp"
#include "gl/egl_context.hpp"
#include "gl/probe_pass.hpp"
#include "io/receiver_file.hpp"
#include "reference/floor_map.hpp"
#include "scene_file.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace srefl::cli {

int probe_command(Args args) {
    const auto points = args.value("--points");
    if (!points) throw UsageError("needs --points FILE");
    const Method method = method_arg(args);
    if (method == Method::splat) throw UsageError("--method: paper or exact (splat has no per-point form)");
    const bool cpu_flag = args.flag("--cpu");
    const std::string scene_path = args.positional("SCENE.json");
    const Scene scene = load_scene_arg(scene_path);
    args.expect_empty();
    note_paper_ignores_roughness(scene, method);
    const bool cpu = cpu_flag || cones_take_reference(scene, "probe", nullptr);
    std::vector<Receiver> receivers;
    try {
        receivers = read_receivers(*points);
    } catch (const ReceiverFileError& e) {
        throw SceneFileError(e.what());  // "srefl: FILE: line K: ...", exit 2
    }

    const bool rough_on_cpu = !cpu && method == Method::exact && has_rough_objects(scene);
    if (rough_on_cpu)
        std::fputs("srefl: note: rough mirrors are evaluated by the double-precision reference (as --cpu) in this "
                   "build\n", stderr);
    // A colour scene is three grey ones (colour/channel_scenes.hpp): a column per channel.
    const std::vector<Scene> channels = channel_scenes(scene);
    std::vector<std::vector<double>> E(channels.size(), std::vector<double>(receivers.size()));
    if (cpu || rough_on_cpu) {
        for (size_t c = 0; c < channels.size(); ++c)
            for (std::size_t i = 0; i < receivers.size(); ++i)
                E[c][i] = ref::receiver_irradiance(channels[c], method, receivers[i].point, receivers[i].normal);
    } else if (!receivers.empty()) {
        auto context = EglContext::create();
        check_gpu_limits(scene_path, scene, method);
        for (size_t c = 0; c < channels.size(); ++c) {
            const std::vector<float> e = ProbePass(channels[c], method, receivers).render();
            for (std::size_t i = 0; i < e.size(); ++i) E[c][i] = e[i];
        }
    }
    std::string out;
    char line[80];
    for (std::size_t i = 0; i < receivers.size(); ++i) {
        for (const auto& column : E)
            if (!std::isfinite(column[i])) throw std::runtime_error("internal error: a receiver's E is not finite");
        if (E.size() == 3) std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", E[0][i], E[1][i], E[2][i]);
        else std::snprintf(line, sizeof line, "%.9g\n", E[0][i]);
        out += line;
    }
    if (std::fwrite(out.data(), 1, out.size(), stdout) != out.size() || std::fflush(stdout) != 0)
        throw std::runtime_error("cannot write to stdout");
    return 0;
}

}  // namespace srefl::cli
