#pragma once

// A DICOM writer for the pixel module's corners (PS3.3 C.7.6.3, PS3.5 8 and A): any Bits
// Allocated (1, 8, 16, 32), Bits Stored and High Bit, signed or not, in explicit or implicit VR
// little endian, explicit VR big endian or deflated explicit VR little endian, with an RT Dose's
// DoseGridScaling. Written by hand, as dicom_writer.h, so that the input does not come from the
// libraries that read it.
#include <zlib.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "dicom_writer.h"

namespace voxscope::test {

inline constexpr std::string_view kExplicitLittle = "1.2.840.10008.1.2.1";
inline constexpr std::string_view kImplicitLittle = "1.2.840.10008.1.2";
inline constexpr std::string_view kExplicitBig = "1.2.840.10008.1.2.2";
inline constexpr std::string_view kDeflatedLittle = "1.2.840.10008.1.2.1.99";

struct DicomPixels {
    std::string transferSyntax{kExplicitLittle};
    std::string modality = "CT";
    int bitsAllocated = 16;
    int bitsStored = 16;
    int highBit = 15;
    bool isSigned = false;
    int columns = 0;
    int rows = 0;
    std::optional<double> slope;      // RescaleSlope, with RescaleIntercept
    double intercept = 0.0;           // written when slope is
    std::optional<double> doseScale;  // DoseGridScaling (3004,000E), RT Dose only
    // Rows x columns pixel cells, row by row: the low bitsAllocated bits of each are written as
    // they are (bits above High Bit included), so a test chooses what the unused bits hold.
    std::vector<std::uint32_t> cells;
};

namespace detail {

class DataSetWriter {
public:
    DataSetWriter(bool bigEndian, bool implicit) : m_big(bigEndian), m_implicit(implicit) {}

    void put(std::uint64_t value, int bytes) {
        for (int i = 0; i < bytes; ++i) {
            const int shift = 8 * (m_big ? bytes - 1 - i : i);
            m_out.push_back(char((value >> shift) & 0xff));
        }
    }

    void element(std::uint16_t group, std::uint16_t elem, std::string_view vr, std::string value) {
        if (value.size() % 2 != 0) {
            value.push_back(vr == "UI" || vr == "OB" ? '\0' : ' ');
        }
        put(group, 2);
        put(elem, 2);
        if (m_implicit) {
            put(value.size(), 4);
        } else if (vr == "OB" || vr == "OW") {
            m_out += vr;
            put(0, 2);
            put(value.size(), 4);
        } else {
            m_out += vr;
            put(value.size(), 2);
        }
        m_out += value;
    }

    void unsignedShort(std::uint16_t group, std::uint16_t elem, std::uint16_t value) {
        DataSetWriter bytes(m_big, m_implicit);
        bytes.put(value, 2);
        element(group, elem, "US", bytes.take());
    }

    std::string take() { return std::move(m_out); }

private:
    bool m_big;
    bool m_implicit;
    std::string m_out;
};

// The pixel cells as PS3.5 8.1.1 packs them: whole cells in the transfer syntax's byte order;
// one-bit cells eight a byte, the first pixel in the lowest bit.
inline std::string pixelBytes(const DicomPixels& image, bool bigEndian) {
    std::string out;
    if (image.bitsAllocated == 1) {
        out.assign((image.cells.size() + 7) / 8, '\0');
        for (std::size_t i = 0; i < image.cells.size(); ++i) {
            if (image.cells[i] & 1u) {
                out[i / 8] = char(out[i / 8] | (1 << (i % 8)));
            }
        }
        return out;
    }
    DataSetWriter cells(bigEndian, false);
    for (const std::uint32_t cell : image.cells) {
        cells.put(cell, image.bitsAllocated / 8);
    }
    return cells.take();
}

// Raw deflate (RFC 1951, no zlib header), as PS3.5 A.5 wants the data set.
inline std::string deflated(const std::string& bytes) {
    z_stream z{};
    if (deflateInit2(&z, 6, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) {
        throw std::runtime_error("deflateInit2");
    }
    std::string out(deflateBound(&z, uLong(bytes.size())), '\0');
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data()));
    z.avail_in = uInt(bytes.size());
    z.next_out = reinterpret_cast<Bytef*>(out.data());
    z.avail_out = uInt(out.size());
    const int status = deflate(&z, Z_FINISH);
    out.resize(z.total_out);
    deflateEnd(&z);
    if (status != Z_STREAM_END) {
        throw std::runtime_error("deflate");
    }
    return out;
}

}  // namespace detail

/// The whole file: preamble, DICM, file meta group (always explicit VR little endian), data set.
inline std::string dicomPixelFile(const DicomPixels& image) {
    const bool rtDose = image.modality == "RTDOSE";
    const std::string sopClass =
        rtDose ? "1.2.840.10008.5.1.4.1.1.481.2" : "1.2.840.10008.5.1.4.1.1.2";
    const std::string instanceUid = "1.2.826.0.1.3680043.2.1125.7.1";
    std::string meta;
    detail::putElement(meta, 0x0002, 0x0001, "OB", std::string("\0\1", 2));
    detail::putElement(meta, 0x0002, 0x0002, "UI", sopClass);
    detail::putElement(meta, 0x0002, 0x0003, "UI", instanceUid);
    detail::putElement(meta, 0x0002, 0x0010, "UI", image.transferSyntax);
    std::string out(128, '\0');
    out += "DICM";
    std::string length;
    detail::putLittle(length, meta.size(), 4);
    detail::putElement(out, 0x0002, 0x0000, "UL", length);
    out += meta;

    const bool big = image.transferSyntax == kExplicitBig;
    detail::DataSetWriter set(big, image.transferSyntax == kImplicitLittle);
    set.element(0x0008, 0x0016, "UI", sopClass);
    set.element(0x0008, 0x0018, "UI", instanceUid);
    set.element(0x0008, 0x0060, "CS", image.modality);
    set.element(0x0020, 0x000d, "UI", "1.2.826.0.1.3680043.2.1125.7.8");
    set.element(0x0020, 0x000e, "UI", "1.2.826.0.1.3680043.2.1125.7.9");
    set.element(0x0020, 0x0032, "DS", detail::ds({0, 0, 0}));
    set.element(0x0020, 0x0037, "DS", detail::ds({1, 0, 0, 0, 1, 0}));
    set.unsignedShort(0x0028, 0x0002, 1);
    set.element(0x0028, 0x0004, "CS", "MONOCHROME2");
    set.unsignedShort(0x0028, 0x0010, std::uint16_t(image.rows));
    set.unsignedShort(0x0028, 0x0011, std::uint16_t(image.columns));
    set.element(0x0028, 0x0030, "DS", detail::ds({1, 1}));
    set.unsignedShort(0x0028, 0x0100, std::uint16_t(image.bitsAllocated));
    set.unsignedShort(0x0028, 0x0101, std::uint16_t(image.bitsStored));
    set.unsignedShort(0x0028, 0x0102, std::uint16_t(image.highBit));
    set.unsignedShort(0x0028, 0x0103, image.isSigned ? 1 : 0);
    if (image.slope) {
        set.element(0x0028, 0x1052, "DS", detail::ds({image.intercept}));
        set.element(0x0028, 0x1053, "DS", detail::ds({*image.slope}));
    }
    if (image.doseScale) {
        set.element(0x3004, 0x0002, "CS", "GY");
        set.element(0x3004, 0x000e, "DS", detail::ds({*image.doseScale}));
    }
    set.element(0x7fe0, 0x0010, image.bitsAllocated > 8 ? "OW" : "OB",
                detail::pixelBytes(image, big));
    const std::string dataSet = set.take();
    return out + (image.transferSyntax == kDeflatedLittle ? detail::deflated(dataSet) : dataSet);
}

}  // namespace voxscope::test
