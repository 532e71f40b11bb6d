// Widget tests need a QApplication (and a display: CTest runs them under xvfb-run). Settings
// and runtime files go to a scratch folder, so tests never read or change the user's.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <link.h>

#include <QApplication>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "ui/application.h"

namespace {

// Keeps the OpenGL driver's libraries mapped until the process ends. QApplication's destructor
// unloads Mesa's driver (dlclose), and the blocks its globals pointed to would then look leaked
// to LeakSanitizer, with stacks in a library no longer there to name; kept loaded, they are
// still reachable and no report is made.
void keepGlDriverLoaded() {
    dl_iterate_phdr(
        [](dl_phdr_info* info, std::size_t, void*) {
            const char* name = info->dlpi_name;
            for (const char* driver :
                 {"_dri.so", "libGLX_mesa", "libEGL_mesa", "libgallium", "libglapi", "libLLVM"}) {
                if (name && std::strstr(name, driver)) {
                    dlopen(name, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);  // no new load
                }
            }
            return 0;
        },
        nullptr);
}

}  // namespace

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
    keepGlDriverLoaded();
    return status;
}
