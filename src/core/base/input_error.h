#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace voxscope::core {

/// Bad input from outside the program: a file, a command-line value, a user entry.
/// The message names the source, what was expected and what was found. It is caught only where
/// the work started: the CLI's main (one stderr line, exit 1) or the UI action (a message box).
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Text from an input quoted for a message: in single quotes, cut after 48 bytes (ending
/// "..."), and every byte that is not printable ASCII written as \xNN, so that a binary file's
/// bytes ('\x89PNG\x0d\x0a...') never reach a terminal or a message box as mojibake.
std::string quoteFound(std::string_view text);

/// Throws the InputErrors of one input, all in the form "SOURCE: WHERE: expected X, found Y"
/// (WHERE may be empty), so every loader reports which file, what was expected, what was found.
class InputErrorSource {
public:
    explicit InputErrorSource(std::string_view source) : m_source(source) {}

    [[noreturn]] void fail(std::string_view where, std::string_view expected,
                           std::string_view found) const {
        std::string message = m_source + ": ";
        if (!where.empty()) {
            message.append(where).append(": ");
        }
        message.append("expected ").append(expected).append(", found ").append(found);
        throw InputError(message);
    }

private:
    std::string m_source;
};

}  // namespace voxscope::core
