#pragma once

// The command line run in-process, as the CLI tests call it: its exit status and what it
// wrote on stdout and stderr.
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_main.h"

namespace voxscope::test {

struct CliRun {
    int status;
    std::string out;
    std::string err;
};

inline CliRun runCommandLine(const std::vector<std::string>& args) {
    std::ostringstream out, err;
    const int status = cli::runCli(args, out, err);
    return {status, out.str(), err.str()};
}

}  // namespace voxscope::test
