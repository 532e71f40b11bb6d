#include "ui/shell/opengl_support.h"

#include <QObject>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QSurfaceFormat>

#include "render/gpu_limits.h"

namespace voxscope::ui {

OpenGlSupport probeOpenGl() {
    QOpenGLContext context;
    context.setFormat(QSurfaceFormat::defaultFormat());
    if (!context.create()) {
        return {false,
                QObject::tr("OpenGL: expected a context, found none on this platform"),
                {},
                false};
    }
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface)) {
        return {false,
                QObject::tr("OpenGL: expected a context that can be made current, "
                            "found one that cannot"),
                {},
                false};
    }
    // The version of the context made current, which a driver may give lower than asked.
    const QSurfaceFormat format = context.format();
    const QString renderer = QString::fromStdString(render::currentRendererName());
    context.doneCurrent();
    if (format.version() < qMakePair(3, 3)) {
        return {false,
                QObject::tr("OpenGL: expected version 3.3 or newer, found %1.%2")
                    .arg(format.majorVersion())
                    .arg(format.minorVersion()),
                renderer, isSoftwareRenderer(renderer)};
    }
    return {true, {}, renderer, isSoftwareRenderer(renderer)};
}

bool isSoftwareRenderer(const QString& renderer) {
    for (const char* software : {"llvmpipe", "softpipe", "swrast", "Software Rasterizer"}) {
        if (renderer.contains(QLatin1String(software), Qt::CaseInsensitive)) {
            return true;
        }
    }
    return false;
}

QString shortRendererName(const QString& renderer) {
    return renderer.section('/', 0, 0).section(" (", 0, 0);
}

}  // namespace voxscope::ui
