#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace voxscope::cli {

/// The options of `voxscope slice` (contracts section 5), as typed.
struct SliceOptions {
    std::string source;
    std::string series;  // a DICOM series UID; empty: the series with the most images
    std::string output;
    std::string axis;
    std::optional<int> index;
    std::optional<double> position;  // mm along the plane's normal
    std::optional<double> window;    // data units
    std::optional<double> level;
    std::string transferFunctionFile;  // empty: grey through the window
    std::string preset;
    std::string transferRange;  // --tf-range as render takes it: empty, "file" or "LO,HI"
    std::string size;           // empty: the natural size (one pixel per smallest spacing)
};

void addSliceOptions(CLI::App& command, SliceOptions& options);

/// `voxscope slice FILE -o OUT.png --axis A [--index N | --position MM] [--window W --level L]
/// [--tf FILE [--tf-range file|LO,HI]] [--size WxH]`: writes one slice. Throws core::InputError on
/// bad input.
void runSlice(const SliceOptions& options);

}  // namespace voxscope::cli
