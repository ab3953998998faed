// The camera view's host time a frame (not a test: a printout, times vary with the machine's
// load): ViewPass::draw timed alone by std::chrono, the GPU's work (glFinish, untimed) between
// frames, over N frames of each scene with everything still, the first light moving and the
// camera moving (each by +-0.01 a frame, so every frame moves). Median and mean ms a frame, under
// render's settings and under the footprint route's (no shadows, unfiltered edges).
//   srefl_view_host_bench [--frames N] [--size W H] [SCENE.json ...]   (default: scenes/*.json)
#include "gl/egl_context.hpp"
#include "gl/view_pass.hpp"
#include "scene.hpp"

#include <GL/gl.h>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

using namespace srefl;

enum class Motion { still, light, camera };

struct Times {
    double median = 0.0, mean = 0.0;
};

Times time_frames(const Scene& scene, const ViewSettings& settings, Motion motion, int frames, int width, int height) {
    ViewPass pass(width, height);
    Scene s = scene;
    std::vector<double> ms;
    constexpr int kWarmup = 2;  // the programs' compilation, llvmpipe's first draws
    for (int f = 0; f < kWarmup + frames; ++f) {
        const double step = (f % 2 == 0 ? 0.01 : -0.01);
        if (motion == Motion::light && !s.lights.empty()) s.lights[0].position.x += step;
        if (motion == Motion::camera) s.camera.position.x += step;
        const auto start = std::chrono::steady_clock::now();
        pass.draw(s, settings);
        const auto end = std::chrono::steady_clock::now();
        glFinish();  // the GPU's work, outside the timed span
        if (f >= kWarmup) ms.push_back(std::chrono::duration<double, std::milli>(end - start).count());
    }
    Times t;
    for (double m : ms) t.mean += m / double(ms.size());
    std::sort(ms.begin(), ms.end());
    t.median = ms[ms.size() / 2];
    return t;
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 20, width = 320, height = 180;
    std::vector<std::string> paths;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
        else if (std::strcmp(argv[i], "--size") == 0 && i + 2 < argc) width = std::atoi(argv[++i]), height = std::atoi(argv[++i]);
        else paths.push_back(argv[i]);
    }
    if (paths.empty()) {
        for (const auto& e : std::filesystem::directory_iterator(SREFL_SOURCE_DIR "/scenes"))
            if (e.path().extension() == ".json") paths.push_back(e.path().string());
        std::sort(paths.begin(), paths.end());
    }
    auto context = EglContext::create();
    std::printf("view host ms a frame (ViewPass::draw, GPU work untimed), %dx%d, %d frames, median / mean\n", width,
                height, frames);
    std::printf("%-40s %17s %17s %17s\n", "scene", "still", "light moving", "camera moving");
    for (const std::string& path : paths) {
        const Scene scene = load_scene(path);
        if (scene.colour) continue;  // render draws a colour scene's channels as three grey scenes
        bool cones = false;
        for (const Object& o : scene.objects) cones = cones || o.type == ObjectType::cone;
        if (cones) continue;  // the view refuses cones
        ViewSettings footprints;
        footprints.shadows = false, footprints.filtered_edges = false;
        for (const ViewSettings& settings : {ViewSettings{}, footprints}) {
            const std::string name = std::filesystem::path(path).filename().string();
            std::printf("%-40s", (settings.shadows ? name : name + " (footprints)").c_str());
            for (Motion m : {Motion::still, Motion::light, Motion::camera}) {
                const Times t = time_frames(scene, settings, m, frames, width, height);
                std::printf("   %6.3f / %6.3f", t.median, t.mean);
                std::fflush(stdout);
            }
            std::printf("\n");
        }
    }
    return 0;
}
