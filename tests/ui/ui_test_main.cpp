// Widget tests need a QApplication (and a display: CTest runs them under xvfb-run). Settings
// and runtime files go to a scratch folder, so tests never read or change the user's.
#include <gtest/gtest.h>

#include <QApplication>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "render/headless_context.h"
#include "ui/shell/application.h"

int main(int argc, char** argv) {
    testing::InitGoogleTest(&argc, argv);
    // One folder per test program, so two of them can run at once (ctest -j).
    const auto scratch = std::filesystem::temp_directory_path() /
                         ("voxscope-" + std::filesystem::path(argv[0]).filename().string());
    std::filesystem::create_directories(scratch / "runtime");
    std::filesystem::permissions(scratch / "runtime", std::filesystem::perms::owner_all);
    setenv("XDG_RUNTIME_DIR", (scratch / "runtime").c_str(), 1);
    setenv("XDG_CONFIG_HOME", (scratch / "config").c_str(), 1);
    voxscope::ui::prepareOpenGl();
    QApplication app(argc, argv);
    QApplication::setOrganizationName("VoxscopeTests");
    QApplication::setApplicationName("VoxscopeTests");
    const int status = RUN_ALL_TESTS();
    voxscope::render::keepGlDriverLoaded();  // for LeakSanitizer, under make sanitize only
    return status;
}
