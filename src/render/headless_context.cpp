#include "render/headless_context.h"

#include <dlfcn.h>
#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <link.h>

#include <cstdio>
#include <string>

#include "core/base/input_error.h"

namespace voxscope::render {

struct HeadlessContext::State {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    std::string platform;
};

namespace {

bool hasClientExtension(const char* name) { return epoxy_has_egl_extension(EGL_NO_DISPLAY, name); }

EGLDisplay surfacelessDisplay() {
    if (!hasClientExtension("EGL_MESA_platform_surfaceless")) {
        return EGL_NO_DISPLAY;
    }
    return eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
}

EGLDisplay deviceDisplay() {
    if (!hasClientExtension("EGL_EXT_device_enumeration") ||
        !hasClientExtension("EGL_EXT_platform_device")) {
        return EGL_NO_DISPLAY;
    }
    EGLDeviceEXT devices[8];
    EGLint count = 0;
    if (!eglQueryDevicesEXT(8, devices, &count) || count == 0) {
        return EGL_NO_DISPLAY;
    }
    return eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[0], nullptr);
}

// Initialises the display and makes a current OpenGL 3.3 core context on it without a
// surface; returns EGL_NO_CONTEXT (and terminates the display) when that fails.
EGLContext makeCurrentContext(EGLDisplay display) {
    EGLint major = 0, minor = 0;
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, &major, &minor)) {
        return EGL_NO_CONTEXT;
    }
    // Without a surface no config is needed: Mesa's surfaceless platform offers none for
    // desktop GL at all, but has EGL_KHR_no_config_context.
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (!epoxy_has_egl_extension(display, "EGL_KHR_no_config_context")) {
        const EGLint configAttributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
        EGLint configs = 0;
        if (!eglChooseConfig(display, configAttributes, &config, 1, &configs) || configs == 0) {
            config = EGL_NO_CONFIG_KHR;
        }
    }
    const EGLint contextAttributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                        3,
                                        EGL_CONTEXT_MINOR_VERSION,
                                        3,
                                        EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                        EGL_NONE};
    if (eglBindAPI(EGL_OPENGL_API)) {
        const EGLContext context =
            eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttributes);
        if (context != EGL_NO_CONTEXT) {
            if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
                return context;
            }
            eglDestroyContext(display, context);
        }
    }
    eglTerminate(display);
    return EGL_NO_CONTEXT;
}

}  // namespace

void keepGlDriverLoaded() {
#ifdef VOXSCOPE_SANITIZE
    // Every library mapped by now, not only the driver's own: one the driver pulled in with
    // thread-local storage and that eglTerminate then unloaded left a stale entry in the
    // threads' TLS vectors, on which LeakSanitizer's tracer crashed at exit ("DTLS 9 at
    // 0x...0e5e", "Tracer caught signal 11"), in the GL tests under ctest.
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
            const char* name = info->dlpi_name;
            if (name && name[0] != '\0') {
                dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);  // no new load
            }
            return 0;
        },
        nullptr);
#endif
}

HeadlessContext::HeadlessContext() : m_state(std::make_unique<State>()) {
    struct Candidate {
        const char* name;
        EGLDisplay (*open)();
    };
    const Candidate candidates[] = {
        {"surfaceless", surfacelessDisplay},
        {"device", deviceDisplay},
        {"default", [] { return eglGetDisplay(EGL_DEFAULT_DISPLAY); }},
    };
    std::string tried;
    for (const Candidate& candidate : candidates) {
        const EGLDisplay display = candidate.open();
        const EGLContext context = makeCurrentContext(display);
        if (context != EGL_NO_CONTEXT) {
            *m_state = {display, context, candidate.name};
            keepGlDriverLoaded();
            return;
        }
        tried += std::string(tried.empty() ? "" : ", ") + candidate.name + " (EGL error 0x" +
                 [](EGLint e) {
                     char hex[16];
                     std::snprintf(hex, sizeof hex, "%04x", unsigned(e));
                     return std::string(hex);
                 }(eglGetError()) +
                 ")";
    }
    throw NoOpenGlContext(
        "OpenGL: expected a headless OpenGL 3.3 core context through EGL, "
        "found none: tried " +
        tried);
}

HeadlessContext::~HeadlessContext() {
    keepGlDriverLoaded();  // what the driver loaded while drawing, too
    eglMakeCurrent(m_state->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(m_state->display, m_state->context);
    eglTerminate(m_state->display);
}

const std::string& HeadlessContext::platform() const { return m_state->platform; }

std::string HeadlessContext::renderer() const {
    return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

}  // namespace voxscope::render
