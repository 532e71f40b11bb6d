#include "core/transfer/value_domain.h"

#include "core/volume/volume.h"

namespace voxscope::core {

ValueDomain defaultValueDomain(const Volume& volume) {
    // Section 2's 8-bit rule (entry i is value i) is the raw files' and phantoms'; a medical
    // file's volume covers its own [min, max] whatever its storage (section 5), so one scan
    // stored in 8 or 16 bits gets the same picture.
    if (volume.type() == VoxelType::UInt8 && !volume.patient()) {
        return {0.0f, 255.0f};
    }
    const ValueRange range = volume.valueRange();
    const float low = range.min;
    const float high = range.max > range.min ? float(range.max) : low + 1.0f;
    return {low, high};
}

}  // namespace voxscope::core
