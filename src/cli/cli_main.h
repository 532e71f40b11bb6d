#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <ostream>
#include <span>
#include <string>

namespace voxscope::cli {

/// The desktop application as the command line knows it: the options it declares on the
/// top level (beside the commands, so that one parser and one --help cover both) and how it
/// starts once they are parsed and no command was given. Its own layers live elsewhere (app/).
struct ApplicationEntry {
    std::function<void(CLI::App&)> declareOptions;
    std::function<int()> start;  // returns the exit status
};

/// Runs the command line (contracts section 4) on the arguments after the program name: a
/// command (info, render, bench, slice), --help or --version, or, with `application` and no
/// command, the application. Returns the exit status: 0 on success, 1 on any user-facing
/// error, which it reports as one line on `err`. Never throws.
int runCli(std::span<const std::string> args, std::ostream& out, std::ostream& err,
           const ApplicationEntry* application = nullptr);

}  // namespace voxscope::cli
