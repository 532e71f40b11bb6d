#include "core/io/reader_protocol.h"

#include <charconv>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace voxscope::core::reader_protocol {

namespace {

using nlohmann::json;

// Strings as CBOR byte strings: to_cbor writes json strings as CBOR text, and from_cbor does
// not check that text is UTF-8, so the bytes round-trip either way; binary makes that explicit.
json bytesOf(const std::string& text) {
    return json::binary(std::vector<std::uint8_t>(text.begin(), text.end()));
}

std::string textOf(const json& value) {
    const auto& bytes = value.get_binary();
    return std::string(bytes.begin(), bytes.end());
}

json seriesJson(const std::vector<SeriesSummary>& series) {
    json list = json::array();
    for (const SeriesSummary& one : series) {
        list.push_back({{"uid", bytesOf(one.uid)},
                        {"stack", one.stack},
                        {"description", bytesOf(one.description)},
                        {"orientation", one.orientation},
                        {"modality", bytesOf(one.modality)},
                        {"images", one.images},
                        {"columns", one.columns},
                        {"rows", one.rows}});
    }
    return list;
}

std::vector<SeriesSummary> seriesFrom(const json& list) {
    std::vector<SeriesSummary> series;
    for (const json& one : list) {
        series.push_back({.uid = textOf(one.at("uid")),
                          .stack = one.at("stack").get<int>(),
                          .description = textOf(one.at("description")),
                          .modality = textOf(one.at("modality")),
                          .orientation = one.at("orientation").get<std::string>(),
                          .images = one.at("images").get<int>(),
                          .columns = one.at("columns").get<int>(),
                          .rows = one.at("rows").get<int>()});
    }
    return series;
}

json factsJson(const MedicalFileFacts& facts) {
    json notes = json::array();
    for (const std::string& note : facts.notes) {
        notes.push_back(bytesOf(note));
    }
    return {{"format", facts.format},
            {"voxel_type", facts.voxelType},
            {"precision", bytesOf(facts.precision)},
            {"notes", notes},
            {"series", seriesJson(facts.series)}};
}

MedicalFileFacts factsFrom(const json& value) {
    MedicalFileFacts facts;
    facts.format = value.at("format").get<std::string>();
    facts.voxelType = value.at("voxel_type").get<std::string>();
    facts.precision = textOf(value.at("precision"));
    for (const json& note : value.at("notes")) {
        facts.notes.push_back(textOf(note));
    }
    facts.series = seriesFrom(value.at("series"));
    return facts;
}

json placementJson(const std::optional<PatientPlacement>& patient) {
    if (!patient) {
        return nullptr;
    }
    json axes = json::array();
    for (int column = 0; column < 3; ++column) {
        for (int row = 0; row < 3; ++row) {
            axes.push_back(patient->axes[column][row]);
        }
    }
    const glm::dvec3 origin = patient->origin;
    return {{"origin", {origin.x, origin.y, origin.z}}, {"axes", axes}};
}

PatientPlacement placementFrom(const json& value) {
    PatientPlacement placement;
    const json& origin = value.at("origin");
    placement.origin = {origin.at(0).get<double>(), origin.at(1).get<double>(),
                        origin.at(2).get<double>()};
    const json& axes = value.at("axes");
    for (int column = 0; column < 3; ++column) {
        for (int row = 0; row < 3; ++row) {
            placement.axes[column][row] = axes.at(std::size_t(3 * column + row)).get<double>();
        }
    }
    return placement;
}

template <class F>
auto decoding(F&& decode) {
    try {
        return decode();
    } catch (const json::exception& error) {
        throw std::invalid_argument(std::string("a reader message that does not decode: ") +
                                    error.what());
    }
}

}  // namespace

std::string messageLine(std::string_view kind, std::size_t payloadBytes) {
    return std::string(kind) + " " + std::to_string(payloadBytes) + "\n";
}

bool parseMessageLine(std::string_view line, std::string& kind, std::size_t& payloadBytes) {
    const std::size_t space = line.find(' ');
    if (space == std::string_view::npos || space == 0) {
        return false;
    }
    const std::string_view digits = line.substr(space + 1);
    const auto [end, error] =
        std::from_chars(digits.data(), digits.data() + digits.size(), payloadBytes);
    kind = line.substr(0, space);
    return error == std::errc() && end == digits.data() + digits.size();
}

std::vector<std::uint8_t> encodeVolumeHeader(const MedicalVolume& read) {
    const Volume& volume = read.volume;
    const glm::ivec3 dims = volume.dims();
    const glm::vec3 spacing = volume.spacing();
    const json header = {{"dims", {dims.x, dims.y, dims.z}},
                         {"spacing", {double(spacing.x), double(spacing.y), double(spacing.z)}},
                         {"bits", bitsPerVoxel(volume.type())},
                         {"units", {volume.units().offset, volume.units().scale}},
                         {"patient", placementJson(volume.patient())},
                         {"no_data", volume.noData() ? json(*volume.noData()) : json(nullptr)},
                         {"facts", factsJson(read.facts)}};
    return json::to_cbor(header);
}

MedicalVolume decodeVolumeHeader(std::span<const std::uint8_t> encoded) {
    return decoding([&] {
        const json header = json::from_cbor(encoded.begin(), encoded.end());
        const json& dims = header.at("dims");
        const json& spacing = header.at("spacing");
        const int bits = header.at("bits").get<int>();
        if (bits != 8 && bits != 16) {
            throw std::invalid_argument("a reader header with " + std::to_string(bits) +
                                        " bits a voxel");
        }
        Volume volume(
            {dims.at(0).get<int>(), dims.at(1).get<int>(), dims.at(2).get<int>()},
            {spacing.at(0).get<float>(), spacing.at(1).get<float>(), spacing.at(2).get<float>()},
            bits == 8 ? VoxelType::UInt8 : VoxelType::UInt16);
        const json& units = header.at("units");
        volume.setUnits({units.at(0).get<double>(), units.at(1).get<double>()});
        if (!header.at("patient").is_null()) {
            volume.setPatient(placementFrom(header.at("patient")));
        }
        if (!header.at("no_data").is_null()) {
            volume.setNoData(header.at("no_data").get<std::uint16_t>());
        }
        return MedicalVolume{std::move(volume), factsFrom(header.at("facts"))};
    });
}

std::vector<std::uint8_t> encodeSeries(const std::vector<SeriesSummary>& series) {
    return json::to_cbor(seriesJson(series));
}

std::vector<SeriesSummary> decodeSeries(std::span<const std::uint8_t> encoded) {
    return decoding([&] { return seriesFrom(json::from_cbor(encoded.begin(), encoded.end())); });
}

}  // namespace voxscope::core::reader_protocol
