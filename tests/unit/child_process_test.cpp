// The child process and the parent's end of its pipes (core/io/child_process.h,
// core/io/reader_channel.h), on /bin/sh scripts whose behaviour is known.
#include "core/io/child_process.h"

#include <gtest/gtest.h>

#include <csignal>

#include "core/base/progress.h"
#include "core/io/reader_channel.h"

namespace voxscope::core {
namespace {

ChildProcess shell(const std::string& script) {
    return ChildProcess("/bin/sh", {"sh", "-c", script});
}

TEST(ChildProcess, ReportsTheExitStatusOrTheSignal) {
    EXPECT_EQ(shell("exit 3").wait().status, 3);
    EXPECT_EQ(shell("exit 3").wait().signal, 0);
    EXPECT_EQ(shell("kill -ABRT $$").wait().signal, SIGABRT);
    EXPECT_EQ(shell("sleep 30").kill().signal, SIGKILL);
}

TEST(ChildProcess, AProgramThatIsNotThereIsAnError) {
    EXPECT_THROW(ChildProcess("/nonexistent/voxscope-read", {"voxscope-read"}), std::system_error);
}

TEST(ReaderChannel, ReadsFramedMessagesAndTheLastLineOfStderr) {
    ChildProcess child = shell(
        "printf 'progress 3\\n0.5' ; printf 'first\\nlast words\\n' >&2; "
        "printf 'refused 5\\nno.\\n!'");
    ReaderChannel channel(child, [] { return true; });
    const auto progress = channel.next();
    ASSERT_TRUE(progress);
    EXPECT_EQ(progress->kind, "progress");
    EXPECT_EQ(progress->payload, "0.5");
    const auto refused = channel.next();
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->kind, "refused");
    EXPECT_EQ(refused->payload, "no.\n!");  // the length frames it, whatever bytes it holds
    EXPECT_FALSE(channel.next());
    channel.drainStderr();
    EXPECT_EQ(channel.lastStderrLine(), "last words");
    EXPECT_EQ(child.wait().status, 0);
}

TEST(ReaderChannel, AMessageCutShortIsNone) {
    ChildProcess child = shell("printf 'volume 100\\nonly a few bytes'");
    ReaderChannel channel(child, [] { return true; });
    EXPECT_FALSE(channel.next());
    EXPECT_FALSE(channel.stdoutOpen());
}

// A child silent inside a long call (here sleep; in the reader, a library reading a big file)
// is cancelled at the third poll without an answer, not when it next speaks.
TEST(ReaderChannel, ACancelStopsASilentChildAtThePollThatAsks) {
    ChildProcess child = shell("sleep 30");
    int asked = 0;
    ReaderChannel channel(child, [&] { return ++asked < 3; });
    EXPECT_THROW(channel.next(), LoadCancelled);
    EXPECT_EQ(asked, 3);
    EXPECT_EQ(child.kill().signal, SIGKILL);  // still sleeping: what the reader's caller kills
}

}  // namespace
}  // namespace voxscope::core
