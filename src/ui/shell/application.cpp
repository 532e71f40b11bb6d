#include "ui/shell/application.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>

#include "core/base/input_error.h"
#include "render/headless_context.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/main_window.h"
#include "ui/transfer/transfer_presets.h"

namespace voxscope::ui {

namespace {

// What the application shows when started without a file (contracts section 4).
constexpr const char* kFirstVolume = "phantom:shepp-logan-modified";

// --tf and --preset as the document's starting state (no undo step), with a Slicer preset's
// lighting and gradient opacity; false, with one line on stderr, when they cannot be applied.
bool applyStartupTransferFunction(SceneDocument& document, const QString& option,
                                  const QString& preset, const QString& range) {
    const LoadedVolume& loaded = document.loadedVolume();
    try {
        const PresetLook look =
            lookFromOption(option, preset, loaded.volume.get(), &loaded.histogram,
                           core::parseTransferRange(range.toStdString()));
        document.setStartingLook({look.function, look.range, {}},
                                 withLook(document.renderSettings(), look));
        return true;
    } catch (const core::InputError& e) {
        std::fprintf(stderr, "voxscope: %s\n", e.what());
        return false;
    }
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

int runApplication(int argc, char** argv) {
    prepareOpenGl();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("Voxscope");
    QApplication::setApplicationName("Voxscope");

    QCommandLineParser parser;
    parser.setApplicationDescription("Voxscope: a volume viewer.");
    parser.addHelpOption();
    const QCommandLineOption sceneOption("scene", "Open this scene file.", "FILE.json");
    const QCommandLineOption screenshotOption(
        "screenshot", "Save a picture of the window once it has drawn, then quit.", "OUT.png");
    const QCommandLineOption tfOption(
        "tf",
        "Start with this transfer function: auto (made from the volume's histogram, what a volume "
        "opened alone starts with anyway), a ParaView preset (.json), or a 3D Slicer presets.xml "
        "(data units; its lighting too).",
        "FILE|auto");
    const QCommandLineOption presetOption(
        "preset", "The preset of the --tf file with this name (default: the first).", "NAME");
    const QCommandLineOption tfRangeOption(
        "tf-range",
        "The data-unit range the transfer function covers: LO,HI (with --tf auto when no --tf "
        "is given), or file (a ParaView preset's own x values as data units).",
        "LO,HI|file");
    const QCommandLineOption rendererOption(
        "renderer",
        "How the views draw: auto (the default: OpenGL 3.3 on a GPU, the fast CPU ray caster "
        "where OpenGL is missing or a software rasteriser such as llvmpipe), gpu (OpenGL "
        "wherever it works, software too) or cpu.",
        "auto|gpu|cpu", "auto");
    parser.addOption(sceneOption);
    parser.addOption(screenshotOption);
    parser.addOption(tfOption);
    parser.addOption(presetOption);
    parser.addOption(tfRangeOption);
    parser.addOption(rendererOption);
    parser.addPositionalArgument("FILE", "A raw volume to open (default: the built-in phantom).");
    parser.process(app);
    const QString renderer = parser.value(rendererOption);
    if (renderer != "auto" && renderer != "gpu" && renderer != "cpu") {
        std::fprintf(stderr, "voxscope: --renderer: expected auto, gpu or cpu, found '%s'\n",
                     qPrintable(renderer));
        return 1;
    }

    MainWindow window(renderer == "cpu"   ? MainWindow::ViewDrawing::Cpu
                      : renderer == "gpu" ? MainWindow::ViewDrawing::OpenGl
                                          : MainWindow::ViewDrawing::Automatic);
    // A screenshot run has nobody to answer a question or close a message box: either would
    // wait forever. A volume too large for the GPU is shown downsampled, and said so on stderr.
    window.setUnattended(parser.isSet(screenshotOption));
    window.show();
    bool ok = true;
    if (parser.isSet(sceneOption)) {
        ok = window.openScene(parser.value(sceneOption));
    } else {
        const QStringList files = parser.positionalArguments();
        window.openStartupVolume(files.isEmpty() ? QString(kFirstVolume) : files.front());
    }
    if (parser.isSet(presetOption) && !parser.isSet(tfOption)) {
        std::fprintf(stderr,
                     "voxscope: --preset: expected --tf FILE (a file of presets) with "
                     "it, found no --tf\n");
        ok = false;
    }
    if (parser.isSet(tfOption) || parser.isSet(tfRangeOption)) {
        // Once the volume (the startup one, or the scene's) is in: the automatic function and a
        // Slicer preset are made for it, and a fresh volume's arrival would replace the function.
        // Connected before the screenshot's wait, so that the picture has it.
        const auto applyTf = [&] {
            const QString tf = parser.isSet(tfOption) ? parser.value(tfOption) : "auto";
            ok = applyStartupTransferFunction(window.document(), tf, parser.value(presetOption),
                                              parser.value(tfRangeOption)) &&
                 ok;
        };
        if (window.volumeLoader()->isRunning()) {
            QObject::connect(window.volumeLoader(), &VolumeLoader::finished, &window, applyTf,
                             Qt::SingleShotConnection);
        } else {
            applyTf();
        }
    }
    if (parser.isSet(screenshotOption)) {
        // The picture is taken once the volume (if any) has loaded and the window has drawn.
        const QString path = parser.value(screenshotOption);
        const auto takeScreenshot = [&] {
            QTimer::singleShot(300, &window, [&] {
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
