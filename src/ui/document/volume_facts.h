#pragma once

#include <QString>

#include "core/volume/volume.h"

namespace voxscope::ui {

/// What the properties dock and the status bar say of a volume, in words a person reads.
struct VolumeFacts {
    QString voxels;  // "256x256x113 voxels"
    QString size;    // "spacing 1 x 1 x 2" (raw), "256 x 256 x 226 mm (spacing 1 x 1 x 2 mm)"
    QString values;  // "-1024 to 2248 (16-bit)": in data units, after the file's rescale
};

VolumeFacts volumeFacts(const core::Volume& volume);

/// The three joined, for the status bar.
QString volumeSummary(const core::Volume& volume);

/// The name a volume's node takes from its source: a file's name without its extension, the
/// compressed kind's two included ("T1.nii.gz" is "T1"), a folder's whole name (a DICOM
/// series folder "MR.1.2" keeps its dots), a phantom's source as it is.
QString volumeName(const QString& source);

}  // namespace voxscope::ui
