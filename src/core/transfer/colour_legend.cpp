#include "core/transfer/colour_legend.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "core/base/axis_ticks.h"
#include "core/volume/volume.h"

namespace voxscope::core {

namespace {

constexpr int kGap = 2;
constexpr int kMaxTicks = 6;
constexpr int kGlyphScale = 2;  // 3x5 glyphs drawn as 6x10 pixels
constexpr int kGlyphAdvance = 4 * kGlyphScale;
const glm::vec4 kInk(1.0f);
const glm::vec4 kStripBackground(0.15f, 0.15f, 0.15f, 1.0f);

// A 3x5 pixel font for the characters numbers and unit names need: five rows of three bits,
// the top row first, the leftmost pixel the highest bit.
struct Glyph {
    char character;
    std::array<unsigned char, 5> rows;
};
constexpr std::array<Glyph, 17> kGlyphs{{
    {'0', {7, 5, 5, 5, 7}},
    {'1', {2, 6, 2, 2, 7}},
    {'2', {7, 1, 7, 4, 7}},
    {'3', {7, 1, 7, 1, 7}},
    {'4', {5, 5, 7, 1, 1}},
    {'5', {7, 4, 7, 1, 7}},
    {'6', {7, 4, 7, 5, 7}},
    {'7', {7, 1, 1, 1, 1}},
    {'8', {7, 5, 7, 5, 7}},
    {'9', {7, 5, 7, 1, 7}},
    {'-', {0, 0, 7, 0, 0}},
    {'.', {0, 0, 0, 0, 2}},
    {'+', {0, 2, 7, 2, 0}},
    {'e', {7, 5, 7, 4, 7}},
    {'H', {5, 5, 7, 5, 5}},
    {'U', {5, 5, 5, 5, 7}},
    {' ', {0, 0, 0, 0, 0}},
}};

void setPixel(Image& image, int column, int row, const glm::vec4& colour) {
    if (column >= 0 && column < image.width && row >= 0 && row < image.height) {
        image.at(column, row) = colour;
    }
}

// Text with its top left corner at (column, row); characters without a glyph are skipped.
void drawText(Image& image, int column, int row, std::string_view text) {
    for (const char c : text) {
        const auto glyph = std::find_if(kGlyphs.begin(), kGlyphs.end(),
                                        [c](const Glyph& g) { return g.character == c; });
        if (glyph == kGlyphs.end()) {
            continue;
        }
        for (int y = 0; y < 5 * kGlyphScale; ++y) {
            for (int x = 0; x < 3 * kGlyphScale; ++x) {
                if ((glyph->rows[y / kGlyphScale] >> (2 - x / kGlyphScale)) & 1) {
                    setPixel(image, column + x, row + y, kInk);
                }
            }
        }
        column += kGlyphAdvance;
    }
}

std::string label(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", std::abs(value) < 1e-9 ? 0.0 : value);
    return text;
}

}  // namespace

LegendLayout LegendLayout::of(int width, int height) {
    LegendLayout layout;
    layout.barRight = width - kLabelWidth - 16;
    layout.barLeft = layout.barRight - kBarWidth + 1;
    layout.barTop = height / 5;
    layout.barBottom = height - height / 5 - 1;
    layout.stripLeft = layout.barLeft - kGap - kStripWidth;
    return layout;
}

int LegendLayout::rowOf(double value, DataRange range) const {
    const double fraction = (range.high - value) / (range.high - range.low);
    return barTop + int(std::lround(fraction * (barBottom - barTop)));
}

double LegendLayout::valueAt(int row, DataRange range) const {
    return range.high - (range.high - range.low) * double(row - barTop) / (barBottom - barTop);
}

std::string unitName(const Volume& volume) {
    if (!volume.patient()) {
        return {};
    }
    return volume.units().value(volume.valueRange().min) <= -500.0 ? "HU" : "";
}

void drawColourLegend(Image& image, const TransferFunction& function, DataRange range,
                      std::string_view unit) {
    if (image.width < 120 || image.height < 60 || !(range.high > range.low)) {
        return;
    }
    const LegendLayout layout = LegendLayout::of(image.width, image.height);
    const double last = kTransferEntryCount - 1;
    for (int row = layout.barTop; row <= layout.barBottom; ++row) {
        const double value = layout.valueAt(row, range);
        const float position = float((value - range.low) / (range.high - range.low) * last);
        const glm::vec4 entry = function.lookup(position);
        for (int column = layout.barLeft; column <= layout.barRight; ++column) {
            setPixel(image, column, row, glm::vec4(glm::vec3(entry), 1.0f));
        }
        const int filled =
            int(std::lround(std::clamp(entry.a, 0.0f, 1.0f) * LegendLayout::kStripWidth));
        for (int x = 0; x < LegendLayout::kStripWidth; ++x) {
            setPixel(image, layout.stripLeft + x, row, x < filled ? kInk : kStripBackground);
        }
    }
    const int textLeft = layout.barRight + 1 + 4 + kGap;
    for (const double tick : axisTicks(range.low, range.high, kMaxTicks)) {
        const int row = layout.rowOf(tick, range);
        for (int x = 1; x <= 4; ++x) {
            setPixel(image, layout.barRight + x, row, kInk);
        }
        drawText(image, textLeft, row - 5 * kGlyphScale / 2, label(tick));
    }
    if (!unit.empty()) {
        drawText(image, layout.barLeft, layout.barTop - 6 * kGlyphScale, unit);
    }
}

}  // namespace voxscope::core
