// Loading and closing a volume many times in one process keeps memory flat: the main window
// opens a volume as Add > Volume does, draws it (so the GPU copy is made), and File > New
// closes it, 50 times. The resident set size is sampled after each round.
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <QAction>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <vector>

#include "ui/main_window.h"
#include "ui/scene_document.h"
#include "ui/volume_loader.h"

namespace voxscope::ui {
namespace {

// Resident set size in bytes: the second field of /proc/self/statm, in pages.
std::uint64_t residentBytes() {
    std::ifstream statm("/proc/self/statm");
    std::uint64_t size = 0, resident = 0;
    statm >> size >> resident;
    return resident * std::uint64_t(sysconf(_SC_PAGESIZE));
}

constexpr double kMiB = 1024.0 * 1024.0;

// A 256^3 8-bit volume (16 MiB): foot.raw from the real data, else one written here.
QString volumeFile(const QTemporaryDir& scratch) {
    const auto foot = std::filesystem::path(VOXSCOPE_DATA_DIR) / "foot.raw";
    if (std::filesystem::exists(foot)) {
        return QString::fromStdString(foot.string());
    }
    const QString path = scratch.filePath("generated.raw");
    std::ofstream out(path.toStdString(), std::ios::binary);
    out << "256 256 256\n1 1 1\n";
    std::vector<char> slice(256 * 256);
    for (int z = 0; z < 256; ++z) {
        for (std::size_t i = 0; i < slice.size(); ++i) {
            slice[i] = char((i % 256 + i / 256 + std::size_t(z)) % 256);
        }
        out.write(slice.data(), std::streamsize(slice.size()));
    }
    return path;
}

TEST(Memory, LoadingAndClosingAVolume50TimesKeepsTheResidentSizeFlat) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << "under AddressSanitizer freed memory waits in its quarantine (256 MB), so the "
                    "resident size says nothing about leaks; LeakSanitizer checks them instead";
#endif
    const QTemporaryDir scratch;
    const QString file = volumeFile(scratch);
    MainWindow window;
    window.resize(900, 700);
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    QAction* newScene = nullptr;
    for (QAction* menu : window.menuBar()->actions()) {
        for (QAction* action : menu->menu() ? menu->menu()->actions() : QList<QAction*>()) {
            newScene = action->text() == "&New" ? action : newScene;
        }
    }
    ASSERT_NE(newScene, nullptr);

    constexpr int kRounds = 50;
    std::vector<std::uint64_t> rss;
    std::uint64_t volumeBytes = 0;
    for (int round = 1; round <= kRounds; ++round) {
        QSignalSpy finished(window.volumeLoader(), &VolumeLoader::finished);
        window.openVolume(file, true);  // Add > Volume's path, the file dialog bypassed
        ASSERT_TRUE(finished.wait(30000)) << "round " << round;
        ASSERT_TRUE(window.document().loadedVolume().volume) << "round " << round;
        volumeBytes = window.document().loadedVolume().volume->byteCount();
        window.viewport(0)->grabFramebuffer();     // a frame now: the volume goes to the GPU
        window.document().undoStack().setClean();  // as if saved: New does not ask
        newScene->trigger();
        ASSERT_FALSE(window.document().loadedVolume().volume) << "round " << round;
        window.viewport(0)->grabFramebuffer();  // the frame that lets go of the GPU copy
        QCoreApplication::processEvents();
        malloc_trim(0);  // hand back what glibc keeps of freed blocks: less noise, not less leak
        rss.push_back(residentBytes());
    }
    window.close();

    std::printf("RSS after a load and close of %s (%.1f MiB), MiB:", qPrintable(file),
                volumeBytes / kMiB);
    for (int round : {1, 2, 5, 10, 20, 30, 40, 50}) {
        std::printf(" round %d %.1f,", round, rss[round - 1] / kMiB);
    }
    std::printf("\n");
    // From round 5 (after the allocator, Mesa and Qt have warmed up) to round 50. Each round
    // allocates the volume and its precomputed gradients (4 bytes a voxel) on the CPU, and both
    // again as llvmpipe textures in host memory: 10 volume sizes for 8-bit data, 160 MiB here.
    // A leak of only the volume per round adds 45 x 16 MiB = 720 MiB (a deliberate one made
    // round 50 710 MiB above round 5), of the gradients 2.8 GiB. What is freed does not always
    // leave at once (glibc's heap, Mesa's deferred texture release), so the RSS has stepped up
    // and down by up to 80 MiB between rounds. The margin is one round's 160 MiB: twice that
    // noise, and under a quarter of the smallest whole-object leak.
    const double margin = 10.0 * double(volumeBytes);
    EXPECT_LE(double(rss[kRounds - 1]), double(rss[4]) + margin)
        << "round 5: " << rss[4] / kMiB << " MiB, round 50: " << rss[kRounds - 1] / kMiB << " MiB";
}

}  // namespace
}  // namespace voxscope::ui
