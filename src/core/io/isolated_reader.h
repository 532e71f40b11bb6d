#pragma once

// The medical readers in a child process (voxscope-read), where a library's assertion or crash
// ends the child and not the program (contracts section 6: no file can take the program down).
// Everything outside core/io/medical reads medical files through these.
#include <filesystem>
#include <vector>

#include "core/base/input_error.h"
#include "core/io/child_process.h"
#include "core/io/medical/medical_volume.h"

namespace voxscope::core {

/// The reader process ended without an answer: a library aborted or crashed on the file, or the
/// process exited early. Its message is the one-line refusal; exit() says how it ended.
class ReaderStopped : public InputError {
public:
    ReaderStopped(const std::string& message, ChildExit exit) : InputError(message), m_exit(exit) {}
    ChildExit exit() const { return m_exit; }

private:
    ChildExit m_exit;
};

/// readMedicalVolume, run in voxscope-read. The voxels come straight into the returned Volume's
/// buffer. Throws InputError with the reader's own one-line refusal, or one naming the file and
/// the library that aborted or crashed on it; LoadCancelled (the child killed at once, even
/// inside a library call) when progress returns false. progress is also called about every
/// 100 ms with the last fraction, so that a cancel need not wait for the next image.
MedicalVolume readMedicalVolumeIsolated(const std::filesystem::path& path,
                                        const MedicalReadOptions& options = {});

/// findDicomSeries, run in voxscope-read; errors as readMedicalVolumeIsolated's.
std::vector<SeriesSummary> findDicomSeriesIsolated(const std::filesystem::path& path);

/// voxscope-read beside the running executable, else the one of the build tree (tests and
/// fuzzers run from folders below it).
std::filesystem::path medicalReaderProgram();

}  // namespace voxscope::core
