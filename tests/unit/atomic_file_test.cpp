#include "core/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>

#include "core/input_error.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using test::ScratchDir;
using testing::HasSubstr;

std::vector<std::string> namesIn(const std::filesystem::path& folder) {
    std::vector<std::string> names;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
}

// Lowers the largest file this process may write (RLIMIT_FSIZE) for its lifetime: writes past
// it fail with EFBIG, as on a full disk. Unlike a read-only folder this stops root too (the
// tests run as root in CI), and needs no mount. SIGXFSZ, which would kill the process, is
// ignored meanwhile.
class FileSizeLimit {
public:
    explicit FileSizeLimit(rlim_t bytes) {
        getrlimit(RLIMIT_FSIZE, &m_saved);
        m_previousHandler = std::signal(SIGXFSZ, SIG_IGN);
        rlimit lowered = m_saved;
        lowered.rlim_cur = bytes;
        EXPECT_EQ(setrlimit(RLIMIT_FSIZE, &lowered), 0);
    }
    ~FileSizeLimit() {
        setrlimit(RLIMIT_FSIZE, &m_saved);
        std::signal(SIGXFSZ, m_previousHandler);
    }

private:
    rlimit m_saved{};
    void (*m_previousHandler)(int) = nullptr;
};

TEST(AtomicFile, ReplacesTheWholeFileAndKeepsItsPermissions) {
    const ScratchDir dir;
    const auto path = dir.write("scene.json", "old contents");
    std::filesystem::permissions(
        path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
    writeFileAtomically(path, "new contents, longer than the old");
    EXPECT_EQ(test::readFile(path), "new contents, longer than the old");
    struct stat info {};
    ASSERT_EQ(stat(path.c_str(), &info), 0);
    EXPECT_EQ(info.st_mode & 0777, 0600u);
    EXPECT_EQ(namesIn(dir.file("")), std::vector<std::string>{"scene.json"});
}

TEST(AtomicFile, AWriteThatFailsMidwayLeavesTheOldFileAndNoTemporaryFile) {
    const ScratchDir dir;
    const std::string old(500, 'o');
    const auto path = dir.write("scene.json", old);
    const std::string contents(4000, 'n');
    {
        const FileSizeLimit limit(1000);  // the old file fits, the new one does not
        try {
            writeFileAtomically(path, contents);
            ADD_FAILURE() << "the write past the file size limit succeeded";
        } catch (const InputError& e) {
            EXPECT_THAT(e.what(), HasSubstr(path.string()));
            EXPECT_THAT(e.what(), HasSubstr(std::strerror(EFBIG)));
        }
    }
    EXPECT_EQ(test::readFile(path), old);
    EXPECT_EQ(namesIn(dir.file("")), std::vector<std::string>{"scene.json"});
    // Once there is room again, the same write goes through.
    writeFileAtomically(path, contents);
    EXPECT_EQ(test::readFile(path), contents);
}

TEST(AtomicFile, AFileWhereAFolderShouldBeIsRefused) {
    const ScratchDir dir;
    const auto file = dir.write("not-a-folder", "x");
    try {
        writeFileAtomically(file / "scene.json", "contents");
        ADD_FAILURE() << "wrote below a regular file";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr((file / "scene.json").string()));
        EXPECT_THAT(e.what(), HasSubstr(std::strerror(ENOTDIR)));
    }
    EXPECT_EQ(test::readFile(file), "x");
}

}  // namespace
}  // namespace voxscope::core
