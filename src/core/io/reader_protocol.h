#pragma once

// What the medical reader's child process (voxscope-read) says on its stdout, and how each side
// encodes it. A message is "KIND LENGTH\n" and LENGTH bytes of payload:
//   progress  the fraction read, as text ("0.25")
//   refused   the one-line InputError, as text; the child then exits 1
//   series    the DICOM series found (CBOR), the answer to "series PATH"
//   volume    the Volume's header and facts (CBOR); its byteCount() voxel bytes are already in
//             the file the parent handed the child as fd 3
// CBOR rather than JSON: a DICOM description need not be UTF-8, and CBOR carries any bytes.
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/medical/medical_volume.h"

namespace voxscope::core::reader_protocol {

inline constexpr std::string_view kProgress = "progress";
inline constexpr std::string_view kRefused = "refused";
inline constexpr std::string_view kSeries = "series";
inline constexpr std::string_view kVolume = "volume";

/// The first line of a message: "KIND LENGTH\n".
std::string messageLine(std::string_view kind, std::size_t payloadBytes);
/// Parses a first line without its newline; false unless it is "KIND LENGTH".
bool parseMessageLine(std::string_view line, std::string& kind, std::size_t& payloadBytes);

/// Everything of a MedicalVolume but its voxels and value range.
std::vector<std::uint8_t> encodeVolumeHeader(const MedicalVolume& read);
/// The volume allocated (voxels unset) with its units, placement and facts. Throws
/// std::invalid_argument for a header that is not one encodeVolumeHeader wrote.
MedicalVolume decodeVolumeHeader(std::span<const std::uint8_t> header);

std::vector<std::uint8_t> encodeSeries(const std::vector<SeriesSummary>& series);
std::vector<SeriesSummary> decodeSeries(std::span<const std::uint8_t> encoded);

}  // namespace voxscope::core::reader_protocol
