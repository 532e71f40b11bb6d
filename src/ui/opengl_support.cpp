#include "ui/opengl_support.h"

#include <QObject>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>

namespace voxscope::ui {

OpenGlSupport probeOpenGl() {
    QOpenGLContext context;
    context.setFormat(QSurfaceFormat::defaultFormat());
    if (!context.create()) {
        return {false, QObject::tr("OpenGL: expected a context, found none on this platform")};
    }
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface)) {
        return {false, QObject::tr("OpenGL: expected a context that can be made current, "
                                   "found one that cannot")};
    }
    // The version of the context made current, which a driver may give lower than asked.
    const QSurfaceFormat format = context.format();
    context.doneCurrent();
    if (format.version() < qMakePair(3, 3)) {
        return {false, QObject::tr("OpenGL: expected version 3.3 or newer, found %1.%2")
                           .arg(format.majorVersion())
                           .arg(format.minorVersion())};
    }
    return {true, {}};
}

}  // namespace voxscope::ui
