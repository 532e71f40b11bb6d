#include "core/io/volume_source.h"

#include <charconv>
#include <filesystem>

#include "core/base/input_error.h"
#include "core/io/foreign_format.h"
#include "core/io/isolated_reader.h"
#include "core/io/raw_loader.h"
#include "core/volume/phantom.h"

namespace voxscope::core {

namespace {

constexpr std::string_view kPhantomPrefix = "phantom:";
constexpr int kMinPhantomSize = 2;
constexpr int kMaxPhantomSize = 512;

int parsePhantomSize(std::string_view text, std::string_view source) {
    int size = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), size);
    if (ec != std::errc() || end != text.data() + text.size() || size < kMinPhantomSize ||
        size > kMaxPhantomSize) {
        throw InputError(std::string(source) + ": expected a phantom size from " +
                         std::to_string(kMinPhantomSize) + " to " +
                         std::to_string(kMaxPhantomSize) + ", found '" + std::string(text) + "'");
    }
    return size;
}

Volume openPhantom(std::string_view spec, std::string_view source) {
    const std::size_t colon = spec.find(':');
    const std::string_view name = spec.substr(0, colon);
    const bool sized = colon != std::string_view::npos;
    const auto sizeOr = [&](int fallback) {
        return sized ? parsePhantomSize(spec.substr(colon + 1), source) : fallback;
    };
    if (name == "shepp-logan") {
        return makeSheppLogan(sizeOr(128), SheppLoganContrast::Original);
    }
    if (name == "shepp-logan-modified") {
        return makeSheppLogan(sizeOr(128), SheppLoganContrast::Modified);
    }
    if (name == "marschner-lobb") {
        return makeMarschnerLobb(sizeOr(41));
    }
    throw InputError(std::string(source) +
                     ": expected a phantom named shepp-logan, shepp-logan-modified or "
                     "marschner-lobb, found '" +
                     std::string(name) + "'");
}

// A file that is not raw and of no format we read is named for what it is, before the raw
// parser would quote its binary first line back at the user.
void refuseForeignFormat(std::string_view source) {
    if (const auto foreign = foreignFormatOf(std::filesystem::path(source))) {
        throw InputError(std::string(source) + ": this is " + *foreign +
                         ", which Voxscope does not read. It reads " + kReadFormats + ".");
    }
}

}  // namespace

Volume openVolume(std::string_view source, std::string_view seriesUid,
                  const LoadProgress& progress) {
    return openVolumeWithFacts(source, seriesUid, progress).volume;
}

OpenedVolume openVolumeWithFacts(std::string_view source, std::string_view seriesUid,
                                 const LoadProgress& progress) {
    const std::string format = volumeSourceFormat(source);
    if (!seriesUid.empty() && format != "dicom") {
        throw InputError(std::string(source) + ": expected a DICOM file or folder for --series " +
                         std::string(seriesUid) + ", found a " + format + " source");
    }
    if (format != "phantom" && format != "raw") {
        MedicalReadOptions options;
        options.seriesUid = seriesUid;
        options.progress = progress;
        MedicalVolume medical = readMedicalVolumeIsolated(std::filesystem::path(source), options);
        return {std::move(medical.volume), std::move(medical.facts)};
    }
    if (format == "raw") {
        refuseForeignFormat(source);
    }
    Volume volume = format == "phantom" ? openPhantom(source.substr(kPhantomPrefix.size()), source)
                                        : loadRaw(std::filesystem::path(source), progress);
    MedicalFileFacts facts;
    facts.format = format;
    facts.voxelType = volume.type() == VoxelType::UInt8 ? "uint8" : "uint16";
    return {std::move(volume), std::move(facts)};
}

std::string volumeSourceFormat(std::string_view source) {
    if (source.starts_with(kPhantomPrefix)) {
        return "phantom";
    }
    const std::string medical = medicalFormatOf(std::filesystem::path(source));
    return medical.empty() ? "raw" : medical;
}

}  // namespace voxscope::core
