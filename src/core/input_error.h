#pragma once

#include <stdexcept>

namespace voxscope::core {

/// Bad input from outside the program: a file, a command-line value, a user entry.
/// The message names the source, what was expected and what was found. It is caught only where
/// the work started: the CLI's main (one stderr line, exit 1) or the UI action (a message box).
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace voxscope::core
