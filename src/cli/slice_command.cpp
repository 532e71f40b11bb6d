#include "cli/slice_command.h"

#include <cmath>

#include "cli/look_options.h"
#include "cli/render_options.h"
#include "core/base/input_error.h"
#include "core/cpu/slice_image.h"
#include "core/io/transfer_look.h"
#include "core/io/volume_source.h"
#include "core/volume/volume_slice.h"

namespace voxscope::cli {

void addSliceOptions(CLI::App& command, SliceOptions& options) {
    command
        .add_option("FILE", options.source, "Volume file or DICOM folder, or phantom:NAME[:SIZE]")
        ->required();
    command.add_option("-o,--output", options.output, "The PNG to write")->required();
    command
        .add_option("--axis", options.axis,
                    "axial, coronal or sagittal (patient planes, radiological convention), or "
                    "i, j, k (voxel planes as stored)")
        ->required();
    auto* index = command.add_option("--index", options.index, "Slice number (default: middle)");
    command.add_option("--position", options.position, "Slice position in mm along the normal")
        ->excludes(index);
    command.add_option("--window", options.window, "Window width in data units");
    command.add_option("--level", options.level, "Window centre in data units");
    addLookOptions(command, options.transferFunctionFile, options.preset, options.transferRange,
                   "grey through --window and --level");
    command.add_option("--size", options.size, "Image size WxH (default: one pixel a voxel)");
    command.add_option(
        "--series", options.series,
        "DICOM series: UID or UID:stack (default: a file's own stack, a folder's largest)");
}

void runSlice(const SliceOptions& options) {
    const auto axis = core::sliceAxisNamed(options.axis);
    if (!axis) {
        throw core::InputError("--axis: expected axial, coronal, sagittal, i, j or k, found '" +
                               options.axis + "'");
    }
    const core::LookOptions look{options.transferFunctionFile, options.preset,
                                 options.transferRange};
    core::checkLookOptions(look);  // refused before the volume is read
    if (!options.transferRange.empty() && options.transferFunctionFile.empty()) {
        throw core::InputError(
            "--tf-range: expected --tf FILE or --tf auto with it (without one the slice is grey "
            "through --window and --level), found no --tf");
    }
    core::SliceChoice choice{options.index, options.position, std::nullopt};
    if (!options.size.empty()) {
        glm::ivec2 size;
        parseSize(options.size, size.x, size.y);
        choice.size = size;
    }
    const core::Volume volume = core::openVolume(options.source, options.series);
    core::WindowLevel window = core::defaultWindowLevel(volume);
    if (options.window) {
        if (!(*options.window > 0.0) || !std::isfinite(*options.window)) {
            throw core::InputError("--window: expected a width above 0, found " +
                                   std::to_string(*options.window));
        }
        window.width = *options.window;
    }
    if (options.level) {
        if (!std::isfinite(*options.level)) {
            throw core::InputError("--level: expected a finite number, found " +
                                   std::to_string(*options.level));
        }
        window.level = *options.level;
    }
    const core::SlicePlane plane = core::slicePlane(volume, *axis, choice);
    const std::vector<float> stored = core::sampleSlice(volume, plane);
    if (options.transferFunctionFile.empty()) {
        core::writePng(options.output, core::sliceImage(volume, plane, stored, window));
        return;
    }
    // A preset's lighting has no meaning for a slice.
    const core::Look resolved = core::resolveLook(look, &volume);
    core::writePng(options.output, core::sliceImage(volume, plane, stored, resolved.function,
                                                    core::lookDomain(resolved, volume)));
}

}  // namespace voxscope::cli
