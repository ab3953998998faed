// The camera view's host time a frame (not a test: a printout, times vary with the machine's
// load): ViewPass::draw timed alone by std::chrono, the GPU's work (glFinish, untimed) between
// frames, over N frames of each scene with everything still, the first light moving and the
// camera moving (each by +-0.01 a frame, so every frame moves). The median ms a frame of wall time
// and of the thread's CPU time (which leaves out where the driver waits for its own rasterizer,
// e.g. llvmpipe before the footprint route's shading reads the irradiance it drew), under
// render's settings and under the footprint route's (no shadows, unfiltered edges).
//   srefl_view_host_bench [--frames N] [--size W H] [SCENE.json ...]   (default: scenes/*.json)
#include "gl/egl_context.hpp"
#include "gl/view_pass.hpp"
#include "scene_file.hpp"

#include <GL/gl.h>
#include <time.h>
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
    double wall = 0.0, cpu = 0.0;  // medians [ms]
};

double thread_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e3 * double(t.tv_sec) + 1e-6 * double(t.tv_nsec);
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

Times time_frames(const Scene& scene, const ViewSettings& settings, Motion motion, int frames, int width, int height) {
    ViewPass pass(width, height);
    Scene s = scene;
    std::vector<double> wall, cpu;
    constexpr int kWarmup = 2;  // the programs' compilation, llvmpipe's first draws
    for (int f = 0; f < kWarmup + frames; ++f) {
        const double step = (f % 2 == 0 ? 0.01 : -0.01);
        if (motion == Motion::light && !s.lights.empty()) s.lights[0].position.x += step;
        if (motion == Motion::camera) s.camera.position.x += step;
        const double cpu_start = thread_cpu_ms();
        const auto start = std::chrono::steady_clock::now();
        pass.draw(s, settings);
        const auto end = std::chrono::steady_clock::now();
        const double cpu_end = thread_cpu_ms();
        glFinish();  // the GPU's work, outside the timed span
        if (f < kWarmup) continue;
        wall.push_back(std::chrono::duration<double, std::milli>(end - start).count());
        cpu.push_back(cpu_end - cpu_start);
    }
    return {median(wall), median(cpu)};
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
    std::printf("view host ms a frame (ViewPass::draw, GPU work untimed), %dx%d, %d frames, median wall / thread CPU\n",
                width, height, frames);
    std::printf("%-46s %15s %15s %15s\n", "scene", "still", "light moving", "camera moving");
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
            std::printf("%-46s", (settings.shadows ? name : name + " (footprints)").c_str());
            for (Motion m : {Motion::still, Motion::light, Motion::camera}) {
                const Times t = time_frames(scene, settings, m, frames, width, height);
                std::printf("   %5.3f / %5.3f", t.wall, t.cpu);
                std::fflush(stdout);
            }
            std::printf("\n");
        }
    }
    return 0;
}
