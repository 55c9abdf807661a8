// Projects as a daily tool: every widget shows what an opened project file holds (and a saved
// copy reopens the same), opening one clears what the project before left on the Edit tab,
// unsaved changes are asked about before Open Project and Quit, and Save names the file so that
// it opens again.
#include <QDir>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QtTest>

#include "edit_runner.h"
#include "edit_workspace.h"
#ifdef TFS_STUDIO_HAVE_EXPORT
#include "export_dialog.h"
#endif
#include "gui_test_support.h"
#include "message_bar.h"
#include "segment_table.h"
#include "source_slot_widget.h"
#include "tfs/core/mask_ops.h"
#include "tfs/core/views.h"
#include "tfs/tf/tf_io.h"
#include "tfs/timeline/project.h"
#include "timeline_model.h"
#include "viewport_widget.h"

using namespace tfs;
using namespace tfs::gui;
using namespace tfs::gui::testing;

namespace {

QString presentation() { return samplePath("projects/ct-presentation.json"); }
QString skinBone() { return samplePath("projects/ct-skin-bone.json"); }

void compareCameras(const Camera& shown, const Camera& file) {
    QCOMPARE(shown.azimuth, file.azimuth);
    QCOMPARE(shown.elevation, file.elevation);
    QCOMPARE(shown.roll, file.roll);
    QCOMPARE(shown.zoom, file.zoom);
    QCOMPARE(shown.projection, file.projection);
    QCOMPARE(shown.viewAngle, file.viewAngle);
}

}  // namespace

class ProjectTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void openingShowsEveryValueOfTheFile();
    void openingClearsThePreviousProject();
    void unsavedChangesAreAskedForBeforeOpening();
    void savingAddsTheJsonExtension();
    void quittingAsksToo();
    void tracksSurviveSaving();
    void namedViewsTakeTheirVolumesAngles();
    void cleanupTestCase();

  private:
    /// Moves every widget away from what any sample project holds.
    void scramble();
    /// Checks that the widgets show `file`'s values (the caller tests for failure).
    void checkShows(const timeline::Animation& file);

    std::unique_ptr<MainWindow> window_;
    QTemporaryDir scratch_;
    MainWindow::UnsavedAnswer answer_ = MainWindow::UnsavedAnswer::Discard;
    QStringList asked_;  ///< the actions the unsaved-changes question named, in order
};

void ProjectTest::initTestCase() {
    isolate("tfstudio-project-tests");
    QVERIFY(scratch_.isValid());
    window_ = windowOnSampleVolume();
    QVERIFY(window_);
    window_->setUnsavedPrompt([this](const QString& action) {
        asked_ << action;
        return answer_;
    });
}

void ProjectTest::scramble() {
    TimelinePanel* panel = window_->timelinePanel();
    panel->frameSizeBox()->setValue(64);
    panel->fpsBox()->setValue(12);
    panel->distortionBox()->setValue(0.5);
    Camera odd;
    odd.azimuth = 30;
    odd.elevation = 10;
    odd.zoom = 0.8;
    window_->renders()->setCamera(odd, false);
}

void ProjectTest::checkShows(const timeline::Animation& file) {
    TimelinePanel* panel = window_->timelinePanel();
    QCOMPARE(panel->frameSizeBox()->value(), file.width);
    QCOMPARE(panel->fpsBox()->value(), file.fps);
    QCOMPARE(panel->distortionBox()->value(), file.fisheye ? file.fisheye->distortion : 0.0);
    const int focus = file.fisheye ? file.fisheye->focus : 0;
    QCOMPARE(panel->keyframeStrip()->currentRow(), focus);
    QCOMPARE(window_->timeline()->fisheyeFocus(), focus);
    QCOMPARE(panel->holdBox()->value(), file.keyframes[focus].hold);
    QCOMPARE(panel->keyframeStrip()->count(), int(file.keyframes.size()));
    for (int k = 0; k < int(file.keyframes.size()); ++k) {
        const QListWidgetItem* item = panel->keyframeStrip()->item(k);
        QCOMPARE(item->text(), QString::fromStdString(file.keyframes[k].label));
        QVERIFY2(item->toolTip().contains(timeline::toString(file.keyframes[k].role)),
                 qPrintable(item->toolTip()));
        QVERIFY2(item->toolTip().contains(QString("hold %1 s").arg(file.keyframes[k].hold)),
                 qPrintable(item->toolTip()));
    }
    SegmentTable* table = panel->segmentTable();
    QCOMPARE(table->rowCount(), int(file.segments.size()));
    for (int s = 0; s < int(file.segments.size()); ++s) {
        const timeline::Segment shown = table->segment(s);
        QCOMPARE(shown.method, file.segments[s].method);
        QCOMPARE(shown.frames, file.segments[s].frames);
        QCOMPARE(shown.easing, file.segments[s].easing);
    }
    compareCameras(window_->model()->camera(), file.camera);
    compareCameras(window_->editWorkspace()->viewport()->camera(), file.camera);
#ifdef TFS_STUDIO_HAVE_EXPORT
    ExportDialog* dialog = window_->exportDialog();
    // The export size is the dialog's own (1080p unless chosen; export_test checks a custom
    // size follows the project); the rate is the project's.
    QCOMPARE(dialog->fpsBox()->value(), file.fps);
#endif
}

void ProjectTest::openingShowsEveryValueOfTheFile() {
#ifdef TFS_STUDIO_HAVE_EXPORT
    QVERIFY(window_->exportDialog());  // made before the project: it must follow the opening
#endif
    const QStringList names = QDir(samplePath("projects")).entryList({"*.json"}, QDir::Files);
    QVERIFY(names.size() >= 2);
    for (const QString& name : names) {
        const QString path = samplePath("projects/" + name);
        const timeline::Animation file = timeline::loadProject(path.toStdString());
        scramble();
        QVERIFY2(window_->openProject(path), qPrintable(window_->messageBar()->text()));
        checkShows(file);
        if (QTest::currentTestFailed()) return qWarning("in %s", qPrintable(name));

        const QString copy = scratch_.filePath("copy-" + name);
        QVERIFY2(window_->saveProject(copy), qPrintable(window_->messageBar()->text()));
        scramble();
        QVERIFY(window_->openProject(copy));
        checkShows(file);
        if (QTest::currentTestFailed())
            return qWarning("in the saved copy of %s", qPrintable(name));
    }
}

void ProjectTest::openingClearsThePreviousProject() {
    StudioModel* model = window_->model();
    EditWorkspace* edit = window_->editWorkspace();
    QVERIFY(window_->openProject(skinBone()));
    // The first project's own state: one more source, a selection, an edit with its undo step,
    // its history entry and its status line.
    QVERIFY(model->addSourceFromFile(samplePath("tf/ct-skull-skin.json")));
    model->setEditSize(48);
    model->editSettings().generations = 2;
    model->editSettings().population = 6;
    QVERIFY(rendersIdle(*window_));
    model->setSourceMask(1, rectangleMask(48, 48, {12, 6, 24, 16}));
    edit->runEdit();
    QVERIFY(waitUntil([&] { return !edit->runner()->running(); }, 60000));
    QVERIFY2(model->undoStack()->count() > 0, qPrintable(window_->messageBar()->text()));
    QVERIFY(!edit->statusLabel()->text().isEmpty());
    QCOMPARE(int(model->sources().size()), 3);

    QVERIFY(window_->openProject(presentation()));
    const timeline::Animation file = timeline::loadProject(presentation().toStdString());
    QCOMPARE(int(model->sources().size()), int(file.keyframes.size()));
    QCOMPARE(int(model->history().size()), int(file.keyframes.size()));
    for (int k = 0; k < int(file.keyframes.size()); ++k) {
        const QString label = QString::fromStdString(file.keyframes[k].label);
        QCOMPARE(model->sources()[k].label, label);
        QVERIFY(!model->sources()[k].mask);
        QCOMPARE(serializeTransferFunction(model->sources()[k].tf),
                 serializeTransferFunction(file.keyframes[k].tf));
        QCOMPARE(model->history()[k].label, label);
    }
    QCOMPARE(serializeTransferFunction(*model->targetTf()),
             serializeTransferFunction(file.keyframes[0].tf));
    QCOMPARE(model->undoStack()->count(), 0);
    QVERIFY(!edit->slotWidget(int(file.keyframes.size())));
    QVERIFY(edit->slotWidget(int(file.keyframes.size()) - 1));
    QCOMPARE(edit->historyStrip()->count(), int(file.keyframes.size()));
    QVERIFY2(edit->statusLabel()->text().isEmpty(), qPrintable(edit->statusLabel()->text()));
    QCOMPARE(edit->progressBar()->value(), 0);
    QVERIFY(!window_->isModified());
}

void ProjectTest::unsavedChangesAreAskedForBeforeOpening() {
    TimelinePanel* panel = window_->timelinePanel();
    TimelineModel* timeline = window_->timeline();
    QVERIFY(window_->openProject(skinBone()));
    const QString work = scratch_.filePath("work.json");
    QVERIFY(window_->saveProject(work));
    QVERIFY(!window_->isModified());
    const double hold = timeline->keyframes()[panel->keyframeStrip()->currentRow()].hold;
    asked_.clear();

    panel->holdBox()->setValue(hold + 1.25);
    QVERIFY(window_->isModified());
    QVERIFY(window_->isWindowModified());
    answer_ = MainWindow::UnsavedAnswer::Cancel;
    QVERIFY(!window_->openProject(presentation()));
    QCOMPARE(asked_.size(), 1);
    QVERIFY2(asked_[0].contains("ct-presentation.json"), qPrintable(asked_[0]));
    QCOMPARE(window_->projectPath(), work);
    QCOMPARE(int(timeline->keyframes().size()), 2);
    QCOMPARE(timeline->keyframes()[panel->keyframeStrip()->currentRow()].hold, hold + 1.25);
    QVERIFY(window_->isModified());

    // Save: the change goes into the project's file, then the other project opens.
    answer_ = MainWindow::UnsavedAnswer::Save;
    QVERIFY(window_->openProject(presentation()));
    QCOMPARE(asked_.size(), 2);
    QCOMPARE(int(timeline->keyframes().size()), 3);
    const timeline::Animation saved = timeline::loadProject(work.toStdString());
    const int focus = saved.fisheye ? saved.fisheye->focus : 0;
    QCOMPARE(saved.keyframes[focus].hold, hold + 1.25);

    // Nothing changed since opening: no question.
    QVERIFY(window_->openProject(work));
    QCOMPARE(asked_.size(), 2);

    // Discard: an undoable change (a keyframe removed) is dropped, the file stays as it was.
    panel->keyframeStrip()->setCurrentRow(1);
    panel->removeKeyframeButton()->click();
    QCOMPARE(int(timeline->keyframes().size()), 1);
    QVERIFY(window_->isModified());
    answer_ = MainWindow::UnsavedAnswer::Discard;
    QVERIFY(window_->openProject(work));
    QCOMPARE(asked_.size(), 3);
    QCOMPARE(int(timeline->keyframes().size()), 2);
    QVERIFY(!window_->isModified());
}

// A version-2 project's camera, clipping and caption tracks have no controls yet: the studio
// keeps them, so a saved copy holds the same tracks.
void ProjectTest::tracksSurviveSaving() {
    const QString cutaway = samplePath("projects/ct-cutaway.json");
    const timeline::Animation file = timeline::loadProject(cutaway.toStdString());
    QVERIFY(window_->openProject(cutaway));
    const QString copy = scratch_.filePath("cutaway-copy.json");
    QVERIFY2(window_->saveProject(copy), qPrintable(window_->messageBar()->text()));
    const timeline::Animation saved = timeline::loadProject(copy.toStdString());
    QCOMPARE(saved.tracks.camera.size(), file.tracks.camera.size());
    QVERIFY(saved.tracks.camera[0].turntable.has_value());
    QCOMPARE(saved.tracks.camera[0].turntable->degrees, 360.0);
    QCOMPARE(saved.tracks.clipping.size(), file.tracks.clipping.size());
    QCOMPARE(saved.tracks.clipping[1].clipping.planes[0].d,
             file.tracks.clipping[1].clipping.planes[0].d);
    QVERIFY(saved.tracks.clipping[1].clipping.cap);
    QCOMPARE(saved.tracks.captions.size(), file.tracks.captions.size());
    QCOMPARE(saved.tracks.captions[1].text, file.tracks.captions[1].text);
    // A second project replaces the tracks with its own (none).
    QVERIFY(window_->openProject(skinBone()));
    const QString plain = scratch_.filePath("plain.json");
    QVERIFY(window_->saveProject(plain));
    QVERIFY(timeline::loadProject(plain.toStdString()).tracks.camera.empty());
}

// A project written by hand with named views ("view": "left") on an oriented volume: the studio
// shows the view the CLI renders, and its tweens and exports use the keys' named views too.
void ProjectTest::namedViewsTakeTheirVolumesAngles() {
    const QString project = scratch_.filePath("named-views.json");
    QFile f(project);
    QVERIFY(f.open(QIODevice::WriteOnly));
    const auto path = [](const char* p) { return samplePath(p).toStdString(); };
    const std::string text = R"({"version": 2, "volume": ")" + path("data/ct-head-oriented.nhdr") +
                             R"(", "camera": {"view": "left", "zoom": 1.2}, "size": [64, 64],
        "fps": 10, "tracks": {"tf": [{"time": 0, "tf": ")" +
                             path("tf/ct-skin.json") + R"("}, {"time": 1, "tf": ")" +
                             path("tf/ct-bone.json") +
                             R"("}], "camera": [{"time": 0, "camera": {"view": "superior"}},
        {"time": 1, "camera": {"view": "anterior"}}]}})";
    f.write(text.c_str());
    f.close();
    QVERIFY2(window_->openProject(project), qPrintable(window_->messageBar()->text()));
    StudioModel* model = window_->model();
    QVERIFY(waitUntil([&] { return !model->loading() && model->volume(); }, 60000));
    const Volume& volume = model->volume()->volume();
    QVERIFY(volume.orientationKnown);
    Camera base;
    base.zoom = 1.2;
    const Camera left = viewCamera(volume, NamedView::Left, base);
    QCOMPARE(model->camera().azimuth, left.azimuth);
    QCOMPARE(model->camera().elevation, left.elevation);
    QCOMPARE(model->camera().zoom, 1.2);
    const timeline::Animation a = window_->timeline()->toAnimation(*model);
    QCOMPARE(int(a.tracks.camera.size()), 2);
    const Camera superior = viewCamera(volume, NamedView::Superior, a.tracks.camera[0].camera);
    QCOMPARE(a.tracks.camera[0].camera.elevation, superior.elevation);
    QCOMPARE(a.tracks.camera[0].camera.azimuth, superior.azimuth);
    // Unresolved, both keys would keep the default angles: the two views are 90 degrees apart.
    const Camera& a0 = a.tracks.camera[0].camera;
    const Camera& a1 = a.tracks.camera[1].camera;
    const double apart = std::abs(a0.azimuth - a1.azimuth) + std::abs(a0.elevation - a1.elevation) +
                         std::abs(a0.roll - a1.roll);
    QVERIFY2(apart > 45.0, qPrintable(QString("superior %1/%2/%3, anterior %4/%5/%6")
                                          .arg(a0.azimuth)
                                          .arg(a0.elevation)
                                          .arg(a0.roll)
                                          .arg(a1.azimuth)
                                          .arg(a1.elevation)
                                          .arg(a1.roll)));
}

void ProjectTest::savingAddsTheJsonExtension() {
    QVERIFY(window_->openProject(presentation()));
    const QString bare = scratch_.filePath("no-extension");
    QVERIFY2(window_->saveProject(bare), qPrintable(window_->messageBar()->text()));
    QVERIFY(!QFile::exists(bare));
    QVERIFY(QFile::exists(bare + ".json"));
    QCOMPARE(window_->projectPath(), bare + ".json");
    const QString named = scratch_.filePath("named.json");
    QVERIFY(window_->saveProject(named));
    QVERIFY(QFile::exists(named));
    QVERIFY(!QFile::exists(named + ".json"));

    // What the command line does with a file: the saved one opens as a project again.
    window_->timeline()->setFrameSize(48);
    window_->messageBar()->hide();
    window_->openPath(bare + ".json");
    QVERIFY2(!window_->messageBar()->isVisible(), qPrintable(window_->messageBar()->text()));
    QCOMPARE(window_->projectPath(), bare + ".json");
    QCOMPARE(window_->timeline()->frameSize(), 256);
    QVERIFY(!window_->model()->loading());  // not taken for a volume
}

void ProjectTest::quittingAsksToo() {
    QVERIFY(window_->openProject(skinBone()));
    asked_.clear();
    window_->timelinePanel()->distortionBox()->setValue(2.0);
    QVERIFY(window_->isModified());
    answer_ = MainWindow::UnsavedAnswer::Cancel;
    QVERIFY(!window_->close());
    QCOMPARE(asked_.size(), 1);
    QVERIFY(window_->isVisible());
    QCOMPARE(window_->timeline()->fisheyeDistortion(), 2.0);
    answer_ = MainWindow::UnsavedAnswer::Discard;
    QVERIFY(window_->close());
    QCOMPARE(asked_.size(), 2);
}

void ProjectTest::cleanupTestCase() { window_.reset(); }

QTEST_MAIN(ProjectTest)
#include "project_test.moc"
