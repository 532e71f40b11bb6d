#pragma once

// A child process started by posix_spawn (never fork without exec: the application is
// multithreaded), its stdout and stderr on pipes, stdin /dev/null.
#include <sys/types.h>

#include <string>
#include <vector>

namespace voxscope::core {

/// How a child ended.
struct ChildExit {
    int status = 0;  // the exit status when signal == 0
    int signal = 0;  // the signal that killed it, 0 if it exited
};

class ChildProcess {
public:
    /// Starts program with argv (argv[0] included); fd3, unless -1, becomes the child's fd 3.
    /// Throws std::system_error when the pipes or the process cannot be made.
    ChildProcess(const std::string& program, const std::vector<std::string>& argv, int fd3 = -1);
    /// Kills the child if it still runs, and reaps it, so no zombie outlives this object.
    ~ChildProcess();
    ChildProcess(ChildProcess&& other) noexcept;
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;
    ChildProcess& operator=(ChildProcess&&) = delete;

    int stdoutFd() const { return m_out; }
    int stderrFd() const { return m_err; }

    /// Waits for the child to end (close the pipes first if it may be blocked writing).
    ChildExit wait();
    /// SIGKILL, then wait.
    ChildExit kill();

private:
    pid_t m_pid = -1;
    int m_out = -1;  // the read ends, close-on-exec
    int m_err = -1;
    void closePipes();
};

}  // namespace voxscope::core
