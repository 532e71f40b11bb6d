#include "core/transfer/value_domain.h"

#include "core/volume/volume.h"

namespace voxscope::core {

ValueDomain defaultValueDomain(const Volume& volume) {
    if (volume.type() == VoxelType::UInt8) {
        return {0.0f, 255.0f};
    }
    const ValueRange range = volume.valueRange();
    const float low = range.min;
    const float high = range.max > range.min ? float(range.max) : low + 1.0f;
    return {low, high};
}

}  // namespace voxscope::core
