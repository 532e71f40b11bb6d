// Loading and closing a volume many times in one process keeps memory flat: the main window
// opens a volume as Add > Volume does, draws it in every view (so the GPU copy is made), and
// File > New closes it, 50 times. After each round nothing may still hold the volume or its
// gradients, and the resident set size is sampled.
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <QAction>
#include <QMenuBar>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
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

// Every view draws a frame now, as a user sees all four: a view left holding an earlier
// frame keeps, inside the driver, the GPU copy of the volume it drew last (llvmpipe let go of
// it only once that view drew again: up to 80 MiB per view of foot.raw, seen in CI).
void drawEveryView(MainWindow& window) {
    for (int view = 0; view < MainWindow::kViewCount; ++view) {
        window.viewport(view)->grabFramebuffer();
    }
}

// The median of rss[first - 1 .. last - 1] (rounds first to last): a round that the driver
// or the heap happened to leave high does not move it.
double medianMiB(std::vector<std::uint64_t> rss, int first, int last) {
    std::vector<std::uint64_t> rounds(rss.begin() + first - 1, rss.begin() + last);
    std::nth_element(rounds.begin(), rounds.begin() + rounds.size() / 2, rounds.end());
    return double(rounds[rounds.size() / 2]) / kMiB;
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
        const LoadedVolume& loaded = window.document().loadedVolume();
        ASSERT_TRUE(loaded.volume) << "round " << round;
        volumeBytes = loaded.volume->byteCount();
        const std::weak_ptr<const core::Volume> volume = loaded.volume;
        const std::weak_ptr<const core::GradientVolume> gradients = loaded.gradients;
        drawEveryView(window);                     // the volume goes to the GPU
        window.document().undoStack().setClean();  // as if saved: New does not ask
        newScene->trigger();
        ASSERT_FALSE(window.document().loadedVolume().volume) << "round " << round;
        drawEveryView(window);  // the frames that let go of the GPU copy
        QCoreApplication::processEvents();
        // Ours, exactly: nothing (a view, the loader, the undo stack) still holds the volume.
        ASSERT_TRUE(volume.expired()) << "round " << round;
        ASSERT_TRUE(gradients.expired()) << "round " << round;
        malloc_trim(0);  // hand back what glibc keeps of freed blocks: less noise, not less leak
        rss.push_back(residentBytes());
    }
    window.close();

    std::printf("RSS after a load and close of %s (%.1f MiB), MiB:", qPrintable(file),
                volumeBytes / kMiB);
    for (int round : {1, 2, 5, 10, 20, 30, 40, 50}) {
        std::printf(" round %d %.1f,", round, rss[round - 1] / kMiB);
    }
    const double start = medianMiB(rss, 5, 14), end = medianMiB(rss, 41, 50);
    std::printf(" median of rounds 5-14 %.1f, of rounds 41-50 %.1f\n", start, end);
    // The whole process, driver included. Each round allocates the volume and its precomputed
    // gradients (4 bytes a voxel) on the CPU, and both again as llvmpipe textures in host
    // memory: 10 volume sizes for 8-bit data, 160 MiB here. A leak of only the volume per round
    // moves the median by 36 x 16 MiB = 576 MiB, of the gradients 2.3 GiB. What is freed does
    // not always leave at once (glibc's heap, Mesa's deferred release), so a single round has
    // stood 80 MiB above its neighbours; the median leaves such a round out. The margin is one
    // round's 160 MiB: under a third of the smallest whole-object leak.
    const double marginMiB = 10.0 * double(volumeBytes) / kMiB;
    EXPECT_LE(end, start + marginMiB);
}

}  // namespace
}  // namespace voxscope::ui
