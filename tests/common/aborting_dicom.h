#pragma once

// A DICOM file that makes Debian's GDCM 3.0 abort: a single-frame RT Dose image without
// NumberOfFrames (0028,0008), as some planning systems write them. GDCM's spacing helper reads
// the frames' offsets (GridFrameOffsetVector) and asks for NumberOfFrames through
// gdcm::Attribute, whose assert() on the element's tag fails when it is missing: SIGABRT.
#include <string>

#include "dicom_writer.h"

namespace voxscope::test {

inline std::string rtDoseWithoutNumberOfFrames() {
    using detail::putElement;
    using detail::us;
    const std::string sopClass = "1.2.840.10008.5.1.4.1.1.481.2";  // RT Dose Storage
    const std::string instance = "1.2.826.0.1.3680043.2.1125.7.1";
    std::string out = detail::preambleAndMeta(sopClass, instance);
    putElement(out, 0x0008, 0x0016, "UI", sopClass);
    putElement(out, 0x0008, 0x0018, "UI", instance);
    putElement(out, 0x0008, 0x0060, "CS", "RTDOSE");
    putElement(out, 0x0020, 0x000d, "UI", "1.2.826.0.1.3680043.2.1125.7.2");
    putElement(out, 0x0020, 0x000e, "UI", "1.2.826.0.1.3680043.2.1125.7.3");
    putElement(out, 0x0020, 0x0032, "DS", "0\\0\\0");
    putElement(out, 0x0020, 0x0037, "DS", "1\\0\\0\\0\\1\\0");
    putElement(out, 0x0028, 0x0002, "US", us(1));
    putElement(out, 0x0028, 0x0004, "CS", "MONOCHROME2");
    putElement(out, 0x0028, 0x0010, "US", us(2));
    putElement(out, 0x0028, 0x0011, "US", us(2));
    putElement(out, 0x0028, 0x0030, "DS", "1\\1");
    putElement(out, 0x0028, 0x0100, "US", us(16));
    putElement(out, 0x0028, 0x0101, "US", us(16));
    putElement(out, 0x0028, 0x0102, "US", us(15));
    putElement(out, 0x0028, 0x0103, "US", us(0));
    putElement(out, 0x3004, 0x000c, "DS", "0");  // GridFrameOffsetVector: the one frame at 0 mm
    putElement(out, 0x7fe0, 0x0010, "OW", std::string("\1\0\2\0\3\0\4\0", 8));
    return out;
}

}  // namespace voxscope::test
