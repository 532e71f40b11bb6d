#include "ui/document/volume_facts.h"

#include <QDir>
#include <QFileInfo>
#include <QObject>

#include "core/volume/downsample.h"

namespace voxscope::ui {

namespace {

QString number(double value) { return QString::number(value, 'g', 6); }

}  // namespace

VolumeFacts volumeFacts(const core::Volume& volume) {
    const glm::vec3 spacing = volume.spacing();
    VolumeFacts facts;
    facts.voxels =
        QObject::tr("%1 voxels").arg(QString::fromStdString(core::formatDims(volume.dims())));
    const QString spacingText = QObject::tr("spacing %1 x %2 x %3")
                                    .arg(number(spacing.x), number(spacing.y), number(spacing.z));
    if (volume.patient()) {
        // A medical file's spacing is in mm (contracts section 5); a raw file's has no unit.
        const glm::vec3 size = glm::vec3(volume.dims()) * spacing;
        facts.size = QObject::tr("%1 x %2 x %3 mm (%4 mm)")
                         .arg(number(size.x), number(size.y), number(size.z), spacingText);
    } else {
        facts.size = spacingText;
    }
    const core::DataUnits& units = volume.units();
    facts.values = QObject::tr("%1 to %2 (%3-bit)")
                       .arg(number(units.value(volume.valueRange().min)),
                            number(units.value(volume.valueRange().max)))
                       .arg(core::bitsPerVoxel(volume.type()));
    return facts;
}

QString volumeSummary(const core::Volume& volume) {
    const VolumeFacts facts = volumeFacts(volume);
    return QObject::tr("%1, %2, values %3").arg(facts.voxels, facts.size, facts.values);
}

QString volumeName(const QString& source) {
    const QFileInfo file(source);
    if (file.isDir()) {
        return QDir(source).dirName();  // also where the path ends in a slash
    }
    QString name = file.fileName();
    if (name.endsWith(".gz", Qt::CaseInsensitive)) {
        name.chop(3);
    }
    const qsizetype dot = name.lastIndexOf('.');
    return dot > 0 ? name.left(dot) : name;
}

}  // namespace voxscope::ui
