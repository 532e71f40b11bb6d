#pragma once

#include <ostream>
#include <string>

namespace voxscope::cli {

/// `voxscope info SOURCE`: one JSON object on `out` describing the volume (contracts section 4).
/// Throws core::InputError when the source cannot be opened.
void runInfo(const std::string& source, std::ostream& out, const std::string& seriesUid = {});

}  // namespace voxscope::cli
