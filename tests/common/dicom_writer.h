#pragma once

// A minimal DICOM writer for tests: one 16-bit greyscale image a file, explicit VR little
// endian, with the tags a series reader needs (UIDs, position, orientation, spacing, rescale).
// Written by hand on purpose: the files are the test's input, so they should not come from the
// library that reads them.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <glm/vec3.hpp>
#include <initializer_list>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace voxscope::test {

struct DicomImage {
    std::string seriesUid = "1.2.826.0.1.3680043.2.1125.1";
    std::string instanceUid = "1.2.826.0.1.3680043.2.1125.1.1";
    std::string modality = "CT";
    std::string description = "test series";
    glm::dvec3 position{0.0};  // ImagePositionPatient: the first pixel's centre, mm, LPS
    glm::dvec3 rowDirection{1.0, 0.0, 0.0};     // along a row (column index grows)
    glm::dvec3 columnDirection{0.0, 1.0, 0.0};  // down a column (row index grows)
    double columnSpacing = 1.0;                 // mm between neighbouring columns
    double rowSpacing = 1.0;                    // mm between neighbouring rows
    double sliceThickness = 1.0;
    double spacingBetweenSlices = 0.0;  // written only when positive
    double intercept = 0.0;
    double slope = 1.0;
    bool isSigned = false;
    int columns = 0;
    int rows = 0;
    std::vector<std::uint16_t> pixels;  // frames x rows x columns, row by row; as stored
    // Multi-frame: NumberOfFrames when over 1; the SOP class instead of CT's or MR's; RT Dose's
    // GridFrameOffsetVector (PS3.3 C.8.8.3.2) when given; Enhanced functional groups (PS3.3
    // C.7.6.16) when framePositions is given: orientation and pixel spacing shared, one
    // position a frame, and no ImagePositionPatient, ImageOrientationPatient or PixelSpacing
    // at the top level.
    int frames = 1;
    std::string sopClass;
    std::vector<double> gridFrameOffsets;
    std::vector<glm::dvec3> framePositions;
    // NM (PS3.3 C.8.4.10): ImagePositionPatient and ImageOrientationPatient only inside
    // DetectorInformationSequence.
    bool detectorGeometry = false;
};

namespace detail {

inline void putLittle(std::string& out, std::uint64_t value, int bytes) {
    for (int i = 0; i < bytes; ++i) {
        out.push_back(char((value >> (8 * i)) & 0xff));
    }
}

// One element; VRs with a 4-byte length (OB, OW, SQ) get the two reserved bytes.
inline void putElement(std::string& out, std::uint16_t group, std::uint16_t element,
                       std::string_view vr, std::string value) {
    if (value.size() % 2 != 0) {
        value.push_back(vr == "UI" || vr == "OB" ? '\0' : ' ');  // values have even length
    }
    putLittle(out, group, 2);
    putLittle(out, element, 2);
    out += vr;
    if (vr == "OB" || vr == "OW" || vr == "SQ") {
        putLittle(out, 0, 2);
        putLittle(out, value.size(), 4);
    } else {
        putLittle(out, value.size(), 2);
    }
    out += value;
}

inline std::string us(std::uint16_t value) {
    std::string bytes;
    putLittle(bytes, value, 2);
    return bytes;
}

inline std::string ds(const std::vector<double>& values) {
    std::ostringstream text;
    text.precision(10);
    const char* separator = "";
    for (double value : values) {
        text << separator << value;
        separator = "\\";
    }
    return text.str();
}

// A sequence of one item a string of elements, each with its explicit length.
inline std::string sequence(std::initializer_list<std::string> items) {
    std::string out;
    for (const std::string& item : items) {
        putLittle(out, 0xfffe, 2);
        putLittle(out, 0xe000, 2);
        putLittle(out, item.size(), 4);
        out += item;
    }
    return out;
}

inline std::string element(std::uint16_t group, std::uint16_t number, std::string_view vr,
                           std::string value) {
    std::string out;
    putElement(out, group, number, vr, std::move(value));
    return out;
}

// Shared: PixelMeasuresSequence and PlaneOrientationSequence; per frame: PlanePositionSequence.
inline void putFunctionalGroups(std::string& out, const DicomImage& image) {
    const glm::dvec3 r = image.rowDirection;
    const glm::dvec3 c = image.columnDirection;
    const std::string measures = element(
        0x0028, 0x9110, "SQ",
        sequence({element(0x0028, 0x0030, "DS", ds({image.rowSpacing, image.columnSpacing}))}));
    const std::string orientation =
        element(0x0020, 0x9116, "SQ",
                sequence({element(0x0020, 0x0037, "DS", ds({r.x, r.y, r.z, c.x, c.y, c.z}))}));
    putElement(out, 0x5200, 0x9229, "SQ", sequence({orientation + measures}));
    std::string perFrame;
    for (const glm::dvec3& p : image.framePositions) {
        perFrame += sequence({element(
            0x0020, 0x9113, "SQ", sequence({element(0x0020, 0x0032, "DS", ds({p.x, p.y, p.z}))}))});
    }
    putElement(out, 0x5200, 0x9230, "SQ", perFrame);
}

// The 128-byte preamble, "DICM" and the file meta group, for explicit VR little endian.
inline std::string preambleAndMeta(const std::string& sopClass, const std::string& instanceUid) {
    std::string meta;
    putElement(meta, 0x0002, 0x0001, "OB", std::string("\0\1", 2));
    putElement(meta, 0x0002, 0x0002, "UI", sopClass);
    putElement(meta, 0x0002, 0x0003, "UI", instanceUid);
    putElement(meta, 0x0002, 0x0010, "UI", "1.2.840.10008.1.2.1");  // explicit VR little endian
    std::string out(128, '\0');
    out += "DICM";
    std::string length;
    putLittle(length, meta.size(), 4);
    putElement(out, 0x0002, 0x0000, "UL", length);
    return out + meta;
}

}  // namespace detail

/// The whole file: preamble, DICM, file meta group, data set.
inline std::string dicomFile(const DicomImage& image) {
    using detail::ds;
    using detail::putElement;
    using detail::us;
    const std::string sopClass = !image.sopClass.empty()  ? image.sopClass
                                 : image.modality == "MR" ? "1.2.840.10008.5.1.4.1.1.4"
                                                          : "1.2.840.10008.5.1.4.1.1.2";
    std::string out = detail::preambleAndMeta(sopClass, image.instanceUid);

    const glm::dvec3 r = image.rowDirection;
    const glm::dvec3 c = image.columnDirection;
    const glm::dvec3 p = image.position;
    putElement(out, 0x0008, 0x0016, "UI", sopClass);
    putElement(out, 0x0008, 0x0018, "UI", image.instanceUid);
    putElement(out, 0x0008, 0x0060, "CS", image.modality);
    putElement(out, 0x0008, 0x103e, "LO", image.description);
    putElement(out, 0x0018, 0x0050, "DS", ds({image.sliceThickness}));
    if (image.spacingBetweenSlices > 0) {
        putElement(out, 0x0018, 0x0088, "DS", ds({image.spacingBetweenSlices}));
    }
    putElement(out, 0x0020, 0x000d, "UI", "1.2.826.0.1.3680043.2.1125.9");
    putElement(out, 0x0020, 0x000e, "UI", image.seriesUid);
    const bool enhanced = !image.framePositions.empty();
    if (!enhanced && !image.detectorGeometry) {
        putElement(out, 0x0020, 0x0032, "DS", ds({p.x, p.y, p.z}));
        putElement(out, 0x0020, 0x0037, "DS", ds({r.x, r.y, r.z, c.x, c.y, c.z}));
    }
    putElement(out, 0x0028, 0x0002, "US", us(1));
    putElement(out, 0x0028, 0x0004, "CS", "MONOCHROME2");
    if (image.frames > 1) {
        putElement(out, 0x0028, 0x0008, "IS", std::to_string(image.frames));
    }
    putElement(out, 0x0028, 0x0010, "US", us(std::uint16_t(image.rows)));
    putElement(out, 0x0028, 0x0011, "US", us(std::uint16_t(image.columns)));
    if (!enhanced) {
        putElement(out, 0x0028, 0x0030, "DS", ds({image.rowSpacing, image.columnSpacing}));
    }
    putElement(out, 0x0028, 0x0100, "US", us(16));
    putElement(out, 0x0028, 0x0101, "US", us(16));
    putElement(out, 0x0028, 0x0102, "US", us(15));
    putElement(out, 0x0028, 0x0103, "US", us(image.isSigned ? 1 : 0));
    putElement(out, 0x0028, 0x1052, "DS", ds({image.intercept}));
    putElement(out, 0x0028, 0x1053, "DS", ds({image.slope}));
    if (image.detectorGeometry) {
        putElement(out, 0x0054, 0x0022, "SQ",
                   detail::sequence({detail::element(0x0020, 0x0032, "DS", ds({p.x, p.y, p.z})) +
                                     detail::element(0x0020, 0x0037, "DS",
                                                     ds({r.x, r.y, r.z, c.x, c.y, c.z}))}));
    }
    if (!image.gridFrameOffsets.empty()) {
        putElement(out, 0x3004, 0x000c, "DS", ds(image.gridFrameOffsets));
    }
    if (enhanced) {
        detail::putFunctionalGroups(out, image);
    }
    std::string pixels;
    for (std::uint16_t value : image.pixels) {
        detail::putLittle(pixels, value, 2);
    }
    putElement(out, 0x7fe0, 0x0010, "OW", pixels);
    return out;
}

inline void writeDicomFile(const std::filesystem::path& path, const DicomImage& image) {
    const std::string bytes = dicomFile(image);
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(bytes.size()));
}

}  // namespace voxscope::test
