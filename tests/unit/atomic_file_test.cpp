#include "core/base/atomic_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/base/input_error.h"
#include "file_size_limit.h"
#include "test_files.h"

namespace voxscope::core {
namespace {

using test::FileSizeLimit;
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
