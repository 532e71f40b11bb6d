#include "ui/shell/application.h"

#include <QApplication>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>

#include "core/base/input_error.h"
#include "core/io/transfer_look.h"
#include "render/headless_context.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/main_window.h"

namespace voxscope::ui {

namespace {

// What the application shows when started without a file (contracts section 4).
constexpr const char* kFirstVolume = "phantom:shepp-logan-modified";

// --tf, --preset and --tf-range as the document's starting state (no undo step), with a Slicer
// preset's lighting and gradient opacity; false, with one line on stderr, when they cannot be
// applied.
bool applyStartupLook(SceneDocument& document, const core::LookOptions& options) {
    const LoadedVolume& loaded = document.loadedVolume();
    try {
        const core::Look look = core::resolveLook(options, loaded.volume.get(), &loaded.histogram);
        document.setStartingLook({look.function, look.range, {}},
                                 core::withLook(document.renderSettings(), look));
        return true;
    } catch (const core::InputError& e) {
        std::fprintf(stderr, "voxscope: %s\n", e.what());
        return false;
    }
}

MainWindow::ViewDrawing viewDrawing(const std::string& renderer) {
    return renderer == "cpu"   ? MainWindow::ViewDrawing::Cpu
           : renderer == "gpu" ? MainWindow::ViewDrawing::OpenGl
                               : MainWindow::ViewDrawing::Automatic;
}

}  // namespace

void prepareOpenGl() {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    QSurfaceFormat::setDefaultFormat(format);
    // One texture upload serves every viewport (architecture.md, GL objects).
    QCoreApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
}

int runApplication(int argc, char** argv, const StartOptions& options) {
    prepareOpenGl();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Voxscope");
    QApplication::setApplicationName("Voxscope");

    MainWindow window(viewDrawing(options.renderer));
    // A screenshot run has nobody to answer a question or close a message box: either would
    // wait forever. A volume too large for the GPU is shown downsampled, and said so on stderr.
    window.setUnattended(!options.screenshot.empty());
    window.show();
    bool ok = true;
    if (!options.scene.empty()) {
        ok = window.openScene(QString::fromStdString(options.scene));
    } else {
        window.openStartupVolume(
            QString::fromStdString(options.file.empty() ? kFirstVolume : options.file));
    }
    const core::LookOptions& look = options.look;
    bool lookValid = true;
    try {
        core::checkLookOptions(look);  // what needs no volume, before waiting for one
    } catch (const core::InputError& e) {
        std::fprintf(stderr, "voxscope: %s\n", e.what());
        lookValid = false;
        ok = false;
    }
    if (lookValid && (!look.transferFunction.empty() || !look.transferRange.empty())) {
        // Once the volume (the startup one, or the scene's) is in: the automatic function and a
        // Slicer preset are made for it, and a fresh volume's arrival would replace the function.
        // Connected before the screenshot's wait, so that the picture has it.
        const auto applyLook = [&] {
            core::LookOptions startup = look;
            if (startup.transferFunction.empty()) {
                startup.transferFunction = "auto";  // a range alone: the automatic function over it
            }
            ok = applyStartupLook(window.document(), startup) && ok;
        };
        if (window.volumeLoader()->isRunning()) {
            QObject::connect(window.volumeLoader(), &VolumeLoader::finished, &window, applyLook,
                             Qt::SingleShotConnection);
        } else {
            applyLook();
        }
    }
    if (!options.screenshot.empty()) {
        // The picture is taken once the volume (if any) has loaded and the window has drawn.
        // Copied into the lambdas: they run from the event loop, after this block has ended.
        const QString path = QString::fromStdString(options.screenshot);
        const auto takeScreenshot = [&, path] {
            QTimer::singleShot(300, &window, [&, path] {
                ok = window.saveScreenshot(path) && ok;
                // exit(), not quit(): quit() would close the window, and a window with unsaved
                // edits asks first, which nobody is there to answer.
                QApplication::exit(0);
            });
        };
        if (window.volumeLoader()->isRunning()) {
            QObject::connect(window.volumeLoader(), &VolumeLoader::finished, &window,
                             takeScreenshot);
            QObject::connect(window.volumeLoader(), &VolumeLoader::failed, &window,
                             [&] { ok = false; });
            // Nobody cancels here: a cancelled load is one of which not even a downsampled
            // copy fits this GPU, so the picture lacks the volume asked for.
            QObject::connect(window.volumeLoader(), &VolumeLoader::cancelled, &window,
                             [&] { ok = false; });
        } else {
            takeScreenshot();
        }
    }
    const int status = app.exec();
    // Only under make sanitize (a no-op in other builds): QApplication's destructor unloads the
    // OpenGL driver, whose blocks would then look leaked to LeakSanitizer
    // (render/headless_context.h); kept mapped, they stay reachable.
    render::keepGlDriverLoaded();
    return status != 0 ? status : (ok ? 0 : 1);
}

}  // namespace voxscope::ui
