#include "core/io/medical/dicom_stacks.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <glm/geometric.hpp>
#include <numbers>

namespace voxscope::core::medical {

namespace {

constexpr double kSpacingTolerance = 1e-4;  // mm: PixelSpacing as printed

bool sameGrid(const DicomSlice& a, const DicomSlice& b) {
    return a.seriesUid == b.seriesUid && a.rows == b.rows && a.columns == b.columns &&
           glm::all(glm::lessThan(glm::abs(a.pixelSpacing - b.pixelSpacing),
                                  glm::dvec2(kSpacingTolerance))) &&
           sameOrientation(a, b);
}

std::vector<std::vector<DicomSlice>> byGrid(std::vector<DicomSlice> slices) {
    std::vector<std::vector<DicomSlice>> groups;
    for (DicomSlice& slice : slices) {
        const auto group = std::find_if(groups.begin(), groups.end(),
                                        [&](const auto& g) { return sameGrid(g.front(), slice); });
        if (group == groups.end()) {
            groups.push_back({std::move(slice)});
        } else {
            group->push_back(std::move(slice));
        }
    }
    return groups;
}

// Splits one grid's images where the gap along their normal jumps: slabs apart. Images without
// a position stay together (stackSlices refuses more than one of them).
std::vector<std::vector<DicomSlice>> bySlab(std::vector<DicomSlice> slices) {
    const bool placed = std::all_of(slices.begin(), slices.end(),
                                    [](const DicomSlice& s) { return s.hasPosition; });
    if (slices.size() < 3 || !placed) {
        return {std::move(slices)};
    }
    const glm::dvec3 normal = sliceNormal(slices.front());
    const auto along = [&](const DicomSlice& s) { return glm::dot(s.position, normal); };
    std::stable_sort(slices.begin(), slices.end(),
                     [&](const DicomSlice& a, const DicomSlice& b) { return along(a) < along(b); });
    std::vector<double> gaps;
    for (std::size_t i = 1; i < slices.size(); ++i) {
        gaps.push_back(along(slices[i]) - along(slices[i - 1]));
    }
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2),
                     sorted.end());
    const double median = sorted[sorted.size() / 2];
    std::vector<std::vector<DicomSlice>> slabs(1);
    for (std::size_t i = 0; i < slices.size(); ++i) {
        if (i > 0 && median > 0 && gaps[i - 1] > kSlabGap * median) {
            slabs.emplace_back();
        }
        slabs.back().push_back(std::move(slices[i]));
    }
    return slabs;
}

DicomStack stackOf(std::vector<DicomSlice> slices) {
    const DicomSlice& first = slices.front();
    DicomStack stack;
    stack.summary.uid = first.seriesUid;
    stack.summary.description = first.description;
    stack.summary.modality = first.modality;
    stack.summary.orientation = std::string(orientationName(first));
    stack.summary.images = int(slices.size());
    stack.summary.columns = first.columns;
    stack.summary.rows = first.rows;
    stack.slices = std::move(slices);
    return stack;
}

// Series in the order of their UIDs, stacks of a series by size: the numbering info prints.
void numberStacks(std::vector<DicomStack>& stacks) {
    std::stable_sort(stacks.begin(), stacks.end(), [](const DicomStack& a, const DicomStack& b) {
        if (a.summary.uid != b.summary.uid) {
            return a.summary.uid < b.summary.uid;
        }
        return a.summary.images > b.summary.images;
    });
    for (std::size_t i = 0; i < stacks.size(); ++i) {
        const bool sameSeries = i > 0 && stacks[i].summary.uid == stacks[i - 1].summary.uid;
        stacks[i].summary.stack = sameSeries ? stacks[i - 1].summary.stack + 1 : 0;
    }
    std::stable_sort(stacks.begin(), stacks.end(), [](const DicomStack& a, const DicomStack& b) {
        return a.summary.images > b.summary.images;
    });
}

bool holds(const DicomStack& stack, const std::filesystem::path& path) {
    std::error_code ec;
    return std::any_of(stack.slices.begin(), stack.slices.end(), [&](const DicomSlice& s) {
        return s.file == path.string() || std::filesystem::equivalent(s.file, path, ec);
    });
}

}  // namespace

std::vector<DicomStack> splitIntoStacks(std::vector<DicomSlice> slices) {
    std::vector<DicomStack> stacks;
    for (std::vector<DicomSlice>& group : byGrid(std::move(slices))) {
        for (std::vector<DicomSlice>& slab : bySlab(std::move(group))) {
            stacks.push_back(stackOf(std::move(slab)));
        }
    }
    numberStacks(stacks);
    return stacks;
}

std::string_view orientationName(const DicomSlice& slice) {
    const glm::dvec3 normal = glm::abs(sliceNormal(slice));
    const double within = std::cos(30.0 * std::numbers::pi / 180.0);
    if (normal.z >= within) {
        return "axial";
    }
    if (normal.y >= within) {
        return "coronal";
    }
    return normal.x >= within ? "sagittal" : "oblique";
}

const DicomStack& chosenStack(const std::vector<DicomStack>& stacks, std::string_view selector,
                              const std::filesystem::path& namedFile, const InputErrorSource& err) {
    if (!selector.empty()) {
        const std::size_t colon = selector.find(':');
        const std::string_view uid = selector.substr(0, colon);
        int index = 0;
        if (colon != std::string_view::npos) {
            const std::string_view number = selector.substr(colon + 1);
            const auto [end, ec] =
                std::from_chars(number.data(), number.data() + number.size(), index);
            if (ec != std::errc() || end != number.data() + number.size()) {
                err.fail("--series", "UID or UID:stack", std::string(selector));
            }
        }
        for (const DicomStack& stack : stacks) {
            if (stack.summary.uid == uid && stack.summary.stack == index) {
                return stack;
            }
        }
        err.fail("", "a series with UID " + std::string(selector),
                 std::to_string(stacks.size()) + " other stacks");
    }
    if (!namedFile.empty()) {
        for (const DicomStack& stack : stacks) {
            if (holds(stack, namedFile)) {
                return stack;
            }
        }
        err.fail("", "a DICOM image file", "a file without an image DCMTK reads");
    }
    return stacks.front();
}

}  // namespace voxscope::core::medical
