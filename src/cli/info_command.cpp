#include "cli/info_command.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "core/io/volume_source.h"
#include "core/volume/histogram.h"
#include "core/volume/volume.h"

namespace voxscope::cli {

namespace {

// A float as the double with the fewest digits that reads back as the same float, so that a
// spacing of 2.508 prints as 2.508 and not as 2.5079998970031738.
double shortestDouble(float value) {
    char text[32];
    const auto end = std::to_chars(text, text + sizeof text, value).ptr;
    double shortest = 0.0;
    std::from_chars(text, end, shortest);
    return shortest;
}

nlohmann::json toJson(glm::ivec3 v) { return nlohmann::json::array({v.x, v.y, v.z}); }

nlohmann::json toJson(glm::vec3 v) {
    return nlohmann::json::array({shortestDouble(v.x), shortestDouble(v.y), shortestDouble(v.z)});
}

nlohmann::json toJson(glm::dvec3 v) { return nlohmann::json::array({v.x, v.y, v.z}); }

// A stored value in data units; whole numbers stay integers, so raw files print as before.
nlohmann::json dataValue(const core::Volume& volume, std::uint16_t stored) {
    const double value = volume.units().value(stored);
    if (value == std::floor(value) && std::abs(value) < 1e15) {
        return static_cast<std::int64_t>(value);
    }
    return value;
}

// The histogram's stored-value domain in data units (an affine map: the bins stay the same).
nlohmann::json dataDomain(const core::Volume& volume, const core::ValueDomain& domain) {
    const double low = volume.units().value(domain.low);
    const double high = volume.units().value(domain.high);
    return {std::min(low, high), std::max(low, high)};
}

// The keys of contracts section 5 that a medical file adds: its voxel type, the storage's map
// to data units, and its place in patient space.
void addFileFacts(const core::OpenedVolume& opened, nlohmann::json& info) {
    const core::Volume& volume = opened.volume;
    info["type"] = opened.facts.voxelType;
    info["storage"] = {{"bits", core::bitsPerVoxel(volume.type())},
                       {"offset", volume.units().offset},
                       {"scale", volume.units().scale}};
    if (!opened.facts.precision.empty()) {
        info["precision"] = opened.facts.precision;
    }
    if (opened.facts.voxelType.starts_with("float")) {
        info["nan_voxels"] = volume.noDataVoxels();  // no data: out of range and histogram
    }
    if (!opened.facts.notes.empty()) {
        info["notes"] = opened.facts.notes;
    }
    if (const auto& patient = volume.patient()) {
        info["origin"] = toJson(patient->origin);
        info["axes"] = {toJson(patient->axes[0]), toJson(patient->axes[1]),
                        toJson(patient->axes[2])};
        info["space"] = "LPS";
    }
    if (opened.facts.format == "dicom") {
        info["series"] = nlohmann::json::array();
        for (const core::SeriesSummary& series : opened.facts.series) {
            info["series"].push_back({{"uid", series.uid},
                                      {"stack", series.stack},
                                      {"description", series.description},
                                      {"modality", series.modality},
                                      {"images", series.images},
                                      {"orientation", series.orientation}});
        }
    }
}

}  // namespace

void runInfo(const std::string& source, std::ostream& out, const std::string& seriesUid) {
    const core::OpenedVolume opened = core::openVolumeWithFacts(source, seriesUid);
    const core::Volume& volume = opened.volume;
    const core::ValueDomain domain = core::defaultValueDomain(volume);
    const core::Histogram histogram = core::computeHistogram(volume, domain);
    nlohmann::json info = {
        {"file", source},
        {"format", opened.facts.format},
        {"dims", toJson(volume.dims())},
        {"spacing", toJson(volume.spacing())},
        {"extent", toJson(volume.normalizedExtent())},
        {"bits", core::bitsPerVoxel(volume.type())},
        {"voxels", volume.voxelCount()},
        {"min", dataValue(volume, volume.valueRange().min)},
        {"max", dataValue(volume, volume.valueRange().max)},
        {"histogram_domain", dataDomain(volume, domain)},
        {"histogram", histogram.counts},
    };
    addFileFacts(opened, info);
    out << info.dump() << '\n';
}

}  // namespace voxscope::cli
