#pragma once

// Helpers for tests that write their own small files, and for tests of the real volumes in
// ../shared/data (VOXSCOPE_DATA_DIR), which skip with a message when the folder is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <string_view>

namespace voxscope::test {

/// A fresh folder under the test temp dir, removed with everything in it at scope end.
class ScratchDir {
public:
    ScratchDir() {
        std::random_device entropy;
        m_path = std::filesystem::path(testing::TempDir()) /
                 ("voxscope-" + std::to_string(entropy()) + std::to_string(entropy()));
        std::filesystem::create_directories(m_path);
    }
    ~ScratchDir() {
        std::error_code ignored;
        std::filesystem::remove_all(m_path, ignored);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    std::filesystem::path file(std::string_view name) const { return m_path / name; }

    /// Writes bytes (text or binary) to a file in this folder and returns its path.
    std::filesystem::path write(std::string_view name, std::string_view bytes) const {
        const auto path = file(name);
        std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
        return path;
    }

private:
    std::filesystem::path m_path;
};

inline std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::filesystem::path realDataFile(std::string_view name) {
    return std::filesystem::path(VOXSCOPE_DATA_DIR) / name;
}

inline std::filesystem::path fixtureFile(std::string_view name) {
    return std::filesystem::path(VOXSCOPE_FIXTURE_DIR) / name;
}

}  // namespace voxscope::test

/// Skips the current test, with the reason, when a real data file is not there.
#define VOXSCOPE_REQUIRE_DATA(path)                                                          \
    do {                                                                                     \
        if (!std::filesystem::exists(path)) {                                                \
            GTEST_SKIP() << "real data not found at " << (path)                              \
                         << " (../shared/data beside the checkout, or -DVOXSCOPE_DATA_DIR)"; \
        }                                                                                    \
    } while (false)
