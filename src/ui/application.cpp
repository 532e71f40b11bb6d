#include "ui/application.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>

#include "ui/main_window.h"

namespace voxscope::ui {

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
    parser.addOption(sceneOption);
    parser.addOption(screenshotOption);
    parser.process(app);

    MainWindow window;
    window.show();
    bool ok = true;
    if (parser.isSet(sceneOption)) {
        ok = window.openScene(parser.value(sceneOption));
    }
    if (parser.isSet(screenshotOption)) {
        const QString path = parser.value(screenshotOption);
        QTimer::singleShot(300, &window, [&] {
            ok = window.saveScreenshot(path) && ok;
            app.quit();
        });
    }
    const int status = app.exec();
    return status != 0 ? status : (ok ? 0 : 1);
}

}  // namespace voxscope::ui
