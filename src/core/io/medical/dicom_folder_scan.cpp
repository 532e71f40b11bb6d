#include "core/io/medical/dicom_folder_scan.h"

#include <dcmtk/config/osconfig.h>  // first, as DCMTK requires
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/oflog/oflog.h>

#include <algorithm>
#include <cctype>
#include <glm/geometric.hpp>
#include <optional>
#include <sstream>

namespace voxscope::core::medical {

namespace {

// Values longer than this stay in the file until asked for, and parsing stops at the pixel
// data: a header costs its own bytes whatever lengths its elements claim (a wrong explicit VR
// can make a 4 KB file claim a gigabyte).
constexpr Uint32 kMaxLoadedValue = 4096;

std::vector<double> numbers(const OFString& text) {
    std::vector<double> values;
    std::istringstream in(text.c_str());
    for (std::string field; std::getline(in, field, '\\');) {
        try {
            values.push_back(std::stod(field));
        } catch (const std::exception&) {
            return {};
        }
    }
    return values;
}

OFString textOf(DcmItem& item, const DcmTagKey& tag) {
    OFString value;
    item.findAndGetOFStringArray(tag, value);
    return value;
}

// A positive single number, else 0.
double positiveNumber(const OFString& text) {
    const std::vector<double> values = numbers(text);
    return values.size() == 1 && values[0] > 0 ? values[0] : 0.0;
}

std::optional<std::vector<double>> cosinesIn(DcmItem& item) {
    const std::vector<double> cosines = numbers(textOf(item, DCM_ImageOrientationPatient));
    return cosines.size() == 6 ? std::optional(cosines) : std::nullopt;
}

// The first item of a sequence inside item, or null.
DcmItem* firstItem(DcmItem& item, const DcmTagKey& sequence) {
    DcmItem* first = nullptr;
    return item.findAndGetSequenceItem(sequence, first, 0).good() ? first : nullptr;
}

void setOrientation(DicomSlice& slice, const std::vector<double>& cosines) {
    slice.rowDirection = {cosines[0], cosines[1], cosines[2]};
    slice.columnDirection = {cosines[3], cosines[4], cosines[5]};
}

// Orientation and pixel measures of a functional groups item (PS3.3 C.7.6.16.2.1, .2.4).
void applyPlaneGroups(DcmItem& groups, DicomSlice& slice) {
    if (DcmItem* plane = firstItem(groups, DCM_PlaneOrientationSequence)) {
        if (const auto cosines = cosinesIn(*plane)) {
            setOrientation(slice, *cosines);
        }
    }
    if (DcmItem* measures = firstItem(groups, DCM_PixelMeasuresSequence)) {
        const std::vector<double> spacing = numbers(textOf(*measures, DCM_PixelSpacing));
        if (spacing.size() == 2 && spacing[0] > 0 && spacing[1] > 0) {
            slice.pixelSpacing = {spacing[1], spacing[0]};
        }
    }
}

// Enhanced CT/MR: one PlanePositionSequence a frame (PS3.3 C.7.6.16.2.3).
std::vector<glm::dvec3> enhancedFramePositions(DcmDataset& data, DicomSlice& slice, long frames) {
    DcmSequenceOfItems* perFrame = nullptr;
    if (data.findAndGetSequence(DCM_PerFrameFunctionalGroupsSequence, perFrame).bad() ||
        !perFrame || long(perFrame->card()) != frames) {
        return {};
    }
    if (DcmItem* shared = firstItem(data, DCM_SharedFunctionalGroupsSequence)) {
        applyPlaneGroups(*shared, slice);
    }
    applyPlaneGroups(*perFrame->getItem(0), slice);  // where a frame's groups hold them
    std::vector<glm::dvec3> positions;
    for (unsigned long i = 0; i < perFrame->card(); ++i) {
        DcmItem* plane = firstItem(*perFrame->getItem(i), DCM_PlanePositionSequence);
        const std::vector<double> p =
            plane ? numbers(textOf(*plane, DCM_ImagePositionPatient)) : std::vector<double>();
        if (p.size() != 3) {
            return {};
        }
        positions.push_back({p[0], p[1], p[2]});
    }
    return positions;
}

// Frames offset along the normal from the first: RT Dose's GridFrameOffsetVector (PS3.3
// C.8.8.3.2; relative when its first value is 0, else z coordinates, which the same formula
// takes from the first frame's), NM's frames SpacingBetweenSlices apart (C.8.4.10.1).
std::vector<glm::dvec3> offsetFramePositions(const DicomSlice& slice,
                                             const std::vector<double>& offsets) {
    std::vector<glm::dvec3> positions;
    for (const double offset : offsets) {
        positions.push_back(slice.position + (offset - offsets.front()) * sliceNormal(slice));
    }
    return positions;
}

// Where a multi-frame image's frames lie, from whichever of PS3.3's multi-frame geometries its
// header holds.
void addFrameGeometry(DcmDataset& data, DicomSlice& slice) {
    Sint32 frames = 0;
    if (data.findAndGetSint32(DCM_NumberOfFrames, frames).bad() || frames < 2) {
        return;
    }
    if (std::vector<glm::dvec3> positions = enhancedFramePositions(data, slice, frames);
        !positions.empty()) {
        slice.position = positions.front();
        slice.hasPosition = true;
        slice.framePositions = std::move(positions);
        return;
    }
    if (DcmItem* detector = firstItem(data, DCM_DetectorInformationSequence)) {
        const std::vector<double> p = numbers(textOf(*detector, DCM_ImagePositionPatient));
        const auto cosines = cosinesIn(*detector);
        if (p.size() == 3 && cosines && !slice.hasPosition) {
            slice.position = {p[0], p[1], p[2]};
            slice.hasPosition = true;
            setOrientation(slice, *cosines);
        }
    }
    if (!slice.hasPosition) {
        return;
    }
    std::vector<double> offsets = numbers(textOf(data, DCM_GridFrameOffsetVector));
    if (offsets.empty() && slice.modality == "NM" && slice.spacingBetweenSlices > 0) {
        for (Sint32 k = 0; k < frames; ++k) {
            offsets.push_back(k * slice.spacingBetweenSlices);
        }
    }
    if (long(offsets.size()) == frames) {
        slice.framePositions = offsetFramePositions(slice, offsets);
    }
}

// The header of one image file: not DICOM, or DICOM without an image (a report, a
// presentation state) gives none.
std::optional<DicomSlice> imageHeader(const std::string& file) {
    DcmFileFormat format;
    format.loadFileUntilTag(file.c_str(), EXS_Unknown, EGL_noChange, kMaxLoadedValue,
                            ERM_autoDetect, DCM_PixelData);
    DcmDataset& data = *format.getDataset();
    Uint16 rows = 0;
    Uint16 columns = 0;
    if (data.findAndGetUint16(DCM_Rows, rows).bad()) {
        return std::nullopt;  // a file cut in its header keeps what was read before the cut
    }
    data.findAndGetUint16(DCM_Columns, columns);
    const auto text = [&](const DcmTagKey& tag) { return textOf(data, tag); };
    DicomSlice slice;
    slice.file = file;
    slice.rows = rows;
    slice.columns = columns;
    slice.seriesUid = text(DCM_SeriesInstanceUID).c_str();
    slice.description = text(DCM_SeriesDescription).c_str();
    slice.modality = text(DCM_Modality).c_str();
    const std::vector<double> position = numbers(text(DCM_ImagePositionPatient));
    if (position.size() == 3) {
        slice.position = {position[0], position[1], position[2]};
        slice.hasPosition = true;
    }
    if (const auto cosines = cosinesIn(data)) {
        setOrientation(slice, *cosines);
    }
    const std::vector<double> spacing = numbers(text(DCM_PixelSpacing));
    if (spacing.size() == 2 && spacing[0] > 0 && spacing[1] > 0) {
        slice.pixelSpacing = {spacing[1], spacing[0]};  // DICOM gives row spacing first
    }
    slice.sliceThickness = positiveNumber(text(DCM_SliceThickness));
    slice.spacingBetweenSlices = positiveNumber(text(DCM_SpacingBetweenSlices));
    addFrameGeometry(data, slice);
    return slice;
}

std::vector<DicomSlice> imageHeaders(const std::vector<std::string>& files) {
    std::vector<DicomSlice> slices;
    for (const std::string& file : files) {
        if (std::optional<DicomSlice> slice = imageHeader(file)) {
            slices.push_back(std::move(*slice));
        }
    }
    return slices;
}

bool isDicomDir(const std::filesystem::path& file) {
    std::string name = file.filename().string();
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return char(std::toupper(c)); });
    return name == "DICOMDIR";
}

template <typename Iterator>
std::vector<std::string> filesUnder(const std::filesystem::path& folder,
                                    const InputErrorSource& err) {
    std::vector<std::string> files;
    std::error_code ec;
    for (Iterator it(folder, std::filesystem::directory_options::skip_permission_denied, ec);
         !ec && it != Iterator(); it.increment(ec)) {
        std::error_code unreadable;  // a broken link or a vanished file: left out, not fatal
        if (it->is_regular_file(unreadable)) {
            files.push_back(it->path().string());
        }
    }
    if (ec) {
        err.fail("", "a readable folder", "an error listing it: " + ec.message());
    }
    std::sort(files.begin(), files.end());
    return files;
}

// The folder a file lies in: "." for a bare file name (whose parent_path is empty).
std::filesystem::path folderOf(const std::filesystem::path& file) {
    return file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
}

std::vector<DicomSlice> besideNamedFile(const std::filesystem::path& path,
                                        const InputErrorSource& err) {
    std::vector<DicomSlice> slices = imageHeaders({path.string()});
    if (slices.empty()) {
        err.fail("", "a DICOM image file", "a file without an image DCMTK reads");
    }
    std::vector<std::string> others =
        filesUnder<std::filesystem::directory_iterator>(folderOf(path), err);
    std::error_code ec;
    std::erase_if(others, [&](const std::string& file) {
        return isDicomDir(file) || std::filesystem::equivalent(file, path, ec);
    });
    std::vector<DicomSlice> beside = imageHeaders(others);
    slices.insert(slices.end(), std::make_move_iterator(beside.begin()),
                  std::make_move_iterator(beside.end()));
    return slices;
}

}  // namespace

std::vector<DicomStack> scanDicomStacks(const std::filesystem::path& path,
                                        const InputErrorSource& err) {
    // DCMTK's notes go to stderr; ours is the one line.
    [[maybe_unused]] static const bool quiet = (OFLog::configure(OFLogger::OFF_LOG_LEVEL), true);
    if (!std::filesystem::is_directory(path)) {
        return splitIntoStacks(besideNamedFile(path, err));
    }
    std::vector<std::string> files =
        filesUnder<std::filesystem::recursive_directory_iterator>(path, err);
    const std::size_t listed = files.size();
    std::erase_if(files, isDicomDir);
    std::vector<DicomStack> stacks = splitIntoStacks(imageHeaders(files));
    if (stacks.empty()) {
        err.fail("", "DICOM images", "none among " + std::to_string(listed) + " files");
    }
    return stacks;
}

}  // namespace voxscope::core::medical
