#pragma once

#include <memory>
#include <string>

#include "core/base/input_error.h"

namespace voxscope::render {

/// An OpenGL 3.3 core context with no window and no display server, made with EGL: first
/// Mesa's surfaceless platform (llvmpipe on machines without a GPU), then the EGL device
/// platform (NVIDIA without X), then the default display. It is current on the creating thread
/// from construction until destruction. Throws core::InputError when none can be made, saying
/// what each platform answered.
/// A LeakSanitizer workaround and nothing else: in a build with -DVOXSCOPE_SANITIZE=ON (make
/// sanitize) it keeps every library mapped so far (the OpenGL driver's: Mesa's DRI/gallium
/// driver, LLVM, and what they pulled in) mapped until the process ends; in any other build it
/// does nothing. eglTerminate and QApplication's destructor unload the driver (dlclose): the
/// blocks its globals pointed to would then look leaked to LeakSanitizer, and a library with
/// thread-local storage would leave a stale entry that crashes LeakSanitizer's tracer at exit;
/// kept loaded, neither happens. Without LeakSanitizer neither matters, so the product lets
/// the driver unload as it always would. HeadlessContext calls it when made and when
/// destroyed, the application and the widget tests at the end of their run.
void keepGlDriverLoaded();

/// What HeadlessContext throws when no platform gives a 3.3 core context (an InputError, so
/// the CLI reports it in one line; `render` takes the CPU reference instead).
class NoOpenGlContext : public core::InputError {
public:
    using core::InputError::InputError;
};

class HeadlessContext {
public:
    HeadlessContext();
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    /// Which platform gave the context: "surfaceless", "device" or "default".
    const std::string& platform() const;
    /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    std::string renderer() const;

private:
    struct State;
    std::unique_ptr<State> m_state;
};

}  // namespace voxscope::render
