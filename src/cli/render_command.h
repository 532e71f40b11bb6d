#pragma once

#include <string>

#include "cli/render_options.h"

namespace voxscope::cli {

/// `voxscope render FILE -o OUT.png [options]`. Throws core::InputError on bad input.
void runRender(const RenderOptions& options, const std::string& outputPng);

}  // namespace voxscope::cli
