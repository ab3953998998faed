#include "gl/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <cstdlib>
#include <string>
#include <vector>

namespace srefl {
namespace {

std::string egl_error() {
    char buf[32];
    std::snprintf(buf, sizeof buf, "EGL error 0x%04x", static_cast<unsigned>(eglGetError()));
    return buf;
}

template <typename F>
F egl_proc(const char* name) {
    return reinterpret_cast<F>(eglGetProcAddress(name));
}

bool has_extension(const char* list, const std::string& name) {
    if (!list) return false;
    const std::string all = std::string(" ") + list + " ";
    return all.find(" " + name + " ") != std::string::npos;
}

// Initializes the display and makes a core context current without a surface; returns the
// context, or EGL_NO_CONTEXT with why in `why`.
EGLContext make_context(EGLDisplay display, std::string& why) {
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY) {
        why = "no display";
        return EGL_NO_CONTEXT;
    }
    if (!eglInitialize(display, &major, &minor)) {
        why = "eglInitialize failed (" + egl_error() + ")";
        return EGL_NO_CONTEXT;
    }
    if (!eglBindAPI(EGL_OPENGL_API)) {
        why = "no desktop OpenGL API (" + egl_error() + ")";
        eglTerminate(display);
        return EGL_NO_CONTEXT;
    }
    const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
        const EGLint attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint count = 0;
        if (!eglChooseConfig(display, attribs, &config, 1, &count) || count == 0) {
            why = "no OpenGL config";
            eglTerminate(display);
            return EGL_NO_CONTEXT;
        }
    }
    const int versions[][2] = {{4, 5}, {4, 3}, {3, 3}};
    for (const auto& v : versions) {
        const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, v[0], EGL_CONTEXT_MINOR_VERSION, v[1],
                                  EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
        EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
        if (context == EGL_NO_CONTEXT) continue;
        if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) return context;
        why = "eglMakeCurrent without a surface failed (" + egl_error() + ")";
        eglDestroyContext(display, context);
        eglTerminate(display);
        return EGL_NO_CONTEXT;
    }
    why = "no OpenGL 3.3+ core context (" + egl_error() + ")";
    eglTerminate(display);
    return EGL_NO_CONTEXT;
}

}  // namespace

std::unique_ptr<EglContext> EglContext::create() {
    const char* disabled = std::getenv("SREFL_DISABLE_EGL");
    if (disabled && *disabled && std::string(disabled) != "0")
        throw ContextError("no OpenGL context: EGL disabled by SREFL_DISABLE_EGL (tried nothing)");

    std::vector<std::string> tried;
    std::unique_ptr<EglContext> ctx(new EglContext());
    auto attempt = [&](const std::string& platform, EGLDisplay display) {
        std::string why;
        EGLContext context = make_context(display, why);
        if (context == EGL_NO_CONTEXT) {
            tried.push_back(platform + ": " + why);
            return false;
        }
        ctx->display_ = display;
        ctx->context_ = context;
        ctx->platform_ = platform;
        return true;
    };

    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (get_platform_display && has_extension(client, "EGL_MESA_platform_surfaceless")) {
        if (attempt("EGL_PLATFORM_SURFACELESS_MESA",
                    get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr)))
            return ctx;
    } else {
        tried.push_back("EGL_PLATFORM_SURFACELESS_MESA: not offered");
    }

    auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    if (get_platform_display && query_devices && has_extension(client, "EGL_EXT_platform_device")) {
        EGLDeviceEXT devices[16];
        EGLint count = 0;
        query_devices(16, devices, &count);
        const char* pick = std::getenv("SREFL_EGL_DEVICE");
        const int only = pick ? std::atoi(pick) : -1;
        for (int d = 0; d < count; ++d) {
            if (only >= 0 && d != only) continue;
            if (attempt("EGL_PLATFORM_DEVICE_EXT device " + std::to_string(d),
                        get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[d], nullptr)))
                return ctx;
        }
        if (count == 0) tried.push_back("EGL_PLATFORM_DEVICE_EXT: no devices");
    } else {
        tried.push_back("EGL_PLATFORM_DEVICE_EXT: not offered");
    }

    if (attempt("eglGetDisplay(EGL_DEFAULT_DISPLAY)", eglGetDisplay(EGL_DEFAULT_DISPLAY))) return ctx;

    std::string message = "no OpenGL context could be made; tried ";
    for (size_t i = 0; i < tried.size(); ++i) message += (i ? "; " : "") + tried[i];
    throw ContextError(message);
}

EglContext::~EglContext() {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
}

std::string EglContext::description() const {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?") + ", " + platform_;
}

}  // namespace srefl
