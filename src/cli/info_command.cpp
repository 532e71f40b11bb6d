#include "cli/info_command.h"

#include <charconv>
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

}  // namespace

void runInfo(const std::string& source, std::ostream& out) {
    const core::Volume volume = core::openVolume(source);
    const core::ValueDomain domain = core::defaultValueDomain(volume);
    const core::Histogram histogram = core::computeHistogram(volume, domain);
    const nlohmann::json info = {
        {"file", source},
        {"format", core::volumeSourceFormat(source)},
        {"dims", toJson(volume.dims())},
        {"spacing", toJson(volume.spacing())},
        {"extent", toJson(volume.normalizedExtent())},
        {"bits", core::bitsPerVoxel(volume.type())},
        {"voxels", volume.voxelCount()},
        {"min", volume.valueRange().min},
        {"max", volume.valueRange().max},
        {"histogram_domain", {domain.low, domain.high}},
        {"histogram", histogram.counts},
    };
    out << info.dump() << '\n';
}

}  // namespace voxscope::cli
