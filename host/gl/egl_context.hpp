// A headless OpenGL context through EGL: Mesa's surfaceless platform first, then the EGL device
// platform (a GPU without a display server), then the default display. Draw into framebuffer
// objects; there is no window surface.
#pragma once
#include <memory>
#include <stdexcept>
#include <string>

namespace srefl {

// No context could be made (contract: exit code 3). what() names every attempt and its failure.
struct ContextError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

class EglContext {
public:
    // Makes an OpenGL (4.5 down to 3.3) core context current on this thread, or throws.
    // SREFL_DISABLE_EGL=1 makes it fail on purpose (tests of exit code 3);
    // SREFL_EGL_DEVICE=N picks the N-th EGL device on the device platform.
    static std::unique_ptr<EglContext> create();
    ~EglContext();
    EglContext(const EglContext&) = delete;
    EglContext& operator=(const EglContext&) = delete;

    // GL_RENDERER, GL_VERSION, and the EGL platform that worked.
    std::string description() const;

private:
    EglContext() = default;
    void* display_ = nullptr;
    void* context_ = nullptr;
    std::string platform_;
};

}  // namespace srefl
