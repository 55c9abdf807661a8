// The studio driven as a user would: open the sample CT head, select on a source with the
// mouse, run a fuse and see the target change, undo and redo it, edit the TF curve, survive a
// corrupt volume and project, tween two keyframes, retime one on the ruler, see the 2D
// histogram, and merge keyframes with votes.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSlider>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

#include "duration_ruler.h"
#include "edit_runner.h"
#ifdef TFS_STUDIO_HAVE_EXPORT
#include "export_dialog.h"
#endif
#include "edit_workspace.h"
#include "histogram_2d.h"
#include "main_window.h"
#include "message_bar.h"
#include "render_controller.h"
#include "screenshot_tour.h"
#include "segment_table.h"
#include "selection_canvas.h"
#include "source_slot_widget.h"
#include "studio_model.h"
#include "tf_curve_editor.h"
#include "tf_panel.h"
#include "tf_widget_editor.h"
#include "tfs/tf/presets.h"
#include "tfs/tf/tf_io.h"
#include "tfs/timeline/transport.h"
#include "timeline_model.h"
#include "timeline_panel.h"
#include "tween_runner.h"
#include "viewport_widget.h"
#include "vote_table.h"

using namespace tfs;
using namespace tfs::gui;

namespace {

QString sourceDir() {
    const QByteArray env = qgetenv("TFS_SOURCE_DIR");
    return env.isEmpty() ? QString(TFS_DEFAULT_SOURCE_DIR) : QString::fromLocal8Bit(env);
}

std::string text(const std::optional<TransferFunction>& tf) {
    return tf ? serializeTransferFunction(*tf) : std::string();
}

bool rendersIdle(MainWindow& w) {
    return waitUntil([&] { return !w.renders()->renderer()->busy(); }, 60000);
}

/// Mean absolute difference of two same-sized images over their RGB channels.
double meanDifference(const QImage& a, const QImage& b) {
    const QImage x = a.convertToFormat(QImage::Format_RGB888);
    const QImage y = b.convertToFormat(QImage::Format_RGB888).scaled(x.size());
    double sum = 0;
    for (int r = 0; r < x.height(); ++r)
        for (int c = 0; c < 3 * x.width(); ++c)
            sum += std::abs(int(x.constScanLine(r)[c]) - int(y.constScanLine(r)[c]));
    return sum / (3.0 * x.width() * x.height());
}

}  // namespace

class StudioTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void opensTheSampleVolume();
    void corruptVolumeKeepsTheCurrentOne();
    void rectangleFuseChangesTheTargetAndUndoRevertsIt();
    void cancelLeavesTheTargetAlone();
    void scissorsAndLazySnappingSelect();
    void dragOrbitsAtReducedResolution();
    void curveDragIsOneUndoStep();
    void widgetDragIsOneUndoStep();
    void widgetEditorShowsTheGradientHistogram();
    void tweensTwoKeyframes();
    void segmentMethodComboOffersThreeMethods();
    void draggingTheRulerRetimesAKeyframe();
    void exportsAShortVideo();
    void projectRoundTripAndCorruptProject();
    void mergesKeyframesForLod();
    void mergeVotesChooseTheLook();
    void cleanupTestCase();

  private:
    std::unique_ptr<MainWindow> window_;
    QTemporaryDir scratch_;
};

void StudioTest::initTestCase() {
    QStandardPaths::setTestModeEnabled(true);
    QCoreApplication::setOrganizationName("tfstudio-tests");
    QCoreApplication::setApplicationName("tfstudio-tests");
    QSettings().clear();
    QVERIFY(scratch_.isValid());
    window_ = std::make_unique<MainWindow>();
    // No one answers a message box here: reopening and quitting drop what was not saved.
    window_->setUnsavedPrompt([](const QString&) { return MainWindow::UnsavedAnswer::Discard; });
    window_->resize(1200, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
}

void StudioTest::opensTheSampleVolume() {
    StudioModel* model = window_->model();
    const QString path = sourceDir() + "/samples/data/ct-head.nhdr";
    window_->openVolume(path);
    QVERIFY(model->loading());  // off the GUI thread: openVolume returned at once
    QVERIFY(waitUntil([&] { return !model->loading(); }, 60000));
    QVERIFY2(model->volume(), qPrintable(window_->messageBar()->text()));
    QCOMPARE(model->volume()->volume().dims[0], 256);
    QCOMPARE(model->volumePath(), path);
    QVERIFY(QSettings().value("recentFiles").toStringList().contains(path));
    // Opened with no TF, it shows its matching preset (not an empty curve and a target asking
    // for a volume); the preset stays out of the history.
    const Volume& volume = model->volume()->volume();
    QVERIFY(model->targetTf().has_value());
    QCOMPARE(serializeTransferFunction(*model->targetTf()),
             serializeTransferFunction(makePreset(defaultPresetName(volume), volume)));
    QVERIFY(model->history().empty());
    QVERIFY(!window_->tfPanel()->editor()->tf().opacity.empty());
    QVERIFY(
        waitUntil([&] { return !window_->editWorkspace()->viewport()->image().isNull(); }, 60000));
}

void StudioTest::corruptVolumeKeepsTheCurrentOne() {
    StudioModel* model = window_->model();
    const auto before = model->volume();
    QFile header(scratch_.filePath("broken.nhdr"));
    QVERIFY(header.open(QIODevice::WriteOnly));
    header.write(
        "NRRD0004\ntype: int16\ndimension: 3\nsizes: 64 64 64\nendian: little\n"
        "encoding: raw\ndata file: broken.raw\n");
    header.close();
    QFile raw(scratch_.filePath("broken.raw"));
    QVERIFY(raw.open(QIODevice::WriteOnly));
    raw.write(QByteArray(1000, '\x01'));  // far fewer bytes than 64^3 int16 voxels
    raw.close();
    window_->openVolume(header.fileName());
    QVERIFY(waitUntil([&] { return !model->loading(); }, 30000));
    QVERIFY(window_->messageBar()->isVisible());
    QCOMPARE(window_->messageBar()->kind(), MessageBar::Kind::Error);
    QVERIFY2(window_->messageBar()->text().contains("broken"),
             qPrintable(window_->messageBar()->text()));
    QCOMPARE(model->volume(), before);
    QCOMPARE(model->volumePath(), sourceDir() + "/samples/data/ct-head.nhdr");
}

void StudioTest::rectangleFuseChangesTheTargetAndUndoRevertsIt() {
    StudioModel* model = window_->model();
    window_->messageBar()->hide();  // the previous test's error
    model->setEditSize(96);
    model->editSettings().generations = 4;
    model->editSettings().population = 12;
    QVERIFY(model->addSourceFromFile(sourceDir() + "/samples/tf/ct-skin.json"));
    QVERIFY(model->addSourceFromFile(sourceDir() + "/samples/tf/ct-bone.json"));
    QVERIFY(
        waitUntil([&] { return model->sources()[1].image && model->sources()[0].image; }, 60000));
    QVERIFY(rendersIdle(*window_));
    QCOMPARE(model->sources()[1].image->width, 96);
    // The new slots change the viewport's size: it renders again once that has settled.
    QTest::qWait(300);
    QVERIFY(rendersIdle(*window_));
    const QImage targetBefore = window_->renders()->viewportImage();
    QVERIFY(!targetBefore.isNull());
    const std::string tfBefore = text(model->targetTf());

    // Drag a rectangle over the upper skull on the bone source.
    SelectionCanvas* canvas = window_->editWorkspace()->slotWidget(1)->canvas();
    const QRect r = canvas->imageRect();
    const QPoint from = r.topLeft() + QPoint(r.width() / 4, r.height() / 5);
    const QPoint to = r.topLeft() + QPoint(3 * r.width() / 4, r.height() / 2);
    QTest::mousePress(canvas, Qt::LeftButton, {}, from);
    QTest::mouseMove(canvas, (from + to) / 2);
    QTest::mouseMove(canvas, to);
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, to);
    QVERIFY(model->sources()[1].mask.has_value());
    const std::size_t selected = model->sources()[1].mask->count();
    const QPoint a = canvas->toImage(from), b = canvas->toImage(to);
    // The drag covers both end pixels.
    QCOMPARE(long(selected), long((b.x() - a.x() + 1) * (b.y() - a.y() + 1)));

    QTest::mouseClick(window_->editWorkspace()->runButton(), Qt::LeftButton);
    QVERIFY(window_->editWorkspace()->runner()->running());
    QVERIFY(waitUntil([&] { return !window_->editWorkspace()->runner()->running(); }, 60000));
    QVERIFY2(window_->messageBar()->kind() != MessageBar::Kind::Error ||
                 !window_->messageBar()->isVisible(),
             qPrintable(window_->messageBar()->text()));
    QCOMPARE(window_->editWorkspace()->progressBar()->value(),
             window_->editWorkspace()->progressBar()->maximum());
    const std::string tfAfter = text(model->targetTf());
    QVERIFY(tfAfter != tfBefore);
    QVERIFY(rendersIdle(*window_));
    QVERIFY(window_->renders()->viewportImage() != targetBefore);
    // Named by what it did: the operation, its source with its vote, the search's time.
    const QString label = model->history().back().label;
    const QString expected = QString("fuse %1 %2 (")
                                 .arg(model->sources()[1].label)
                                 .arg(model->sources()[1].vote, 0, 'f', 2);
    QVERIFY2(label.startsWith(expected) && label.endsWith(" s)"), qPrintable(label));
    QCOMPARE(model->undoStack()->undoText(), label);
    // The selected source shows what the edit measured for it: S and its share of the screen;
    // the unselected one took no part.
    const QLabel* result = window_->editWorkspace()->slotWidget(1)->resultLabel();
    QVERIFY(result->isVisibleTo(window_->editWorkspace()));
    QVERIFY2(result->text().startsWith("S ") && result->text().contains("% on screen"),
             qPrintable(result->text()));
    QVERIFY(!window_->editWorkspace()->slotWidget(0)->resultLabel()->isVisibleTo(
        window_->editWorkspace()));

    model->undoStack()->undo();
    QCOMPARE(text(model->targetTf()), tfBefore);
    QVERIFY(rendersIdle(*window_));
    QCOMPARE(window_->renders()->viewportImage(), targetBefore);
    model->undoStack()->redo();
    QCOMPARE(text(model->targetTf()), tfAfter);
}

void StudioTest::cancelLeavesTheTargetAlone() {
    StudioModel* model = window_->model();
    // A search that would run for minutes: no stall rule, and generations far beyond what the
    // engine gets through before the click (a converged population is mostly cache hits).
    model->editSettings().generations = 100000;
    model->editSettings().population = 12;
    model->editSettings().stallGenerations = 0;
    const std::string before = text(model->targetTf());
    const int undoCount = model->undoStack()->index();
    EditWorkspace* ws = window_->editWorkspace();
    QSignalSpy cancelled(ws->runner(), &EditRunner::cancelled);
    ws->runEdit();
    QVERIFY(ws->runner()->running());
    QVERIFY(ws->cancelButton()->isEnabled());
    QTest::mouseClick(ws->cancelButton(), Qt::LeftButton);
    QVERIFY(waitUntil([&] { return !ws->runner()->running(); }, 60000));
    QCOMPARE(cancelled.count(), 1);
    QCOMPARE(text(model->targetTf()), before);
    QCOMPARE(model->undoStack()->index(), undoCount);
    model->editSettings().generations = 4;
    model->editSettings().stallGenerations = EditSettings{}.stallGenerations;
}

void StudioTest::scissorsAndLazySnappingSelect() {
    StudioModel* model = window_->model();
    SourceSlotWidget* slot = window_->editWorkspace()->slotWidget(0);
    SelectionCanvas* canvas = slot->canvas();
    const QRect r = canvas->imageRect();
    auto at = [&](double fx, double fy) {
        return r.topLeft() + QPoint(int(fx * r.width()), int(fy * r.height()));
    };
    model->setSourceMask(0, std::nullopt);
    slot->findChildren<QComboBox*>()[0]->setCurrentIndex(2);  // scissors
    QCOMPARE(canvas->tool(), SelectionCanvas::Tool::Scissors);
    for (const QPoint& p : {at(0.3, 0.3), at(0.7, 0.3), at(0.7, 0.7), at(0.3, 0.7)}) {
        QTest::mouseMove(canvas, p);
        QTest::mouseClick(canvas, Qt::LeftButton, {}, p);
    }
    QTest::mouseDClick(canvas, Qt::LeftButton, {}, at(0.3, 0.7));
    QVERIFY(model->sources()[0].mask.has_value());
    const double share = double(model->sources()[0].mask->count()) / (96.0 * 96.0);
    QVERIFY2(share > 0.02 && share < 0.6, qPrintable(QString::number(share)));

    model->setSourceMask(0, std::nullopt);
    slot->findChildren<QComboBox*>()[0]->setCurrentIndex(1);  // lazy snapping
    QTest::mousePress(canvas, Qt::LeftButton, {}, at(0.45, 0.5));
    QTest::mouseMove(canvas, at(0.55, 0.5));
    QTest::mouseRelease(canvas, Qt::LeftButton, {}, at(0.55, 0.5));
    QVERIFY(!model->sources()[0].mask);  // a foreground stroke alone selects nothing yet
    QTest::mousePress(canvas, Qt::RightButton, {}, at(0.05, 0.05));
    QTest::mouseMove(canvas, at(0.95, 0.05));
    QTest::mouseRelease(canvas, Qt::RightButton, {}, at(0.95, 0.05));
    QVERIFY(model->sources()[0].mask.has_value());
    const std::size_t snapped = model->sources()[0].mask->count();
    QVERIFY(snapped > 0 && snapped < 96u * 96u);
    slot->findChildren<QComboBox*>()[0]->setCurrentIndex(0);
}

void StudioTest::dragOrbitsAtReducedResolution() {
    StudioModel* model = window_->model();
    ViewportWidget* viewport = window_->editWorkspace()->viewport();
    const double azimuth = model->camera().azimuth;
    const QPoint c = viewport->rect().center();
    QTest::mousePress(viewport, Qt::LeftButton, {}, c);
    QTest::mouseMove(viewport, c + QPoint(40, 0));
    QVERIFY(std::abs(model->camera().azimuth - azimuth) > 1.0);
    RenderController* renders = window_->renders();
    // Full resolution while dragging up to kMaxDragRender (the direct path keeps up), less above.
    QCOMPARE(renders->interactiveViewportSize(),
             std::min(renders->fullViewportSize(), kMaxDragRender));
    QVERIFY(renders->fullViewportSize() > kMaxDragRender);
    QCOMPARE(renders->lastViewportSize(), renders->interactiveViewportSize());
    QTest::mouseRelease(viewport, Qt::LeftButton, {}, c + QPoint(40, 0));
    QCOMPARE(renders->lastViewportSize(), renders->fullViewportSize());
    QVERIFY(rendersIdle(*window_));
    QCOMPARE(renders->viewportImage().width(), renders->fullViewportSize());
    // Back to the view the masks were drawn in: the drag was one undo step.
    model->undoStack()->undo();
    QCOMPARE(model->camera().azimuth, azimuth);
    QVERIFY(rendersIdle(*window_));
}

void StudioTest::curveDragIsOneUndoStep() {
    StudioModel* model = window_->model();
    window_->tabs()->setCurrentWidget(window_->tfPanel());
    TfCurveEditor* editor = window_->tfPanel()->editor();
    QVERIFY(editor->isEnabled());
    QVERIFY(!editor->tf().opacity.empty());
    const std::string before = text(model->targetTf());
    const int undoCount = model->undoStack()->index();
    const std::size_t last = editor->tf().opacity.size() - 1;
    const double alphaBefore = editor->tf().opacity[last].alpha;
    const QPoint start = editor->opacityPos(last).toPoint();
    const QPoint end(start.x(),
                     int(editor->curveArea().bottom() - 0.25 * editor->curveArea().height()));
    QTest::mousePress(editor, Qt::LeftButton, {}, start);
    QTest::mouseMove(editor, (start + end) / 2);
    QTest::mouseMove(editor, end);
    QTest::mouseRelease(editor, Qt::LeftButton, {}, end);
    QCOMPARE(model->undoStack()->index(), undoCount + 1);
    const auto& tf = std::get<TransferFunction1D>(*model->targetTf());
    QVERIFY(std::abs(tf.opacity[last].alpha - 0.25) < 0.02);
    QVERIFY(std::abs(alphaBefore - 0.25) > 0.05);
    model->undoStack()->undo();
    QCOMPARE(text(model->targetTf()), before);
    QCOMPARE(editor->tf().opacity[last].alpha, alphaBefore);
    window_->tabs()->setCurrentIndex(0);
}

void StudioTest::widgetDragIsOneUndoStep() {
    StudioModel* model = window_->model();
    window_->tabs()->setCurrentWidget(window_->tfPanel());
    const std::optional<TransferFunction> before = model->targetTf();
    TransferFunction2D two;
    TriangleWidget w;
    w.value = 400;  // bone, in HU
    w.width = 600;
    w.height = 0.5 * model->volume()->gradientMax();
    two.widgets.push_back(w);
    model->changeTargetTf(two, "2D test TF");
    TfWidgetEditor* editor = window_->tfPanel()->widgetEditor();
    QVERIFY(editor->isVisible());
    QCOMPARE(editor->tf().widgets.size(), std::size_t(1));
    const int undoCount = model->undoStack()->index();
    const QPoint apex = editor->apexPos(0).toPoint();
    const QPoint moved = apex - QPoint(editor->plotArea().width() / 10, 0);
    QTest::mousePress(editor, Qt::LeftButton, {}, apex);
    QTest::mouseMove(editor, moved);
    QTest::mouseRelease(editor, Qt::LeftButton, {}, moved);
    QCOMPARE(model->undoStack()->index(), undoCount + 1);
    const double span = model->volume()->valueMax() - model->volume()->valueMin();
    const double value = std::get<TransferFunction2D>(*model->targetTf()).widgets[0].value;
    QVERIFY2(std::abs(value - (400 - span / 10)) < span / 100, qPrintable(QString::number(value)));
    model->undoStack()->undo();
    QCOMPARE(std::get<TransferFunction2D>(*model->targetTf()).widgets[0].value, 400.0);
    model->undoStack()->undo();  // back to the 1D target
    QCOMPARE(text(model->targetTf()), text(before));
    window_->tabs()->setCurrentIndex(0);
}

void StudioTest::widgetEditorShowsTheGradientHistogram() {
    // The counts are the engine's (tests/render/histogram_test.cpp); here: the picture of them.
    Volume ramp;
    ramp.dims = {4, 3, 3};
    ramp.spacing = {2.0, 1.0, 1.0};
    for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 4; ++i) ramp.data.push_back(2.0f * i);
    const ValueGradientHistogram h = valueGradientHistogram(PreparedVolume(ramp), 0, 6, 2.0, 3, 4);
    const QImage image = histogramImage(h);
    QCOMPARE(image.size(), QSize(3, 4));
    QVERIFY(qGray(image.pixel(2, 1)) > qGray(image.pixel(0, 1)));  // row 1 = gradient bin 2
    QVERIFY(qGray(image.pixel(0, 1)) > qGray(image.pixel(0, 0)));  // an empty bin is darkest

    // The CT head's histogram reaches the editor from a worker, once per volume.
    TfWidgetEditor* editor = window_->tfPanel()->widgetEditor();
    QVERIFY(waitUntil([&] { return !editor->histogram().isNull(); }, 30000));
    QCOMPARE(editor->histogram().size(), QSize(256, 128));
    // Air (the lowest values) at gradient ~0 is the densest corner of a CT.
    QVERIFY(qGray(editor->histogram().pixel(0, 127)) > 100);
    // ...and is drawn behind the widgets: the plot's bottom-left corner is no longer background.
    editor->resize(640, 300);
    const QImage shot = editor->grab().toImage();
    const QPoint corner = (editor->plotArea().bottomLeft() + QPointF(3, -3)).toPoint();
    QVERIFY2(qGray(shot.pixel(corner)) > 60,
             qPrintable(QString::number(qGray(shot.pixel(corner)))));
}

void StudioTest::tweensTwoKeyframes() {
    StudioModel* model = window_->model();
    TimelineModel* timeline = window_->timeline();
    TimelinePanel* panel = window_->timelinePanel();
    window_->tabs()->setCurrentWidget(panel);
    timeline->setFrameSize(64);
    model->setTargetTf(model->sources()[0].tf);
    panel->addTargetAsKeyframe();
    model->setTargetTf(model->sources()[1].tf);
    panel->addTargetAsKeyframe();
    QCOMPARE(int(timeline->keyframes().size()), 2);
    QCOMPARE(int(timeline->segments().size()), 1);
    timeline::Segment s = timeline->segments()[0];
    s.method = timeline::TweenMethod::Linear;
    s.frames = 4;
    timeline->setSegment(0, s);
    QTest::mouseClick(panel->generateButton(), Qt::LeftButton);
    QVERIFY(panel->runner()->running());
    QVERIFY(waitUntil([&] { return !panel->runner()->running(); }, 60000));
    // The bar counts segments (with the time left while some remain).
    QCOMPARE(panel->findChild<QProgressBar*>()->text(), QString("1 / 1 segments"));
    // Steps 0..N: the two keyframes and N - 1 = 3 in-betweens.
    QCOMPARE(int(timeline->frames().size()), 5);
    QVERIFY(timeline->frames().front().keyframe);
    QVERIFY(timeline->frames().back().keyframe);
    for (int i = 1; i < 4; ++i) {
        QVERIFY(!timeline->frames()[i].keyframe);
        QVERIFY(std::abs(timeline->frames()[i].alpha - i / 4.0) < 1e-9);
    }
    const auto& images = timeline->frameImages();
    QCOMPARE(images[2].width(), 64);
    QVERIFY(images[2] != images[0]);
    QVERIFY(images[2] != images[4]);
    panel->scrubber()->setValue(2);
    QCOMPARE(panel->scrubber()->maximum(), 4);
    QVERIFY(waitUntil([&] { return !panel->thumbnailRenderer()->busy(); }, 30000));
    QVERIFY(!timeline->thumbnails()[1].isNull());
}

void StudioTest::segmentMethodComboOffersThreeMethods() {
    TimelineModel* timeline = window_->timeline();
    TimelinePanel* panel = window_->timelinePanel();
    auto* combo = qobject_cast<QComboBox*>(panel->segmentTable()->cellWidget(0, 1));
    QVERIFY(combo);
    QCOMPARE(combo->count(), 3);
    QCOMPARE(combo->itemText(0), QString("Linear"));
    QCOMPARE(combo->itemText(1), QString("Optimal transport"));
    QCOMPARE(combo->itemText(2), QString("Similarity"));
    QCOMPARE(combo->currentIndex(), 0);  // the segment is linear
    // tweensTwoKeyframes set 4 frames on the model, which the table does not show: set it there.
    auto* frames = qobject_cast<QSpinBox*>(panel->segmentTable()->cellWidget(0, 2));
    QVERIFY(frames);
    frames->setValue(4);
    combo->setCurrentIndex(1);
    QCOMPARE(timeline->segments()[0].method, timeline::TweenMethod::OptimalTransport);
    QTest::mouseClick(panel->generateButton(), Qt::LeftButton);
    QVERIFY(waitUntil([&] { return !panel->runner()->running(); }, 60000));
    QCOMPARE(int(timeline->frames().size()), 5);
    // The middle frame is the transported TF halfway between the keyframes.
    const auto expected =
        timeline::transport(timeline->keyframes()[0].tf, timeline->keyframes()[1].tf, 0.5);
    const auto& mid = timeline->frames()[2].tf;
    QVERIFY(!is2D(mid) && !is2D(expected));
    for (double x : {-500.0, 0.0, 200.0, 500.0, 1000.0})
        QVERIFY(std::abs(std::get<TransferFunction1D>(mid).opacityAt(x) -
                         std::get<TransferFunction1D>(expected).opacityAt(x)) < 1e-12);
    // Back to linear for the tests that follow, through the table again.
    auto* again = qobject_cast<QComboBox*>(panel->segmentTable()->cellWidget(0, 1));
    QVERIFY(again);
    QCOMPARE(again->currentIndex(), 1);
    again->setCurrentIndex(0);
    QCOMPARE(timeline->segments()[0].method, timeline::TweenMethod::Linear);
    QTest::mouseClick(panel->generateButton(), Qt::LeftButton);
    QVERIFY(waitUntil([&] { return !panel->runner()->running(); }, 60000));
}

void StudioTest::draggingTheRulerRetimesAKeyframe() {
    TimelineModel* timeline = window_->timeline();
    TimelinePanel* panel = window_->timelinePanel();
    DurationRuler* ruler = panel->ruler();
    QCOMPARE(int(ruler->durations().size()), 5);
    QCOMPARE(timeline->keyframes()[0].hold, 0.0);
    const int undoCount = window_->model()->undoStack()->index();
    const double before = ruler->durations()[0];
    double total = 0;
    for (double d : ruler->durations()) total += d;
    const double secondsPerPx = total / (ruler->width() - 4.0);
    // Grab the right edge of the first keyframe's cell and pull it 40 px to the right.
    const QRectF cell = ruler->cellRect(0);
    const QPoint from(int(cell.right()) - 1, int(cell.center().y()));
    const QPoint to = from + QPoint(40, 0);
    QTest::mousePress(ruler, Qt::LeftButton, {}, from);
    QTest::mouseMove(ruler, from + QPoint(20, 0));
    // Live: the durations redraw while dragging.
    QVERIFY(ruler->durations()[0] > before);
    QTest::mouseMove(ruler, to);
    QTest::mouseRelease(ruler, Qt::LeftButton, {}, to);
    const double hold = timeline->keyframes()[0].hold;
    QVERIFY2(std::abs(hold - 40 * secondsPerPx) < 2 * secondsPerPx,
             qPrintable(QString::number(hold)));
    QVERIFY(std::abs(ruler->durations()[0] - (before + hold)) < 1e-9);
    QCOMPARE(window_->model()->undoStack()->index(), undoCount + 1);
    QCOMPARE(window_->model()->undoStack()->undoText(), QString("Retime keyframe 1"));
    window_->model()->undoStack()->undo();
    QCOMPARE(timeline->keyframes()[0].hold, 0.0);
    QVERIFY(std::abs(ruler->durations()[0] - before) < 1e-9);
    // A press inside a tween cell only selects that frame.
    const QRectF tween = ruler->cellRect(2);
    QTest::mouseClick(ruler, Qt::LeftButton, {}, tween.center().toPoint());
    QCOMPARE(panel->scrubber()->value(), 2);
    QCOMPARE(window_->model()->undoStack()->index(), undoCount);
}

void StudioTest::projectRoundTripAndCorruptProject() {
    const QString path = scratch_.filePath("project.json");
    QVERIFY2(window_->saveProject(path), qPrintable(window_->messageBar()->text()));
    QFile bad(scratch_.filePath("bad-project.json"));
    QVERIFY(bad.open(QIODevice::WriteOnly));
    bad.write("{\"version\": 1, \"keyframes\": [");
    bad.close();
    QVERIFY(!window_->openProject(bad.fileName()));
    QCOMPARE(window_->messageBar()->kind(), MessageBar::Kind::Error);
    QCOMPARE(int(window_->timeline()->keyframes().size()), 2);
    QCOMPARE(int(window_->timeline()->frames().size()), 5);

    QVERIFY(window_->autosave());
    QVERIFY(QFile::exists(window_->recoveryPath()));
    window_->timeline()->removeKeyframe(1);
    QVERIFY(window_->openProject(path));
    QCOMPARE(int(window_->timeline()->keyframes().size()), 2);
    QCOMPARE(window_->timeline()->segments()[0].frames, 4);
    QVERIFY(!window_->model()->loading());  // same volume: not re-read
}

void StudioTest::exportsAShortVideo() {
#ifndef TFS_STUDIO_HAVE_EXPORT
    QSKIP("built without the export library");
#else
    ExportDialog* dialog = window_->exportDialog();
    QVERIFY(dialog);
    const QString out = scratch_.filePath("tween.mp4");
    dialog->setOutputPath(out);
    dialog->setCodec("h264");
    dialog->setSize(64);
    QVERIFY2(dialog->startExport(), qPrintable(dialog->lastError()));
    QVERIFY(waitUntil([&] { return !dialog->running(); }, 60000));
    QVERIFY2(dialog->lastError().isEmpty(), qPrintable(dialog->lastError()));
    QVERIFY(QFileInfo(out).size() > 0);
    QCOMPARE(dialog->progressBar()->value(), dialog->progressBar()->maximum());
    // Nothing but the video (and the project files of the other tests) in the folder.
    const QStringList left = QDir(scratch_.path()).entryList(QDir::Files);
    for (const QString& name : left) QVERIFY2(!name.contains("tmp"), qPrintable(name));
#endif
}

void StudioTest::mergesKeyframesForLod() {
    TimelineModel* timeline = window_->timeline();
    TimelinePanel* panel = window_->timelinePanel();
    window_->model()->setTargetTf(window_->model()->sources()[0].tf);
    panel->addTargetAsKeyframe();
    QCOMPARE(int(timeline->keyframes().size()), 3);
    QVERIFY(!panel->mergeSelected());  // nothing selected yet
    panel->keyframeStrip()->clearSelection();
    panel->keyframeStrip()->item(1)->setSelected(true);
    panel->keyframeStrip()->item(2)->setSelected(true);
    QVERIFY(panel->mergeSelected());
    QVERIFY(waitUntil([&] { return !panel->merging(); }, 60000));
    QCOMPARE(int(timeline->keyframes().size()), 2);
    QCOMPARE(int(timeline->segments().size()), 1);
    QVERIFY(QString::fromStdString(timeline->keyframes()[1].label).contains('+'));
}

void StudioTest::mergeVotesChooseTheLook() {
    StudioModel* model = window_->model();
    TimelineModel* timeline = window_->timeline();
    TimelinePanel* panel = window_->timelinePanel();
    const int first = int(timeline->keyframes().size());
    model->setTargetTf(model->sources()[1].tf);  // bone
    panel->addTargetAsKeyframe();
    model->setTargetTf(model->sources()[0].tf);  // skin
    panel->addTargetAsKeyframe();
    QVERIFY(waitUntil(
        [&] {
            return !panel->thumbnailRenderer()->busy() && !timeline->thumbnails()[first].isNull() &&
                   !timeline->thumbnails()[first + 1].isNull();
        },
        30000));
    const QImage bone = timeline->thumbnails()[first];
    const QImage skin = timeline->thumbnails()[first + 1];
    QVERIFY(meanDifference(bone, skin) > 1.0);

    // Select the two new keyframes with the mouse (click, ctrl-click).
    QListWidget* strip = panel->keyframeStrip();
    QTest::mouseClick(strip->viewport(), Qt::LeftButton, {},
                      strip->visualItemRect(strip->item(first)).center());
    QTest::mouseClick(strip->viewport(), Qt::LeftButton, Qt::ControlModifier,
                      strip->visualItemRect(strip->item(first + 1)).center());
    VoteTable* votes = panel->voteTable();
    QCOMPARE(votes->rowCount(), 2);
    QCOMPARE(votes->spinBox(0)->value(), 1.0);
    // Type vote 0 for the skin keyframe.
    QDoubleSpinBox* skinVote = votes->spinBox(1);
    skinVote->setFocus();
    skinVote->selectAll();
    QTest::keyClicks(skinVote, "0");
    QTest::keyClick(skinVote, Qt::Key_Enter);
    QCOMPARE(skinVote->value(), 0.0);

    QVERIFY(panel->mergeSelected());
    QCOMPARE(panel->lastMerge().merge, (std::vector<int>{first, first + 1}));
    QCOMPARE(panel->lastMerge().votes, (std::vector<double>{1.0, 0.0}));
    QVERIFY(waitUntil([&] { return !panel->merging(); }, 60000));
    QCOMPARE(int(timeline->keyframes().size()), first + 1);
    QVERIFY(waitUntil(
        [&] {
            return !panel->thumbnailRenderer()->busy() && !timeline->thumbnails()[first].isNull();
        },
        30000));
    // Votes 1 / 0: the merged keyframe shows the bone, not the skin.
    const QImage merged = timeline->thumbnails()[first];
    const double toBone = meanDifference(merged, bone), toSkin = meanDifference(merged, skin);
    qInfo("merged thumbnail: %.2f from bone, %.2f from skin", toBone, toSkin);
    QVERIFY2(toBone < toSkin, qPrintable(QString("%1 vs %2").arg(toBone).arg(toSkin)));
    // The keyframes changed: the votes start afresh.
    for (int r = 0; r < votes->rowCount(); ++r) QCOMPARE(votes->spinBox(r)->value(), 1.0);
}

void StudioTest::cleanupTestCase() {
    window_->close();
    QVERIFY(!QFile::exists(window_->recoveryPath()));
    window_.reset();
}

QTEST_MAIN(StudioTest)
#include "studio_test.moc"
