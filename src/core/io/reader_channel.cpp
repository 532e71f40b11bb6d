#include "core/io/reader_channel.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "core/base/progress.h"
#include "core/io/reader_protocol.h"

namespace voxscope::core {

namespace {

constexpr int kPollMs = 100;
constexpr std::size_t kStderrKeep = 4096;
// "volume 123456789\n" and the like; anything longer is not a message line.
constexpr std::size_t kLongestLine = 64;
// A header or series list is kilobytes; a longer one is a broken child, not a bigger file.
constexpr std::size_t kLongestPayload = std::size_t(64) << 20;

}  // namespace

ReaderChannel::ReaderChannel(ChildProcess& child, std::function<bool()> keepGoing)
    : m_child(child), m_keepGoing(std::move(keepGoing)) {}

void ReaderChannel::takeStderr() {
    char chunk[4096];
    const ssize_t got = ::read(m_child.stderrFd(), chunk, sizeof chunk);
    if (got > 0) {
        m_stderr.append(chunk, std::size_t(got));
        if (m_stderr.size() > 2 * kStderrKeep) {
            m_stderr.erase(0, m_stderr.size() - kStderrKeep);
        }
    } else if (got == 0 || errno != EINTR) {
        m_stderrOpen = false;
    }
}

// Waits for stdout, taking stderr meanwhile; 0 once stdout has ended.
std::size_t ReaderChannel::readSome(std::byte* target, std::size_t size) {
    while (m_stdoutOpen) {
        pollfd fds[2] = {{m_child.stdoutFd(), POLLIN, 0}, {m_child.stderrFd(), POLLIN, 0}};
        const int ready = ::poll(fds, m_stderrOpen ? 2 : 1, kPollMs);
        if (ready < 0 && errno != EINTR) {
            break;
        }
        if (ready == 0 && !m_keepGoing()) {
            throw LoadCancelled();
        }
        if (m_stderrOpen && fds[1].revents != 0) {
            takeStderr();
        }
        if (fds[0].revents != 0) {
            const ssize_t got = ::read(m_child.stdoutFd(), target, size);
            if (got > 0) {
                return std::size_t(got);
            }
            if (got == 0 || errno != EINTR) {
                break;
            }
        }
    }
    m_stdoutOpen = false;
    return 0;
}

bool ReaderChannel::readAhead(std::size_t atLeast) {
    std::byte chunk[65536];
    while (m_ahead.size() < atLeast) {
        const std::size_t got = readSome(chunk, sizeof chunk);
        if (got == 0) {
            return false;
        }
        m_ahead.append(reinterpret_cast<const char*>(chunk), got);
    }
    return true;
}

std::optional<ReaderMessage> ReaderChannel::next() {
    std::size_t newline;
    while ((newline = m_ahead.find('\n')) == std::string::npos) {
        if (m_ahead.size() > kLongestLine || !readAhead(m_ahead.size() + 1)) {
            return std::nullopt;
        }
    }
    ReaderMessage message;
    std::size_t length = 0;
    if (!reader_protocol::parseMessageLine(std::string_view(m_ahead).substr(0, newline),
                                           message.kind, length) ||
        length > kLongestPayload || !readAhead(newline + 1 + length)) {
        return std::nullopt;
    }
    message.payload = m_ahead.substr(newline + 1, length);
    m_ahead.erase(0, newline + 1 + length);
    return message;
}

void ReaderChannel::drainStderr() {
    while (m_stderrOpen) {
        pollfd fd{m_child.stderrFd(), POLLIN, 0};
        const int ready = ::poll(&fd, 1, kPollMs);
        if (ready == 0 && !m_keepGoing()) {
            throw LoadCancelled();
        }
        if (ready > 0) {
            takeStderr();
        } else if (ready < 0 && errno != EINTR) {
            m_stderrOpen = false;
        }
    }
}

std::string ReaderChannel::lastStderrLine() const {
    std::string_view text = m_stderr;
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) {
        text.remove_suffix(1);
    }
    const std::size_t start = text.rfind('\n');
    return std::string(start == std::string_view::npos ? text : text.substr(start + 1));
}

}  // namespace voxscope::core
