// The camera as a user moves it: a turntable drag keeps the head upright (the sample CT's
// superior axis up the image), a drag or a turn of the wheel is one undo step, view buttons and
// the best viewpoint are undoable too, and the best viewpoint reports the angles of the view it
// shows. A volume opens on its standard view (anterior with a patient frame, as in a fresh
// studio) whatever the last one was turned to, unless a project brings its own camera.
#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>

#include "edit_workspace.h"
#include "gui_test_support.h"
#include "tfs/core/vec3.h"
#include "tfs/core/views.h"
#include "tfs/timeline/project.h"
#include "viewport_widget.h"

using namespace tfs;
using namespace tfs::gui;
using namespace tfs::gui::testing;

namespace {

bool sameCamera(const Camera& a, const Camera& b) { return a == b; }

}  // namespace

class CameraTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void turntableDragKeepsTheHeadUpAndUndoes();
    void trackballDragMayRollTheView();
    void wheelTurnIsOneUndoStep();
    void viewButtonsAreUndoable();
    void middleDragPans();
    void bestViewpointReportsTheShownAngles();
    void bestViewpointRanksWhatTheClippingKeeps();
    void resetReturnsToTheOpeningView();
    void openingAVolumeShowsItsStandardView();
    void cleanupTestCase();

  private:
    void drag(Qt::MouseButton button, QPoint by);

    std::unique_ptr<MainWindow> window_;
};

void CameraTest::initTestCase() {
    isolate("tfstudio-camera-tests");
    window_ = windowOnSampleVolume();
    QVERIFY(window_);
    QVERIFY(rendersIdle(*window_));
}

void CameraTest::drag(Qt::MouseButton button, QPoint by) {
    ViewportWidget* viewport = window_->editWorkspace()->viewport();
    const QPoint c = viewport->rect().center();
    QTest::mousePress(viewport, button, {}, c);
    // Several small moves: the undo step must cover the drag, not the last event.
    for (int i = 1; i <= 4; ++i) QTest::mouseMove(viewport, c + by * i / 4);
    QTest::mouseRelease(viewport, button, {}, c + by);
}

void CameraTest::turntableDragKeepsTheHeadUpAndUndoes() {
    StudioModel* model = window_->model();
    window_->editWorkspace()->findChild<QComboBox*>("orbit-mode")->setCurrentIndex(0);
    window_->editWorkspace()->findChild<QPushButton*>("view-anterior")->click();
    QVERIFY(rendersIdle(*window_));
    const Camera before = model->camera();
    const int steps = model->undoStack()->index();
    const auto up = superiorAxis(model->volume()->volume());
    drag(Qt::LeftButton, {80, 0});
    drag(Qt::LeftButton, {30, 40});
    QCOMPARE(model->undoStack()->index(), steps + 2);
    const CameraFrame f = makeFrame(model->camera(), {0, 0, 0}, 1.0);
    QVERIFY(std::abs(dot(f.right, up)) < 1e-9);  // no roll: the horizon stays level
    QVERIFY(dot(f.up, up) > 0.5);                // and the head up
    // A horizontal drag turns about the superior axis: the view is no longer anterior.
    const PatientAngles turned = patientAngles(model->volume()->volume(), model->camera());
    QVERIFY(std::abs(turned.azimuth) > 20.0);
    QVERIFY(turned.elevation > 5.0);
    QVERIFY(rendersIdle(*window_));
    model->undoStack()->undo();
    model->undoStack()->undo();
    QVERIFY(sameCamera(model->camera(), before));
    QVERIFY(sameCamera(window_->editWorkspace()->viewport()->camera(), before));
    QVERIFY(rendersIdle(*window_));
    QCOMPARE(window_->renders()->lastViewportSize(), window_->renders()->fullViewportSize());
}

void CameraTest::trackballDragMayRollTheView() {
    StudioModel* model = window_->model();
    auto* orbit = window_->editWorkspace()->findChild<QComboBox*>("orbit-mode");
    orbit->setCurrentIndex(1);
    QCOMPARE(orbitMode(), OrbitMode::Trackball);
    const auto up = superiorAxis(model->volume()->volume());
    // Up and then sideways: a trackball turns about the image's axes, so the horizon tilts.
    drag(Qt::LeftButton, {0, 120});
    drag(Qt::LeftButton, {120, 0});
    const CameraFrame f = makeFrame(model->camera(), {0, 0, 0}, 1.0);
    QVERIFY(std::abs(dot(f.right, up)) > 0.1);
    orbit->setCurrentIndex(0);
    QCOMPARE(orbitMode(), OrbitMode::Turntable);
    // The turntable straightens it on the next drag.
    drag(Qt::LeftButton, {2, 0});
    QVERIFY(std::abs(dot(makeFrame(model->camera(), {0, 0, 0}, 1.0).right, up)) < 1e-9);
    QVERIFY(rendersIdle(*window_));
}

void CameraTest::wheelTurnIsOneUndoStep() {
    StudioModel* model = window_->model();
    ViewportWidget* viewport = window_->editWorkspace()->viewport();
    const Camera before = model->camera();
    const int steps = model->undoStack()->index();
    const QPoint c = viewport->rect().center();
    for (int i = 0; i < 3; ++i) {
        QWheelEvent wheel(c, viewport->mapToGlobal(c), {}, {0, 120}, Qt::NoButton, {},
                          Qt::NoScrollPhase, false);
        QCoreApplication::sendEvent(viewport, &wheel);
    }
    QCOMPARE(model->undoStack()->index(), steps + 1);
    QVERIFY(std::abs(model->camera().zoom - before.zoom * std::pow(1.1, 3)) < 1e-9);
    // A right drag up the screen zooms in too, as one more step.
    drag(Qt::RightButton, {0, -40});
    QCOMPARE(model->undoStack()->index(), steps + 2);
    QVERIFY(model->camera().zoom > before.zoom * std::pow(1.1, 3) * 1.2);
    model->undoStack()->undo();
    model->undoStack()->undo();
    QVERIFY(sameCamera(model->camera(), before));
    QVERIFY(rendersIdle(*window_));
}

void CameraTest::viewButtonsAreUndoable() {
    StudioModel* model = window_->model();
    const Camera before = model->camera();
    const int steps = model->undoStack()->index();
    window_->editWorkspace()->findChild<QPushButton*>("view-left")->click();
    QCOMPARE(model->undoStack()->index(), steps + 1);
    const PatientAngles left = patientAngles(model->volume()->volume(), model->camera());
    QVERIFY(std::abs(left.azimuth - 90.0) < 1e-6);
    QVERIFY(rendersIdle(*window_));
    model->undoStack()->undo();
    QVERIFY(sameCamera(model->camera(), before));
    QVERIFY(rendersIdle(*window_));
}

void CameraTest::middleDragPans() {
    StudioModel* model = window_->model();
    const Camera before = model->camera();
    const int steps = model->undoStack()->index();
    drag(Qt::MiddleButton, {40, -20});
    QCOMPARE(model->undoStack()->index(), steps + 1);
    // The volume follows the cursor: right and up on the screen, so the view moved left, down.
    QVERIFY(model->camera().panX < before.panX - 0.01);
    QVERIFY(model->camera().panY < before.panY - 0.005);
    QCOMPARE(model->camera().azimuth, before.azimuth);  // a pan turns nothing
    // Shift+left drag pans too.
    ViewportWidget* viewport = window_->editWorkspace()->viewport();
    const QPoint c = viewport->rect().center();
    QTest::mousePress(viewport, Qt::LeftButton, Qt::ShiftModifier, c);
    QTest::mouseMove(viewport, c + QPoint(-40, 20));
    QTest::mouseRelease(viewport, Qt::LeftButton, Qt::ShiftModifier, c + QPoint(-40, 20));
    QVERIFY(std::abs(model->camera().panX - before.panX) < 1e-9);
    QCOMPARE(model->camera().azimuth, before.azimuth);
    // A standard view is centred again.
    window_->editWorkspace()->findChild<QPushButton*>("view-anterior")->click();
    QCOMPARE(model->camera().panX, 0.0);
    QVERIFY(rendersIdle(*window_));
    for (int i = 0; i < 3; ++i) model->undoStack()->undo();
    QVERIFY(sameCamera(model->camera(), before));
    QVERIFY(rendersIdle(*window_));
}

void CameraTest::bestViewpointReportsTheShownAngles() {
    StudioModel* model = window_->model();
    EditWorkspace* edit = window_->editWorkspace();
    const int steps = model->undoStack()->index();
    edit->bestViewpoint();
    QVERIFY(
        waitUntil([&] { return edit->statusLabel()->text().startsWith("best viewpoint"); }, 60000));
    QCOMPARE(model->undoStack()->index(), steps + 1);
    const PatientAngles shown = patientAngles(model->volume()->volume(), model->camera());
    const QString text = edit->statusLabel()->text();
    QVERIFY2(text.contains(QString("azimuth %1 ").arg(shown.azimuth, 0, 'f', 0)), qPrintable(text));
    QVERIFY2(text.contains(QString("elevation %1 ").arg(shown.elevation, 0, 'f', 0)),
             qPrintable(text));
    // Upright: the sample CT's superior axis points up the image.
    const auto up = superiorAxis(model->volume()->volume());
    const CameraFrame f = makeFrame(model->camera(), {0, 0, 0}, 1.0);
    if (std::abs(shown.elevation) < 89.0) QVERIFY(dot(f.up, up) > 0.0);
    QVERIFY(rendersIdle(*window_));
    model->undoStack()->undo();
    QVERIFY(rendersIdle(*window_));
}

// The search gets the view's clipping: a crop box around a corner of air leaves it nothing to
// rank (it once searched the whole volume and turned the camera anyway).
void CameraTest::bestViewpointRanksWhatTheClippingKeeps() {
    StudioModel* model = window_->model();
    EditWorkspace* edit = window_->editWorkspace();
    const Volume& v = model->volume()->volume();
    Clipping corner;
    corner.box = CropBox{
        {v.origin[0], v.origin[0] + 8, v.origin[1], v.origin[1] + 8, v.origin[2], v.origin[2] + 8}};
    model->setClipping(corner);
    QVERIFY(rendersIdle(*window_));
    const Camera before = model->camera();
    const int steps = model->undoStack()->index();
    QSignalSpy errors(model, &StudioModel::error);
    edit->bestViewpoint();
    QVERIFY(waitUntil([&] { return errors.count() > 0; }, 60000));
    const QString message = errors.front().front().toString();
    QVERIFY2(message.contains("clipping keeps"), qPrintable(message));
    QCOMPARE(model->undoStack()->index(), steps);
    QVERIFY(sameCamera(model->camera(), before));
    model->setClipping({});
    QVERIFY(rendersIdle(*window_));
}

void CameraTest::resetReturnsToTheOpeningView() {
    StudioModel* model = window_->model();
    drag(Qt::LeftButton, {70, -25});
    drag(Qt::MiddleButton, {20, 10});
    const Camera turned = model->camera();
    QVERIFY(!sameCamera(turned, model->standardCamera()));
    const int steps = model->undoStack()->index();
    window_->editWorkspace()->findChild<QPushButton*>("view-reset")->click();
    QCOMPARE(model->undoStack()->index(), steps + 1);
    // The sample CT has no patient frame: a fresh studio's first view.
    QVERIFY(sameCamera(model->camera(), StudioModel().camera()));
    QVERIFY(rendersIdle(*window_));
    model->undoStack()->undo();
    QVERIFY(sameCamera(model->camera(), turned));
    QVERIFY(rendersIdle(*window_));
}

void CameraTest::openingAVolumeShowsItsStandardView() {
    StudioModel* model = window_->model();
    const auto open = [&](const QString& path, bool viaProject = false) {
        if (viaProject)
            window_->openProject(path);
        else
            window_->openVolume(path);
        return waitUntil([&] { return !model->loading(); }, 60000) && rendersIdle(*window_);
    };
    const QString oriented = samplePath("data/ct-head-oriented.nhdr");
    drag(Qt::LeftButton, {90, 30});  // the sample CT turned away from its first view
    const int steps = model->undoStack()->count(), at = model->undoStack()->index();
    QVERIFY(open(oriented));
    QCOMPARE(QFileInfo(model->volumePath()), QFileInfo(oriented));
    const Volume& volume = model->volume()->volume();
    QVERIFY(volume.orientationKnown);
    const PatientAngles angles = patientAngles(volume, model->camera());
    QVERIFY2(
        std::abs(angles.azimuth) < 1e-6 && std::abs(angles.elevation) < 1e-6,
        qPrintable(QString("azimuth %1, elevation %2").arg(angles.azimuth).arg(angles.elevation)));
    const CameraFrame f = makeFrame(model->camera(), {0, 0, 0}, 1.0);
    QVERIFY(dot(f.up, superiorAxis(volume)) > 1 - 1e-9);  // head up
    QCOMPARE(model->camera().panX, 0.0);
    QVERIFY(sameCamera(window_->editWorkspace()->viewport()->camera(), model->camera()));
    // Opening is no undo step, and the camera it sets is part of it.
    QCOMPARE(model->undoStack()->count(), steps);
    QCOMPARE(model->undoStack()->index(), at);

    // Back on the sample CT (no patient frame), turned again: the first view of a fresh studio.
    drag(Qt::LeftButton, {-60, 20});
    QVERIFY(open(samplePath("data/ct-head.nhdr")));
    QVERIFY(sameCamera(model->camera(), StudioModel().camera()));

    // A project opens in the camera it was saved with, on a volume other than the open one too.
    timeline::Animation project =
        timeline::loadProject(samplePath("projects/ct-skin-bone.json").toStdString());
    project.volume = oriented.toStdString();
    project.camera.azimuth = 37;
    project.camera.elevation = -12;
    project.camera.zoom = 0.9;
    QTemporaryDir dir;
    const QString path = dir.filePath("oriented.json");
    timeline::saveProject(path.toStdString(), project);
    window_->setUnsavedPrompt([](const QString&) { return MainWindow::UnsavedAnswer::Discard; });
    QVERIFY(open(path, true));
    QCOMPARE(QFileInfo(model->volumePath()), QFileInfo(oriented));
    QCOMPARE(model->camera().azimuth, 37.0);
    QCOMPARE(model->camera().elevation, -12.0);
    QCOMPARE(model->camera().zoom, 0.9);
}

void CameraTest::cleanupTestCase() { window_.reset(); }

QTEST_MAIN(CameraTest)
#include "camera_test.moc"
