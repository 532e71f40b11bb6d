#pragma once

// A volume's voxels in data units, to compare volumes stored differently or check values
// worked out by hand.
#include <vector>

#include "core/volume/volume.h"

namespace voxscope::test {

inline std::vector<double> dataValues(const core::Volume& volume) {
    std::vector<double> values;
    volume.visitVoxels([&](auto voxels) {
        for (const auto v : voxels) {
            values.push_back(volume.units().value(v));
        }
    });
    return values;
}

}  // namespace voxscope::test
