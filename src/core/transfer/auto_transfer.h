#pragma once

#include "core/transfer/transfer_function.h"
#include "core/volume/histogram.h"

namespace voxscope::core {

class Volume;

// The opacity ramp of automaticTransferFunction: fractions of the voxels above the background,
// and the opacities (per voxel, contracts section 2) at those percentiles.
inline constexpr double kAutoLowPercentile = 0.10;
inline constexpr double kAutoHighPercentile = 0.99;
// Tuned by eye on the volumes of shared/data (CT, MRI, micro-CT, industrial CT, angiography):
// at 0.01 a bulk 100 voxels deep hides 63 % of what lies behind it.
inline constexpr float kAutoLowOpacity = 0.003f;
inline constexpr float kAutoMedianOpacity = 0.01f;
inline constexpr float kAutoHighOpacity = 0.6f;

/// Where automaticTransferFunction put its landmarks, in entries (bins) of the histogram.
struct AutoTransferLandmarks {
    int backgroundPeak = 0;  // the tallest bin of the background
    int backgroundEnd = 0;   // the last transparent entry: the valley after the background
    // Percentiles of the voxels above backgroundEnd: kAutoLowPercentile, 0.5, kAutoHighPercentile.
    int low = 0;
    int median = 0;
    int high = 0;
    bool hasObject = false;  // false: nothing above the background, the default ramp was used
};

/// A transfer function made from a histogram alone (contracts section 5, `--tf auto`), so that a
/// new scan shows its structures at once instead of the default ramp's grey fog. It works on the
/// histogram's 256 bins (one per entry), so the data's units do not matter. What it does:
///
/// 1. Background. Otsu's threshold splits the histogram into a low and a high class; the
///    background peak is the tallest bin of the low class (air in CT, the zero around an MRI or
///    micro-CT scan). The background ends at the first valley after it: walking up from the
///    peak, over the top of its hill and down while the lightly smoothed count does not rise,
///    never beyond the threshold. Every entry up to that valley is transparent.
/// 2. Object. Percentiles of the voxels above the valley place the rest. Opacity rises from 0 at
///    the valley to kAutoLowOpacity at kAutoLowPercentile and kAutoMedianOpacity at the median
///    (linearly: the bulk of the object, soft tissue, brain), then as the square of the way
///    to kAutoHighOpacity at kAutoHighPercentile (the densest part: bone, enamel, metal), and
///    stays there above it. The bulk is faint enough for bone to show through it, so the
///    inside is not a solid block. Colour (linear between the same landmarks) goes from
///    dark red at the valley through orange at the median to near white at the high
///    percentile, the familiar look of CT bone-and-tissue presets.
///
/// A histogram with nothing above its background (a constant volume) gets the default ramp.
/// Data whose background is bright (inverted scans) are not handled: their background is the
/// top of the range, and it would show as the densest part.
TransferFunction automaticTransferFunction(const Histogram& histogram,
                                           AutoTransferLandmarks* landmarks = nullptr);

/// The function for a volume's histogram over its default value domain (what the renderers use).
TransferFunction automaticTransferFunction(const Volume& volume);

}  // namespace voxscope::core
