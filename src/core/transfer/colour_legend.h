#pragma once

#include <string>
#include <string_view>

#include "core/base/image.h"
#include "core/transfer/transfer_function.h"
#include "core/volume/value_domain.h"

namespace voxscope::core {

class Volume;

/// Where the colour legend lies in a picture of width x height pixels: a vertical bar of the
/// transfer function's colours at the right, its range's high end on the top row, its low end
/// on the bottom row; an opacity strip to its left, and tick labels to its right.
struct LegendLayout {
    int barLeft = 0;
    int barRight = 0;  // inclusive
    int barTop = 0;
    int barBottom = 0;  // inclusive
    int stripLeft = 0;  // the opacity strip: kStripWidth columns, ending a gap before the bar
    static constexpr int kBarWidth = 16;
    static constexpr int kStripWidth = 10;
    static constexpr int kLabelWidth = 48;  // the labels' column, right of the bar

    /// Bar rows from height / 5 to height - height / 5 - 1, columns barRight = width -
    /// kLabelWidth - 16 leftwards kBarWidth wide.
    static LegendLayout of(int width, int height);
    /// The bar row of a data value (rounded), and the value at a row.
    int rowOf(double value, DataRange range) const;
    double valueAt(int row, DataRange range) const;
};

/// The unit name of a volume's data values where it is known: "HU" for CT (a volume with patient
/// geometry whose smallest value lies at or below -500, which only air in Hounsfield units
/// gives), else empty.
std::string unitName(const Volume& volume);

/// Draws the legend of `function` over `range` (data units) into the picture: each bar row in
/// the function's colour at its value (opaque, whatever the opacity), the strip as a white
/// bar graph of the entry's opacity (per voxel, full width at 1) on dark grey, ticks with their
/// values at round numbers (core::axisTicks) and the unit above the bar, in white in a small
/// built-in font. The image needs at least 120 x 60 pixels; smaller ones are left as they are.
void drawColourLegend(Image& image, const TransferFunction& function, DataRange range,
                      std::string_view unit = {});

}  // namespace voxscope::core
