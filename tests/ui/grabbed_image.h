#pragma once

// A picture the widgets grabbed, as the core image the comparisons of image_compare.h read:
// 8-bit RGB as shown, alpha 1.
#include <QColor>
#include <QImage>

#include "core/base/image.h"

namespace voxscope::test {

inline core::Image imageOf(const QImage& picture) {
    const QImage rgba = picture.convertToFormat(QImage::Format_RGBA8888);
    core::Image image(rgba.width(), rgba.height());
    for (int row = 0; row < rgba.height(); ++row) {
        for (int column = 0; column < rgba.width(); ++column) {
            const QColor c = rgba.pixelColor(column, row);
            image.at(column, row) = {c.redF(), c.greenF(), c.blueF(), 1.0f};
        }
    }
    return image;
}

}  // namespace voxscope::test
