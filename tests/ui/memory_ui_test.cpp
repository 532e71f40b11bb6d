// Loading and closing a volume many times in one process keeps memory flat: the main window
// opens a volume as Add > Volume does, draws it in every view (so the GPU copy is made), and
// File > New closes it, 50 times. After each round nothing may still hold the volume or its
// gradients, and the resident set size is sampled.
#include <gtest/gtest.h>
#include <malloc.h>
#include <unistd.h>

#include <QAction>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "shown_window.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/shell/main_window.h"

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

[[maybe_unused]] constexpr const char* kUnderAddressSanitizer =
    "under AddressSanitizer freed memory waits in its quarantine (256 MB), so the resident size "
    "says nothing about leaks; LeakSanitizer checks them instead";

// An 8-bit volume of side^3 voxels written here, its values ramps along the three axes.
QString generatedVolume(const QTemporaryDir& scratch, int side) {
    const QString path = scratch.filePath("generated.raw");
    std::ofstream out(path.toStdString(), std::ios::binary);
    out << side << ' ' << side << ' ' << side << "\n1 1 1\n";
    const std::size_t sliceVoxels = std::size_t(side) * std::size_t(side);
    std::vector<char> slice(sliceVoxels);
    for (int z = 0; z < side; ++z) {
        for (std::size_t i = 0; i < sliceVoxels; ++i) {
            slice[i] = char((i % side + i / side + std::size_t(z)) % 256);
        }
        out.write(slice.data(), std::streamsize(slice.size()));
    }
    return path;
}

// A 256^3 8-bit volume (16 MiB): foot.raw from the real data, else one written here.
QString footOrGenerated(const QTemporaryDir& scratch) {
    const auto foot = std::filesystem::path(VOXSCOPE_DATA_DIR) / "foot.raw";
    return std::filesystem::exists(foot) ? QString::fromStdString(foot.string())
                                         : generatedVolume(scratch, 256);
}

// Every view draws a frame now, as a user sees all four: a view left holding an earlier
// frame keeps, inside the driver, the GPU copy of the volume it drew last (llvmpipe let go of
// it only once that view drew again: up to 80 MiB per view of foot.raw, seen in CI).
void drawEveryView(MainWindow& window) {
    for (int view = 0; view < MainWindow::kViewCount; ++view) {
        window.viewport(view)->grabFramebuffer();
    }
}

// The smallest of rss[first - 1 .. last - 1] (rounds first to last). What is freed and not
// yet handed back only ever adds to the RSS, for a round or for many (Mesa kept one GPU copy
// of foot.raw, 80 MiB, through most of rounds 41-50 of one run: their median 322.6 MiB,
// round 50 242.5), so the smallest round of a stretch tells what is really held; a leak
// raises every round, the smallest too.
double smallestMiB(const std::vector<std::uint64_t>& rss, int first, int last) {
    return double(*std::min_element(rss.begin() + first - 1, rss.begin() + last)) / kMiB;
}

// Opens and closes the volume in this file 50 times in a window of this size whose views
// draw so.
void loadAndCloseFiftyTimes(const QString& file, MainWindow::ViewDrawing drawing,
                            QSize windowSize) {
    // Blocks of a MiB or more (volumes, gradients, llvmpipe's textures) straight from mmap and
    // back at free, as glibc does until a freed one raises its threshold to 32 MiB: otherwise
    // each thread's heap may keep the free space of one volume (seen: 10 MiB steps of RSS with
    // a 128^3 volume while malloc's bytes in use stayed at 6.0 MiB). Less noise, not less leak.
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
    std::unique_ptr<MainWindow> shown = test::showMainWindow(windowSize, drawing);
    MainWindow& window = *shown;
    QAction* newScene = test::fileMenuAction(window, "&New");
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
        drawEveryView(window);                     // the volume goes to the GPU or the CPU views
        window.document().undoStack().setClean();  // as if saved: New does not ask
        newScene->trigger();
        ASSERT_FALSE(window.document().loadedVolume().volume) << "round " << round;
        drawEveryView(window);  // the frames that let go of the GPU copy
        // CPU views draw on worker threads too: a frame asked for before New may hold the volume.
        ASSERT_TRUE(QTest::qWaitFor([&] { return !window.framesPending(); }, 30000));
        QCoreApplication::processEvents();
        // Ours, exactly: nothing (a view, the loader, the undo stack) still holds the volume.
        ASSERT_TRUE(volume.expired()) << "round " << round;
        ASSERT_TRUE(gradients.expired()) << "round " << round;
        malloc_trim(0);  // hand back what glibc keeps of freed blocks: less noise, not less leak
        rss.push_back(residentBytes());
    }
    test::closeWithoutAsking(shown);

    std::printf("%s views, RSS after a load and close of %s (%.1f MiB), MiB:",
                drawing == MainWindow::ViewDrawing::Cpu ? "CPU" : "OpenGL", qPrintable(file),
                volumeBytes / kMiB);
    for (int round : {1, 2, 5, 10, 20, 30, 40, 50}) {
        std::printf(" round %d %.1f,", round, rss[round - 1] / kMiB);
    }
    const double start = smallestMiB(rss, 5, 14), end = smallestMiB(rss, 41, 50);
    std::printf(" smallest of rounds 5-14 %.1f, of rounds 41-50 %.1f\n", start, end);
    // The whole process, driver included. Each round allocates the volume and its precomputed
    // gradients (4 bytes a voxel) on the CPU, and with OpenGL views both again as llvmpipe
    // textures in host memory: 10 volume sizes for 8-bit data, 160 MiB for foot.raw. A leak of
    // only the volume per round raises the smallest by 36 volume sizes (576 MiB for foot.raw),
    // of the gradients by 144. The margin is one round's 10 volume sizes: under a third of the
    // smallest whole-object leak, and two of the GPU copies that Mesa was seen to keep.
    const double marginMiB = 10.0 * double(volumeBytes) / kMiB;
    EXPECT_LE(end, start + marginMiB);
}

TEST(Memory, LoadingAndClosingAVolume50TimesKeepsTheResidentSizeFlat) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << kUnderAddressSanitizer;
#endif
    const QTemporaryDir scratch;
    loadAndCloseFiftyTimes(footOrGenerated(scratch), MainWindow::ViewDrawing::OpenGl, {900, 700});
}

// The CPU views hold the volume and its bricks in the frames their worker threads draw: all of
// it must go with the volume too. A 128^3 volume (2 MiB, so a 20 MiB margin) and a small window
// keep the 400 CPU frames quick (with foot.raw it took 7 minutes here, beside a CI run).
TEST(Memory, WithCpuViewsLoadingAndClosingAVolume50TimesKeepsTheResidentSizeFlat) {
#if defined(__SANITIZE_ADDRESS__)
    GTEST_SKIP() << kUnderAddressSanitizer;
#endif
    const QTemporaryDir scratch;
    loadAndCloseFiftyTimes(generatedVolume(scratch, 128), MainWindow::ViewDrawing::Cpu, {480, 400});
}

}  // namespace
}  // namespace voxscope::ui
