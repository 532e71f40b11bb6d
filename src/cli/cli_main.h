#pragma once

#include <ostream>
#include <span>
#include <string>

namespace voxscope::cli {

/// Runs the command line (contracts section 4) on the arguments after the program name.
/// Returns the exit status: 0 on success, 1 on any user-facing error, which it reports as one
/// line on `err`. Never throws.
int runCli(std::span<const std::string> args, std::ostream& out, std::ostream& err);

}  // namespace voxscope::cli
