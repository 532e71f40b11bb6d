#pragma once

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>

namespace voxscope::test {

/// Lowers the largest file this process may write (RLIMIT_FSIZE) for its lifetime: writes past
/// it fail with EFBIG, as on a full disk. Unlike a read-only folder this stops root too (the
/// tests run as root in CI), and needs no mount. SIGXFSZ, which would end the process, is
/// ignored meanwhile.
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
    FileSizeLimit(const FileSizeLimit&) = delete;
    FileSizeLimit& operator=(const FileSizeLimit&) = delete;

private:
    rlimit m_saved{};
    void (*m_previousHandler)(int) = nullptr;
};

}  // namespace voxscope::test
