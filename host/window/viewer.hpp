// The interactive viewer (`srefl view`): a GLFW window showing host/gl/view_pass.hpp's camera view,
// driven by the keys of host/viewer/viewer_state.hpp. Its title shows the state and the frame time.
// Built only with GLFW (SREFL_HAS_WINDOW); needs a display (under Xvfb: xvfb-run -a).
#pragma once
#include "method.hpp"
#include "scene.hpp"

#include <string>

namespace srefl {

struct ViewerOptions {
    int width = 960, height = 540;
    Method method = Method::exact;
    std::string keys;        // replayed one per frame from the first frame on
    std::string screenshot;  // if set: after `frames` frames, the frame is saved and the viewer exits
    int frames = 0;          // 0: run until Esc or the window is closed (or keys + 1 with a screenshot)
    int sphere_table = 0;    // ViewSettings::sphere_table: the exact spheres read from n x n tables
};

// Runs the window; returns the exit code. No display or no OpenGL 3.3 core context: ContextError.
int run_viewer(const Scene& scene, const ViewerOptions& options);

}  // namespace srefl
