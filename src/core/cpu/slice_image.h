#pragma once

#include <vector>

#include "core/base/image.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/value_domain.h"
#include "core/volume/volume.h"
#include "core/volume/volume_slice.h"

namespace voxscope::core {

/// Grey through the window (of data values: the volume's units applied), or, with a transfer
/// function, its colour at each value with its entries over `domain` (raw stored values: the
/// function's range, see domainForDataRange); opaque; black outside the volume.
Image sliceImage(const Volume& volume, const SlicePlane& plane, const std::vector<float>& stored,
                 WindowLevel window);
Image sliceImage(const Volume& volume, const SlicePlane& plane, const std::vector<float>& stored,
                 const TransferFunction& function, ValueDomain domain);

}  // namespace voxscope::core
