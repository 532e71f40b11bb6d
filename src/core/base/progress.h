#pragma once

#include <functional>

#include "core/base/input_error.h"

namespace voxscope::core {

/// Called with the fraction of a long pass done so far (0 to 1); when it returns false the
/// pass stops and throws LoadCancelled.
using LoadProgress = std::function<bool(double fraction)>;

/// The user cancelled a load: not an error to report.
class LoadCancelled : public InputError {
public:
    LoadCancelled() : InputError("loading cancelled") {}
};

}  // namespace voxscope::core
