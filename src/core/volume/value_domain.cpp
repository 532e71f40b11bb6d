#include "core/volume/value_domain.h"

#include <charconv>
#include <string>

#include "core/base/input_error.h"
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

DataRange dataRangeOf(ValueDomain domain, const DataUnits& units) {
    return {units.value(domain.low), units.value(domain.high)};
}

ValueDomain domainForDataRange(DataRange range, const DataUnits& units) {
    const auto stored = [&](double value) { return float((value - units.offset) / units.scale); };
    return {stored(range.low), stored(range.high)};
}

TransferRangeChoice parseTransferRange(std::string_view text) {
    if (text.empty()) {
        return {};
    }
    if (text == "file") {
        return {true, std::nullopt};
    }
    const auto parse = [](std::string_view part, double& value) {
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
        return ec == std::errc() && end == part.data() + part.size() && std::isfinite(value);
    };
    const std::size_t comma = text.find(',');
    DataRange range;
    if (comma == std::string_view::npos || !parse(text.substr(0, comma), range.low) ||
        !parse(text.substr(comma + 1), range.high) || !(range.low < range.high)) {
        throw InputError("--tf-range: expected file, or LO,HI in data units with LO < HI, found '" +
                         std::string(text) + "'");
    }
    return {false, range};
}

}  // namespace voxscope::core
