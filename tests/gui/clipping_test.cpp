// The studio's clipping as a user meets it: a half-space set in the clipping panel cuts the
// target view and the source images at the plane (and the edit request carries it), undo
// brings the whole volume back, and the clipping keyed on the timeline is saved in the project.
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "clip_handles.h"
#include "clipping_panel.h"
#include "edit_workspace.h"
#include "gui_test_support.h"
#include "message_bar.h"
#include "tfs/io/volume_io.h"
#include "tfs/render/annotations.h"
#include "tfs/tf/tf_io.h"
#include "tfs/timeline/project.h"
#include "timeline_model.h"
#include "track_view.h"
#include "undo_commands.h"
#include "viewport_widget.h"

using namespace tfs;
using namespace tfs::gui;
using namespace tfs::gui::testing;

namespace {

struct Lit {
    int left = 0, right = 0;  ///< lit pixels left and right of the centre column (2 px margin)
};

Lit litHalves(const QImage& image) {
    Lit lit;
    const int w = image.width();
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < w; ++x) {
            const QRgb p = image.pixel(x, y);
            if (std::max({qRed(p), qGreen(p), qBlue(p)}) <= 10) continue;
            if (x < w / 2 - 2) ++lit.left;
            if (x > w / 2 + 1) ++lit.right;
        }
    return lit;
}

}  // namespace

class ClippingTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void aHalfSpaceThroughTheCentreCutsTheViewInHalf();
    void sourcesAndEditsAreClippedToo();
    void keyedClippingIsSavedAndReloaded();
    void draggingACropFaceMovesThatBound();
    void draggingAPlaneHandleMovesThePlane();
    void offTheHandlesTheViewStillTurns();
    void theStudiosCropIsSavedAndReopened();
    void anotherVolumeDropsTheOldClippingSteps();
    void cleanupTestCase();

  private:
    /// Plane 1 through the volume centre with the camera's right axis as its normal (the right
    /// half of the image stays), set through the panel's fields.
    void keepRightHalf();
    QImage shownImage();
    /// The Edit tab at the default camera (looking down -z, +y up: x runs to the right on
    /// screen) with the handles on; returns the millimetres one screen pixel spans.
    double showHandles();
    /// A left drag on the handle layer from `from` by `by` pixels.
    void dragHandle(QPointF from, QPoint by);

    std::unique_ptr<MainWindow> window_;
    QTemporaryDir scratch_;
};

void ClippingTest::initTestCase() {
    isolate("tfstudio-clipping-tests");
    QVERIFY(scratch_.isValid());
    window_ = windowOnSampleVolume();
    QVERIFY(window_);
    window_->setUnsavedPrompt([](const QString&) { return MainWindow::UnsavedAnswer::Discard; });
}

QImage ClippingTest::shownImage() {
    if (!rendersIdle(*window_)) return {};
    return window_->renders()->viewportImage();
}

void ClippingTest::keepRightHalf() {
    ClippingPanel* panel = window_->editWorkspace()->clippingPanel();
    const Volume& v = window_->model()->volume()->volume();
    const auto e = v.extent();
    const std::array<double, 3> centre{v.origin[0] + e[0] / 2, v.origin[1] + e[1] / 2,
                                       v.origin[2] + e[2] / 2};
    const CameraFrame f = makeFrame(window_->model()->camera(), centre, v.boundingRadius());
    panel->planeToggle(0)->setChecked(true);
    for (int k = 0; k < 3; ++k) panel->planeBox(0, k)->setValue(f.right[k]);
    panel->planeBox(0, 3)->setValue(f.right[0] * centre[0] + f.right[1] * centre[1] +
                                    f.right[2] * centre[2]);
}

void ClippingTest::aHalfSpaceThroughTheCentreCutsTheViewInHalf() {
    const Lit whole = litHalves(shownImage());
    QVERIFY(whole.left > 1000 && whole.right > 1000);
    QUndoStack* undo = window_->model()->undoStack();
    const int steps = undo->index();
    keepRightHalf();
    QVERIFY2(window_->editWorkspace()->clippingPanel()->problemLabel()->text().isEmpty(),
             qPrintable(window_->editWorkspace()->clippingPanel()->problemLabel()->text()));
    QCOMPARE(int(window_->model()->clipping().planes.size()), 1);
    const Lit cut = litHalves(shownImage());
    // Nothing is left of the plane; right of it every ray is whole (the normal rounds to the
    // panel's 3 decimals: a pixel's tolerance at the edge).
    QCOMPARE(cut.left, 0);
    QVERIFY2(std::abs(cut.right - whole.right) <= whole.right / 100,
             qPrintable(QString("%1 vs %2").arg(cut.right).arg(whole.right)));
    // Undo steps back through the fields (toggle, normal, d) to the whole volume.
    QVERIFY(undo->index() > steps);
    while (undo->index() > steps) undo->undo();
    QVERIFY(!window_->model()->clipping().active());
    QVERIFY(!window_->editWorkspace()->clippingPanel()->planeToggle(0)->isChecked());
    const Lit back = litHalves(shownImage());
    QCOMPARE(back.left, whole.left);
}

void ClippingTest::sourcesAndEditsAreClippedToo() {
    StudioModel* model = window_->model();
    model->addSource(loadTransferFunction(samplePath("tf/ct-bone.json").toStdString()), "bone");
    QVERIFY(rendersIdle(*window_));
    const int slot = int(model->sources().size()) - 1;
    keepRightHalf();
    QVERIFY(rendersIdle(*window_));
    const auto& image = model->sources()[slot].image;
    QVERIFY(image);
    int litLeft = 0;
    for (int y = 0; y < image->height; ++y)
        for (int x = 0; x < image->width / 2 - 2; ++x) {
            const std::uint8_t* p = image->pixel(x, y);
            if (std::max({p[0], p[1], p[2]}) > 10) ++litLeft;
        }
    QCOMPARE(litLeft, 0);
    model->setSourceMask(slot, Mask(image->width, image->height, 255));
    const EditRequest request = model->buildRequest();
    QCOMPARE(int(request.render.clipping.planes.size()), 1);
    QCOMPARE(request.render.clipping.planes[0].d, model->clipping().planes[0].d);
    window_->editWorkspace()->clippingPanel()->planeToggle(0)->setChecked(false);
    QVERIFY(!model->clipping().active());
}

void ClippingTest::keyedClippingIsSavedAndReloaded() {
    TimelineModel* timeline = window_->timeline();
    TimelinePanel* panel = window_->timelinePanel();
    window_->tabs()->setCurrentWidget(panel);
    while (!timeline->keyframes().empty()) timeline->removeKeyframe(0);
    timeline->setFps(10);
    for (const char* name : {"tf/ct-skin.json", "tf/ct-bone.json"})
        timeline->addKeyframe(loadTransferFunction(samplePath(name).toStdString()), name);
    keepRightHalf();
    const Clipping keyed = window_->model()->clipping();
    panel->trackView()->setPlayhead(0.5);
    panel->keyClippingButton()->click();
    QCOMPARE(int(timeline->tracks().clipping.size()), 1);
    const QString path = scratch_.filePath("clipped.json");
    QVERIFY(window_->saveProject(path));
    timeline->setTracks({});
    QVERIFY(window_->openProject(path));
    const auto& read = timeline->tracks().clipping;
    QCOMPARE(int(read.size()), 1);
    QCOMPARE(read[0].time, 0.5);
    QCOMPARE(int(read[0].clipping.planes.size()), 1);
    for (int k = 0; k < 3; ++k)
        QVERIFY(std::abs(read[0].clipping.planes[0].normal[k] - keyed.planes[0].normal[k]) < 1e-9);
    QVERIFY(std::abs(read[0].clipping.planes[0].d - keyed.planes[0].d) < 1e-9);
}

double ClippingTest::showHandles() {
    window_->tabs()->setCurrentWidget(window_->editWorkspace());
    window_->renders()->setCamera(Camera{}, false);
    auto* toggle = window_->editWorkspace()->findChild<QCheckBox*>("clip-handles");
    if (!toggle) return 0;
    toggle->setChecked(true);
    ViewportWidget* view = window_->editWorkspace()->viewport();
    if (!rendersIdle(*window_) || !window_->editWorkspace()->clipHandles()->isVisible()) return 0;
    return millimetresPerPixel(window_->model()->volume()->volume(), view->camera(),
                               view->imageRect().height());
}

void ClippingTest::dragHandle(QPointF from, QPoint by) {
    ClipHandles* handles = window_->editWorkspace()->clipHandles();
    const QPoint start = from.toPoint();
    QTest::mousePress(handles, Qt::LeftButton, {}, start);
    QTest::mouseMove(handles, start + by / 2);
    QTest::mouseMove(handles, start + by);
    QTest::mouseRelease(handles, Qt::LeftButton, {}, start + by);
}

void ClippingTest::draggingACropFaceMovesThatBound() {
    window_->editWorkspace()->clippingPanel()->boxToggle()->setChecked(true);  // the volume's box
    const double mmpp = showHandles();
    QVERIFY(mmpp > 0);
    StudioModel* model = window_->model();
    QVERIFY(model->clipping().box);
    const auto before = model->clipping().box->bounds;
    ClipHandles* handles = window_->editWorkspace()->clipHandles();
    const auto x1 = handles->handlePoint(1);  // face 2 * axis + side: the high x face
    QVERIFY(x1);
    QUndoStack* undo = model->undoStack();
    const int steps = undo->index();
    dragHandle(*x1, QPoint(-40, 0));
    QCOMPARE(undo->index(), steps + 1);
    const auto after = model->clipping().box->bounds;
    // 40 pixels to the left are 40 pixels' worth of mm off x1 (by the annotations' scale, not
    // the handles' own projection); the other bounds stay.
    QVERIFY2(std::abs(after[1] - (before[1] - 40 * mmpp)) <= 0.5 * mmpp,
             qPrintable(QString("%1 -> %2, %3 mm/px").arg(before[1]).arg(after[1]).arg(mmpp)));
    for (int i : {0, 2, 3, 4, 5}) QCOMPARE(after[i], before[i]);
    undo->undo();
    QCOMPARE(model->clipping().box->bounds[1], before[1]);
    model->setClipping({});
}

void ClippingTest::draggingAPlaneHandleMovesThePlane() {
    StudioModel* model = window_->model();
    const Volume& v = model->volume()->volume();
    Clipping c;
    const double centre = v.origin[1] + v.extent()[1] / 2;
    c.planes.push_back({{0, 1, 0}, centre});  // keeps the upper half on screen
    model->setClipping(c);
    const double mmpp = showHandles();
    QVERIFY(mmpp > 0);
    const auto at = window_->editWorkspace()->clipHandles()->handlePoint(0);
    QVERIFY(at);
    dragHandle(*at, QPoint(0, -30));  // up the screen: +y
    QVERIFY2(std::abs(model->clipping().planes[0].d - (centre + 30 * mmpp)) <= 0.5 * mmpp,
             qPrintable(QString::number(model->clipping().planes[0].d - centre)));
    QCOMPARE(model->clipping().planes[0].normal, c.planes[0].normal);
    model->setClipping({});
}

void ClippingTest::offTheHandlesTheViewStillTurns() {
    StudioModel* model = window_->model();
    Clipping c;
    c.planes.push_back({{0, 1, 0}, 0});
    model->setClipping(c);
    QVERIFY(showHandles() > 0);
    ClipHandles* handles = window_->editWorkspace()->clipHandles();
    ViewportWidget* view = window_->editWorkspace()->viewport();
    const QPoint corner = view->imageRect().topLeft() + QPoint(10, 10);
    const Camera before = model->camera();
    QTest::mousePress(handles, Qt::LeftButton, {}, corner);  // no handle here: the view's
    QTest::mouseMove(view, corner + QPoint(60, 0));
    QTest::mouseRelease(view, Qt::LeftButton, {}, corner + QPoint(60, 0));
    QVERIFY(!(model->camera() == before));
    QVERIFY(sameClipping(model->clipping(), c));
    model->setClipping({});
    window_->renders()->setCamera(Camera{}, false);
}

// A crop set in the panel and never keyed: the project keeps it (as a lone clipping key at 0,
// docs/formats.md) and a fresh window opening the project shows it again.
void ClippingTest::theStudiosCropIsSavedAndReopened() {
    TimelineModel* timeline = window_->timeline();
    while (!timeline->keyframes().empty()) timeline->removeKeyframe(0);
    timeline->setTracks({});
    for (const char* name : {"tf/ct-skin.json", "tf/ct-bone.json"})
        timeline->addKeyframe(loadTransferFunction(samplePath(name).toStdString()), name);
    window_->model()->setClipping({});
    ClippingPanel* panel = window_->editWorkspace()->clippingPanel();
    panel->boxToggle()->setChecked(true);
    panel->boundBox(0)->setValue(60);
    panel->boundBox(5)->setValue(120);
    const Clipping crop = window_->model()->clipping();
    QVERIFY(crop.box);
    QCOMPARE(crop.box->bounds[0], 60.0);
    const QString path = scratch_.filePath("cropped.json");
    QVERIFY(window_->saveProject(path));
    const timeline::Animation saved = timeline::loadProject(path.toStdString());
    QCOMPARE(int(saved.tracks.clipping.size()), 1);
    QCOMPARE(saved.tracks.clipping[0].time, 0.0);
    QVERIFY(sameClipping(saved.tracks.clipping[0].clipping, crop));

    MainWindow fresh;
    fresh.resize(800, 600);
    fresh.show();
    QVERIFY(fresh.openProject(path));
    QVERIFY(waitUntil([&] { return fresh.model()->volume() && !fresh.model()->loading(); }, 60000));
    QVERIFY(rendersIdle(fresh));
    QVERIFY(sameClipping(fresh.model()->clipping(), crop));
    QVERIFY(fresh.timeline()->tracks().clipping.empty());  // the studio's, not a key
    QVERIFY(fresh.editWorkspace()->clippingPanel()->boxToggle()->isChecked());
    QCOMPARE(fresh.editWorkspace()->clippingPanel()->boundBox(5)->value(), 120.0);
    QVERIFY(!fresh.isModified());
    QCOMPARE(fresh.messageBar()->kind(), MessageBar::Kind::Info);

    // Saving it again writes the same project; without a crop nothing is clipped.
    const QString again = scratch_.filePath("cropped-again.json");
    QVERIFY(fresh.saveProject(again));
    const timeline::Animation resaved = timeline::loadProject(again.toStdString());
    QCOMPARE(int(resaved.tracks.clipping.size()), 1);
    QVERIFY(sameClipping(resaved.tracks.clipping[0].clipping, crop));
    window_->model()->setClipping({});
    QVERIFY(window_->saveProject(path));
    QVERIFY(timeline::loadProject(path.toStdString()).tracks.clipping.empty());
}

// The reported failure: a crop made on the CT head, another volume opened, undo put the CT's crop
// (in the CT's millimetres, outside the MRI) back and the view failed to render.
void ClippingTest::anotherVolumeDropsTheOldClippingSteps() {
    StudioModel* model = window_->model();
    model->setClipping({});
    ClippingPanel* panel = window_->editWorkspace()->clippingPanel();
    window_->tabs()->setCurrentWidget(window_->editWorkspace());
    const QString mri = samplePath("data/mri-brain.nii.gz");
    // A 5 mm slab at an end of the CT that lies beyond the MRI (the CT is wider along x).
    const Volume& ct = model->volume()->volume();
    const Volume other = loadVolume(mri.toStdString());
    const double c0 = ct.origin[0], c1 = c0 + ct.extent()[0];
    const double m0 = other.origin[0], m1 = m0 + other.extent()[0];
    const bool high = c1 - 5 > m1;
    QVERIFY(high || c0 + 5 < m0);
    panel->boxToggle()->setChecked(true);  // the CT's box
    panel->boundBox(high ? 0 : 1)->setValue(high ? c1 - 5 : c0 + 5);
    const Clipping slab = model->clipping();
    // Undoing this step alone would bring the slab back.
    panel->boundBox(high ? 1 : 0)->setValue(high ? c1 - 1 : c0 + 1);
    QVERIFY(model->clipping().box);
    QUndoStack* undo = model->undoStack();
    QVERIFY(rendersIdle(*window_));

    window_->openVolume(mri);
    QVERIFY(waitUntil([&] { return !model->loading(); }, 60000));
    QVERIFY(model->volumePath().endsWith("mri-brain.nii.gz"));
    QVERIFY(!model->clipping().active());
    QVERIFY(rendersIdle(*window_));
    // The premise: the slab lies outside the MRI, so rendering it there is an error.
    bool outside = false;
    try {
        validate(slab, model->volume()->volume(), "slab");
    } catch (const InputError&) {
        outside = true;
    }
    QVERIFY(outside);

    // Every clipping step left is the CT's: its undo changes nothing, renders fine and drops
    // the step (so no redo brings it back either).
    QSignalSpy errors(model, &StudioModel::error);
    const auto clippingSteps = [&] {
        int n = 0;
        for (int i = 0; i < undo->count(); ++i)
            n += dynamic_cast<const SetClippingCommand*>(undo->command(i)) != nullptr;
        return n;
    };
    QVERIFY(clippingSteps() >= 3);
    const int steps = undo->count();
    for (int i = 0; i < steps && undo->canUndo(); ++i) {
        undo->undo();
        QVERIFY(!model->clipping().active());
        QVERIFY(rendersIdle(*window_));
    }
    QCOMPARE(errors.count(), 0);
    QCOMPARE(clippingSteps(), 0);
    QVERIFY(!panel->boxToggle()->isChecked());

    // A crop made on the new volume undoes as before.
    panel->boxToggle()->setChecked(true);
    QVERIFY(model->clipping().box);
    undo->undo();
    QVERIFY(!model->clipping().active());
    QCOMPARE(errors.count(), 0);
}

void ClippingTest::cleanupTestCase() { window_.reset(); }

QTEST_MAIN(ClippingTest)
#include "clipping_test.moc"
