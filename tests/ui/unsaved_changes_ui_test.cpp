// Nothing is lost: a save that fails says so and keeps the old file and the edits, and every
// action that would drop unsaved edits (closing the window, File > New, File > Open scene,
// replacing the volume) asks first.
#include <gtest/gtest.h>

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "aborting_dicom.h"
#include "file_size_limit.h"
#include "modal_answerer.h"
#include "shown_window.h"
#include "ui/document/scene_document.h"
#include "ui/loading/volume_loader.h"
#include "ui/panels/render_settings_panel.h"
#include "ui/shell/main_window.h"
#include "ui/transfer/transfer_function_panel.h"

namespace voxscope::ui {
namespace {

using test::FileSizeLimit;
using test::ModalAnswerer;

std::string readFile(const QString& path) {
    std::ifstream in(path.toStdString(), std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The question "save first?" gets `answer`; any other message box (the error of a failed
// save) gets OK.
ModalAnswerer::Choose answerSaveQuestion(QMessageBox::StandardButton answer) {
    return [answer](QMessageBox& box) -> QAbstractButton* {
        if (box.button(QMessageBox::Discard)) {
            return box.button(answer);
        }
        return box.button(QMessageBox::Ok);
    };
}

class UnsavedChangesTest : public testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(m_scratch.isValid());
        m_window = test::showMainWindow();
    }
    void TearDown() override { test::closeWithoutAsking(m_window); }

    SceneDocument& document() { return m_window->document(); }

    // A scene saved to scene.json, then edited: the file holds one node, the document two.
    QString savedThenEdited() {
        const QString path = m_scratch.filePath("scene.json");
        document().addNode(core::NodeKind::Cube, "saved cube");
        document().save(path, {});
        EXPECT_FALSE(document().isModified());
        document().addNode(core::NodeKind::Sphere, "unsaved sphere");
        EXPECT_TRUE(document().isModified());
        return path;
    }

    QStringList filesInScratch() const { return QDir(m_scratch.path()).entryList(QDir::Files); }

    QTemporaryDir m_scratch;
    std::unique_ptr<MainWindow> m_window;
};

TEST_F(UnsavedChangesTest, AFailedSaveShowsTheErrorAndKeepsTheOldFileAndTheEdits) {
    const QString path = savedThenEdited();
    const std::string old = readFile(path);
    ModalAnswerer answerer(ModalAnswerer::press(QMessageBox::Ok));
    {
        const FileSizeLimit limit(64);  // the scene is longer than that
        test::fileMenuAction(*m_window, "&Save")->trigger();
    }
    ASSERT_EQ(answerer.seen().size(), 1u);
    EXPECT_EQ(answerer.seen().front().title, "Cannot save scene");
    EXPECT_TRUE(answerer.seen().front().text.contains(path));
    EXPECT_TRUE(answerer.seen().front().text.contains(std::strerror(EFBIG)))
        << answerer.seen().front().text.toStdString();
    EXPECT_EQ(readFile(path), old);
    EXPECT_EQ(filesInScratch(), QStringList{"scene.json"});  // no temporary file left behind
    EXPECT_TRUE(document().isModified());
    EXPECT_TRUE(m_window->isWindowModified());
    // With room again, the same action saves.
    test::fileMenuAction(*m_window, "&Save")->trigger();
    EXPECT_EQ(answerer.seen().size(), 1u);
    EXPECT_FALSE(document().isModified());
    EXPECT_NE(readFile(path), old);
}

TEST_F(UnsavedChangesTest, AFailedTransferFunctionSaveKeepsTheOldFile) {
    const QString path = m_scratch.filePath("tf.json");
    ASSERT_TRUE(m_window->transferFunctionPanel()->saveTo(path));
    const std::string old = readFile(path);
    m_window->transferFunctionPanel()->smooth();
    ModalAnswerer answerer(ModalAnswerer::press(QMessageBox::Ok));
    {
        const FileSizeLimit limit(64);
        EXPECT_FALSE(m_window->transferFunctionPanel()->saveTo(path));
    }
    ASSERT_EQ(answerer.seen().size(), 1u);
    EXPECT_EQ(answerer.seen().front().title, "Cannot save transfer function");
    EXPECT_TRUE(answerer.seen().front().text.contains(path));
    EXPECT_EQ(readFile(path), old);
    EXPECT_EQ(filesInScratch(), QStringList{"tf.json"});
}

TEST_F(UnsavedChangesTest, ClosingAsksAndCancelKeepsTheWindowAndTheEdits) {
    document().addNode(core::NodeKind::Torus, "unsaved torus");
    {
        ModalAnswerer answerer(answerSaveQuestion(QMessageBox::Cancel));
        EXPECT_FALSE(m_window->close());
        ASSERT_EQ(answerer.seen().size(), 1u);
        EXPECT_EQ(answerer.seen().front().title, "Unsaved changes");
    }
    EXPECT_TRUE(m_window->isVisible());
    EXPECT_EQ(document().scene().size(), 1u);
    EXPECT_TRUE(document().isModified());
    ModalAnswerer answerer(answerSaveQuestion(QMessageBox::Discard));
    EXPECT_TRUE(m_window->close());
    EXPECT_EQ(answerer.seen().size(), 1u);
}

TEST_F(UnsavedChangesTest, SaveInTheCloseQuestionThatFailsKeepsTheWindowOpen) {
    const QString path = savedThenEdited();
    const std::string old = readFile(path);
    ModalAnswerer answerer(answerSaveQuestion(QMessageBox::Save));
    {
        const FileSizeLimit limit(64);
        EXPECT_FALSE(m_window->close());
    }
    ASSERT_EQ(answerer.seen().size(), 2u);  // the question, then the error
    EXPECT_EQ(answerer.seen()[1].title, "Cannot save scene");
    EXPECT_TRUE(m_window->isVisible());
    EXPECT_TRUE(document().isModified());
    EXPECT_EQ(readFile(path), old);
}

TEST_F(UnsavedChangesTest, NewAndOpenSceneAskFirst) {
    document().addNode(core::NodeKind::Cone, "unsaved cone");
    {
        ModalAnswerer answerer(answerSaveQuestion(QMessageBox::Cancel));
        test::fileMenuAction(*m_window, "&New")->trigger();
        EXPECT_EQ(document().scene().size(), 1u);
        // Cancel in the question: no file dialog follows.
        test::fileMenuAction(*m_window, "&Open scene...")->trigger();
        EXPECT_EQ(document().scene().size(), 1u);
        ASSERT_EQ(answerer.seen().size(), 2u);
        EXPECT_EQ(answerer.seen()[0].title, "Unsaved changes");
        EXPECT_EQ(answerer.seen()[1].title, "Unsaved changes");
    }
    ModalAnswerer answerer(answerSaveQuestion(QMessageBox::Discard));
    test::fileMenuAction(*m_window, "&New")->trigger();
    EXPECT_EQ(document().scene().size(), 0u);
    EXPECT_FALSE(document().isModified());
}

// Render settings are saved with the scene, so changing them is an edit like any other: it
// marks the scene modified, the close question guards it, and undo takes it back.
TEST_F(UnsavedChangesTest, ARenderSettingsChangeIsAnUnsavedEditThatUndoTakesBack) {
    ASSERT_FALSE(document().isModified());
    m_window->renderSettingsPanel()->modeBox()->setCurrentIndex(
        int(core::RenderMode::MaximumIntensityProjection));
    EXPECT_EQ(document().renderSettings().mode, core::RenderMode::MaximumIntensityProjection);
    EXPECT_TRUE(document().isModified());
    {
        ModalAnswerer answerer(answerSaveQuestion(QMessageBox::Cancel));
        EXPECT_FALSE(m_window->close());
        EXPECT_EQ(answerer.seen().size(), 1u);
    }
    document().undoStack().undo();
    EXPECT_EQ(document().renderSettings().mode, core::RenderMode::DirectVolumeRendering);
    EXPECT_EQ(m_window->renderSettingsPanel()->modeBox()->currentIndex(),
              int(core::RenderMode::DirectVolumeRendering));
    EXPECT_FALSE(document().isModified());
}

TEST_F(UnsavedChangesTest, ReplacingTheVolumeAsksFirst) {
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    m_window->openVolume("phantom:marschner-lobb:16");
    ASSERT_TRUE(finished.wait(30000));
    const auto before = document().loadedVolume().volume;
    ModalAnswerer answerer(ModalAnswerer::press(QMessageBox::No));
    // Asked once the new volume has been read (a file that is no volume gets its error alone).
    m_window->openVolume("phantom:marschner-lobb:20", true);
    ASSERT_TRUE(finished.wait(30000));
    ASSERT_EQ(answerer.seen().size(), 1u);
    EXPECT_EQ(answerer.seen().front().title, "Replace the volume?");
    EXPECT_FALSE(m_window->volumeLoader()->isRunning());
    EXPECT_EQ(document().loadedVolume().volume, before);
}

// A file that is not a volume (text renamed .raw) gets its error alone: no question about
// replacing the volume first, and no progress dialog over the message, even once the dialog's
// 400 ms have passed.
TEST_F(UnsavedChangesTest, AFileThatIsNoVolumeGetsItsErrorAloneWithoutAProgressDialog) {
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    m_window->openVolume("phantom:marschner-lobb:16");
    ASSERT_TRUE(finished.wait(30000));
    const QTemporaryDir scratch;
    const QString notAVolume = scratch.filePath("notes.raw");
    QFile file(notAVolume);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly));
    file.write("These are my notes, not a volume.\nSecond line.\n");
    file.close();
    bool progressOverTheMessage = false;
    ModalAnswerer answerer([&](QMessageBox& box) {
        QTest::qWait(700);  // longer than the progress dialog's minimum duration
        for (QWidget* widget : QApplication::allWidgets()) {
            progressOverTheMessage |= qobject_cast<QProgressDialog*>(widget) && widget->isVisible();
        }
        return box.button(QMessageBox::Ok);
    });
    m_window->openVolume(notAVolume, true);
    ASSERT_TRUE(finished.wait(30000));
    ASSERT_EQ(answerer.seen().size(), 1u);
    EXPECT_EQ(answerer.seen().front().title, "Cannot open volume");
    EXPECT_TRUE(answerer.seen().front().text.contains("notes.raw"));
    EXPECT_FALSE(progressOverTheMessage);
}

// A file that makes the DICOM library abort takes only the reader's process down: the window
// says so and keeps the scene with its unsaved edits and its volume.
TEST_F(UnsavedChangesTest, AFileThatMakesTheDicomLibraryAbortLeavesTheSceneAsItWas) {
    QSignalSpy finished(m_window->volumeLoader(), &VolumeLoader::finished);
    m_window->openVolume("phantom:marschner-lobb:16");
    ASSERT_TRUE(finished.wait(30000));
    const auto before = document().loadedVolume().volume;
    savedThenEdited();
    const QString dose = m_scratch.filePath("dose.dcm");
    std::ofstream(dose.toStdString(), std::ios::binary)
        << voxscope::test::rtDoseWithoutNumberOfFrames();
    ModalAnswerer answerer(answerSaveQuestion(QMessageBox::Cancel));
    m_window->openVolume(dose, true);
    ASSERT_TRUE(finished.wait(30000));
    ASSERT_EQ(answerer.seen().size(), 1u);
    EXPECT_EQ(answerer.seen().front().title, "Cannot open volume");
    EXPECT_TRUE(answerer.seen().front().text.contains("dose.dcm"));
    EXPECT_TRUE(answerer.seen().front().text.contains("abort (SIGABRT)"));
    EXPECT_TRUE(document().isModified());
    EXPECT_EQ(document().loadedVolume().volume, before);
}

}  // namespace
}  // namespace voxscope::ui
