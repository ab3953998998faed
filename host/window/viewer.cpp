#ifdef SREFL_HAS_WINDOW
#include "window/viewer.hpp"

#include "gl/egl_context.hpp"
#include "gl/view_pass.hpp"
#include "io/image_io.hpp"
#include "viewer/viewer_state.hpp"

#include <GLFW/glfw3.h>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace srefl {
namespace {

std::string glfw_error;
void on_glfw_error(int, const char* what) { glfw_error = what ? what : "?"; }

// The key's character as the keyboard layout names it (the paper's Y/X sit where QWERTZ has
// them), Esc as 27, anything else as 0.
char key_char(int key, int scancode) {
    if (key == GLFW_KEY_ESCAPE) return 27;
    const char* name = glfwGetKeyName(key, scancode);
    if (name && name[0] && !name[1]) return name[0];
    return 0;
}

struct Window {  // glfwTerminate on every way out
    GLFWwindow* handle = nullptr;
    ~Window() {
        if (handle) glfwDestroyWindow(handle);
        glfwTerminate();
    }
};

}  // namespace

int run_viewer(const Scene& scene, const ViewerOptions& options) {
    glfwSetErrorCallback(on_glfw_error);
    if (!glfwInit())
        throw ContextError("no window: GLFW could not start (" + glfw_error + "); is DISPLAY set? try xvfb-run -a");
    Window window;
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    window.handle = glfwCreateWindow(options.width, options.height, "srefl view", nullptr, nullptr);
    if (!window.handle) throw ContextError("no window with an OpenGL 3.3 core context: " + glfw_error);
    glfwMakeContextCurrent(window.handle);
    glfwSwapInterval(0);

    ViewerState state(scene, options.method);
    std::string pressed;  // keys typed since the last frame
    glfwSetWindowUserPointer(window.handle, &pressed);
    glfwSetKeyCallback(window.handle, [](GLFWwindow* w, int key, int scancode, int action, int) {
        if (action == GLFW_RELEASE) return;
        const char c = key_char(key, scancode);
        if (c) static_cast<std::string*>(glfwGetWindowUserPointer(w))->push_back(c);
    });
    if (options.screenshot.empty())
        std::fputs("srefl view: K/L circle/sphere, O cycles circle/sphere/polygon/cylinder, Y/X C/A S/D camera x y z +/-, V/B N/M light x y +/-, "
                   "1/2/3 paper/exact/splat, R reflection only, Esc quits\n", stderr);

    auto pass = std::make_unique<ViewPass>(options.width, options.height);
    const int last_frame = options.frames > 0 ? options.frames
                           : options.screenshot.empty() ? 0 : int(options.keys.size()) + 1;
    double frame_ms = 0.0;
    std::string status = state.status();  // again only after a key (its patch is a solve)
    for (int frame = 1; !glfwWindowShouldClose(window.handle); ++frame) {
        if (frame <= int(options.keys.size())) pressed.push_back(options.keys[size_t(frame) - 1]);
        for (char c : pressed) {
            if (c == 27) glfwSetWindowShouldClose(window.handle, GLFW_TRUE);
            else if (ViewerState::is_key(c))
                if (auto refused = state.apply(c)) std::fprintf(stderr, "srefl view: %s\n", refused->c_str());
        }
        if (!pressed.empty()) status = state.status();
        pressed.clear();

        int fb_width = 0, fb_height = 0;
        glfwGetFramebufferSize(window.handle, &fb_width, &fb_height);
        if (options.screenshot.empty() && fb_width > 0 && fb_height > 0 &&
            (fb_width != pass->width() || fb_height != pass->height()))
            pass = std::make_unique<ViewPass>(fb_width, fb_height);  // follow the window's size

        const auto start = std::chrono::steady_clock::now();
        ViewSettings settings = state.settings();
        settings.sphere_table = options.sphere_table;
        pass->draw(state.scene(), settings);
        pass->blit_to(0, fb_width, fb_height);
        glFinish();  // llvmpipe defers work: time the frame to its end (machine-notes.md)
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        frame_ms = frame == 1 ? ms : 0.9 * frame_ms + 0.1 * ms;  // smoothed for reading
        char title[320];
        std::snprintf(title, sizeof title, "srefl view  %s  %.1f ms", status.c_str(), frame_ms);
        glfwSetWindowTitle(window.handle, title);
        glfwSwapBuffers(window.handle);
        glfwPollEvents();

        if (frame == last_frame) {
            if (!options.screenshot.empty()) write_png_rgb(options.screenshot, pass->width(), pass->height(), pass->read_rgb());
            std::printf("%s  %.1f ms\n", status.c_str(), frame_ms);
            break;
        }
    }
    return 0;
}

}  // namespace srefl
#endif
