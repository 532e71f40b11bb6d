#include "core/io/child_process.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>
#include <utility>

extern char** environ;

namespace voxscope::core {

namespace {

[[noreturn]] void throwErrno(int error, const char* what) {
    throw std::system_error(error, std::generic_category(), what);
}

// Close-on-exec, so that a child spawned by another thread at the same time inherits neither.
void makePipe(int fds[2]) {
    if (pipe2(fds, O_CLOEXEC) != 0) {
        throwErrno(errno, "pipe2");
    }
}

}  // namespace

ChildProcess::ChildProcess(const std::string& program, const std::vector<std::string>& argv,
                           int fd3) {
    int out[2];
    int err[2];
    makePipe(out);
    try {
        makePipe(err);
    } catch (...) {
        ::close(out[0]);
        ::close(out[1]);
        throw;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_adddup2(&actions, err[1], 2);
    if (fd3 >= 0) {
        posix_spawn_file_actions_adddup2(&actions, fd3, 3);
    }
    std::vector<char*> args;
    for (const std::string& arg : argv) {
        args.push_back(const_cast<char*>(arg.c_str()));
    }
    args.push_back(nullptr);
    const int spawned =
        posix_spawn(&m_pid, program.c_str(), &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(out[1]);
    ::close(err[1]);
    m_out = out[0];
    m_err = err[0];
    if (spawned != 0) {
        m_pid = -1;
        closePipes();
        throwErrno(spawned, program.c_str());
    }
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept
    : m_pid(std::exchange(other.m_pid, -1)),
      m_out(std::exchange(other.m_out, -1)),
      m_err(std::exchange(other.m_err, -1)) {}

ChildProcess::~ChildProcess() {
    if (m_pid > 0) {
        kill();
    }
    closePipes();
}

void ChildProcess::closePipes() {
    for (int* fd : {&m_out, &m_err}) {
        if (*fd >= 0) {
            ::close(*fd);
            *fd = -1;
        }
    }
}

ChildExit ChildProcess::wait() {
    int status = 0;
    while (waitpid(m_pid, &status, 0) < 0 && errno == EINTR) {
    }
    m_pid = -1;
    if (WIFSIGNALED(status)) {
        return {0, WTERMSIG(status)};
    }
    return {WEXITSTATUS(status), 0};
}

ChildExit ChildProcess::kill() {
    ::kill(m_pid, SIGKILL);
    closePipes();
    return wait();
}

}  // namespace voxscope::core
