#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>

#include "core/io/transfer_look.h"

namespace voxscope::cli {

/// Declares --tf, --preset and --tf-range on a command, for render, bench, slice and the
/// application alike, so that their names and help are written once; core::resolveLook reads
/// what they hold. `withoutTf` says, for the help, what the command shows without --tf.
void addLookOptions(CLI::App& command, std::string& transferFunction, std::string& preset,
                    std::string& transferRange, std::string_view withoutTf);
void addLookOptions(CLI::App& command, core::LookOptions& look, std::string_view withoutTf);

}  // namespace voxscope::cli
