#pragma once

// The parent's end of voxscope-read's pipes: messages (reader_protocol.h) from its stdout, the
// last of what it wrote on stderr, and a check for cancelling while it works.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>

#include "core/io/child_process.h"

namespace voxscope::core {

struct ReaderMessage {
    std::string kind;
    std::string payload;
    std::span<const std::uint8_t> bytes() const {
        return {reinterpret_cast<const std::uint8_t*>(payload.data()), payload.size()};
    }
};

class ReaderChannel {
public:
    /// keepGoing is asked while the child is silent (about every 100 ms); false throws
    /// LoadCancelled.
    ReaderChannel(ChildProcess& child, std::function<bool()> keepGoing);

    /// The next whole message; none once stdout ends or stops making sense (the caller then
    /// asks the child how it ended).
    std::optional<ReaderMessage> next();
    /// Reads stderr to its end (the child is exiting), so that the child cannot block on it.
    void drainStderr();
    std::string lastStderrLine() const;
    /// False once stdout has ended (the child closed it or died).
    bool stdoutOpen() const { return m_stdoutOpen; }

private:
    ChildProcess& m_child;
    std::function<bool()> m_keepGoing;
    std::string m_ahead;   // stdout bytes read beyond the last message
    std::string m_stderr;  // the last few kB
    bool m_stdoutOpen = true;
    bool m_stderrOpen = true;

    std::size_t readSome(std::byte* target, std::size_t size);
    bool readAhead(std::size_t atLeast);
    void takeStderr();
};

}  // namespace voxscope::core
