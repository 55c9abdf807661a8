// The track rows of the timeline as a user meets them: keys placed at the playhead, dragged in
// time (never onto or past a neighbour), copied, pasted and deleted, each one undo step, and the
// keyed tracks saved in the project file and read back.
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QToolButton>
#include <QtTest>
#include <numeric>

#include "caption_dialog.h"
#include "gui_test_support.h"
#include "message_bar.h"
#include "segment_table.h"
#include "tfs/core/camera.h"
#include "tfs/core/views.h"
#include "tfs/tf/tf_io.h"
#include "tfs/timeline/project.h"
#include "timeline_model.h"
#include "timeline_panel.h"
#include "track_view.h"
#include "tween_runner.h"
#include "viewport_widget.h"

using namespace tfs;
using namespace tfs::gui;
using namespace tfs::gui::testing;

class TracksTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void init();
    void keyCameraPutsTheViewAtThePlayhead();
    void draggingAKeyMovesItAndUndoRestoresIt();
    void twoKeysCannotShareATime();
    void copyPastePutsAKeyAtThePlayhead();
    void deleteIsOneUndoStep();
    void clickingATfKeySelectsItsKeyframe();
    void draggingATfKeyMovesItByWholeFrames();
    void segmentTableEditsAreUndoSteps();
    void addingAKeyframeIsAnUndoStep();
    void keyedTracksAreSavedAndReloaded();
    void scrubbingShowsTheTracksAtFullResolution();
    void turntableIsOneAction();
    void orbitToAViewReplacesTheKeysInItsWay();
    void theFisheyeWarpsTheAxisLikeTheRuler();
    void captionsAreWrittenAndEditedInTheStudio();
    void cleanupTestCase();

  private:
    /// Two camera keys, at 0.2 s (azimuth 0) and 0.8 s (azimuth 40), through the buttons.
    void keyTwoCameras();
    void drag(const QPointF& from, double toSeconds);

    std::unique_ptr<MainWindow> window_;
    QTemporaryDir scratch_;
    TrackView* view_ = nullptr;
    TimelineModel* timeline_ = nullptr;
};

void TracksTest::initTestCase() {
    isolate("tfstudio-tracks-tests");
    QVERIFY(scratch_.isValid());
    window_ = windowOnSampleVolume();
    QVERIFY(window_);
    window_->setUnsavedPrompt([](const QString&) { return MainWindow::UnsavedAnswer::Discard; });
    window_->tabs()->setCurrentWidget(window_->timelinePanel());
    view_ = window_->timelinePanel()->trackView();
    timeline_ = window_->timeline();
}

void TracksTest::init() {
    // Two keyframes, one segment of 10 frames at 10 fps: the second key at 1 s, and its frame
    // shows until the video ends at 1.1 s.
    while (!timeline_->keyframes().empty()) timeline_->removeKeyframe(0);
    timeline_->setTracks({});
    timeline_->setFps(10);
    for (const char* name : {"tf/ct-skin.json", "tf/ct-bone.json"})
        timeline_->addKeyframe(loadTransferFunction(samplePath(name).toStdString()), name);
    timeline_->setSegment(0, {timeline::TweenMethod::Linear, 10});
    window_->renders()->setCamera(Camera{}, false);
    QCOMPARE(timeline_->keyTimes().back(), 1.0);
    QCOMPARE(timeline_->end(), 1.1);
}

void TracksTest::keyTwoCameras() {
    view_->setPlayhead(0.2);
    window_->timelinePanel()->keyCameraButton()->click();
    Camera turned;
    turned.azimuth = 40;
    window_->renders()->setCamera(turned, false);
    view_->setPlayhead(0.8);
    window_->timelinePanel()->keyCameraButton()->click();
    QVERIFY2(int(timeline_->tracks().camera.size()) == 2,
             qPrintable(window_->messageBar()->text()));
}

void TracksTest::drag(const QPointF& from, double toSeconds) {
    const QPoint start = from.toPoint();
    const QPoint end(int(std::lround(view_->xOf(toSeconds))), start.y());
    QTest::mousePress(view_, Qt::LeftButton, {}, start);
    QTest::mouseMove(view_, (start + end) / 2);
    QTest::mouseMove(view_, end);
    QTest::mouseRelease(view_, Qt::LeftButton, {}, end);
}

void TracksTest::keyCameraPutsTheViewAtThePlayhead() {
    QUndoStack* undo = window_->model()->undoStack();
    const int steps = undo->index();
    keyTwoCameras();
    QCOMPARE(undo->index(), steps + 2);
    const auto& keys = timeline_->tracks().camera;
    QCOMPARE(keys[0].time, 0.2);
    QCOMPARE(keys[0].camera.azimuth, 0.0);
    QCOMPARE(keys[1].time, 0.8);
    QCOMPARE(keys[1].camera.azimuth, 40.0);
    // Keying again at a key's time replaces that key rather than stacking a second one.
    Camera other;
    other.azimuth = 75;
    window_->renders()->setCamera(other, false);
    window_->timelinePanel()->keyCameraButton()->click();
    QCOMPARE(int(timeline_->tracks().camera.size()), 2);
    QCOMPARE(timeline_->tracks().camera[1].camera.azimuth, 75.0);
    undo->undo();
    QCOMPARE(timeline_->tracks().camera[1].camera.azimuth, 40.0);
    undo->undo();
    QCOMPARE(int(timeline_->tracks().camera.size()), 1);
}

void TracksTest::draggingAKeyMovesItAndUndoRestoresIt() {
    keyTwoCameras();
    QUndoStack* undo = window_->model()->undoStack();
    const int steps = undo->index();
    drag(view_->keyPoint(TrackView::CameraRow, 0), 0.5);
    QCOMPARE(undo->index(), steps + 1);  // the whole drag, one step
    const double pixel = view_->timeAt(1) - view_->timeAt(0);
    const double moved = timeline_->tracks().camera[0].time;
    QVERIFY2(std::abs(moved - 0.5) <= 1.5 * pixel, qPrintable(QString::number(moved)));
    QCOMPARE(timeline_->tracks().camera[0].camera.azimuth, 0.0);  // the key moved, not its value
    undo->undo();
    QCOMPARE(timeline_->tracks().camera[0].time, 0.2);
    undo->redo();
    QCOMPARE(timeline_->tracks().camera[0].time, moved);
}

void TracksTest::twoKeysCannotShareATime() {
    keyTwoCameras();
    // Dragged past its neighbour, the first key stops just before it.
    drag(view_->keyPoint(TrackView::CameraRow, 0), 0.95);
    const auto& keys = timeline_->tracks().camera;
    QCOMPARE(int(keys.size()), 2);
    QVERIFY(keys[0].time < keys[1].time);
    QVERIFY(keys[0].time > 0.7);
    QCOMPARE(keys[1].time, 0.8);
    // And the last key stays inside the animation.
    drag(view_->keyPoint(TrackView::CameraRow, 1), 3.0);
    QVERIFY(timeline_->tracks().camera[1].time <= timeline_->end());
    // toAnimation validates the tracks: it throws for two keys at one time.
    QCOMPARE(int(timeline_->toAnimation(*window_->model()).tracks.camera.size()), 2);
    // Pasting onto a key's time is refused.
    view_->select(TrackView::CameraRow, 0);
    view_->copySelected();
    view_->setPlayhead(timeline_->tracks().camera[1].time);
    QSignalSpy errors(view_, &TrackView::error);
    view_->paste();
    QCOMPARE(errors.count(), 1);
    QCOMPARE(int(timeline_->tracks().camera.size()), 2);
}

void TracksTest::copyPastePutsAKeyAtThePlayhead() {
    keyTwoCameras();
    QUndoStack* undo = window_->model()->undoStack();
    QTest::mouseClick(view_, Qt::LeftButton, {},
                      view_->keyPoint(TrackView::CameraRow, 1).toPoint());
    QCOMPARE(view_->selectedRow(), int(TrackView::CameraRow));
    QCOMPARE(view_->selectedIndex(), 1);
    view_->setFocus();
    QTest::keyClick(view_, Qt::Key_C, Qt::ControlModifier);
    view_->setPlayhead(0.5);
    const int steps = undo->index();
    QTest::keyClick(view_, Qt::Key_V, Qt::ControlModifier);
    QCOMPARE(undo->index(), steps + 1);
    const auto& keys = timeline_->tracks().camera;
    QCOMPARE(int(keys.size()), 3);
    QCOMPARE(keys[1].time, 0.5);
    QCOMPARE(keys[1].camera.azimuth, 40.0);  // a copy of the key at 0.8 s
    QCOMPARE(keys[2].time, 0.8);
    undo->undo();
    QCOMPARE(int(timeline_->tracks().camera.size()), 2);
}

void TracksTest::deleteIsOneUndoStep() {
    keyTwoCameras();
    QUndoStack* undo = window_->model()->undoStack();
    QTest::mouseClick(view_, Qt::LeftButton, {},
                      view_->keyPoint(TrackView::CameraRow, 0).toPoint());
    const int steps = undo->index();
    view_->setFocus();
    QTest::keyClick(view_, Qt::Key_Delete);
    QCOMPARE(undo->index(), steps + 1);
    QCOMPARE(int(timeline_->tracks().camera.size()), 1);
    QCOMPARE(timeline_->tracks().camera[0].time, 0.8);
    undo->undo();
    QCOMPARE(int(timeline_->tracks().camera.size()), 2);
    QCOMPARE(timeline_->tracks().camera[0].time, 0.2);
}

void TracksTest::clickingATfKeySelectsItsKeyframe() {
    QListWidget* strip = window_->timelinePanel()->keyframeStrip();
    strip->setCurrentRow(0);
    const QPointF second = view_->keyPoint(TrackView::TfRow, 1);
    QCOMPARE(second.x(), view_->xOf(1.0));  // keyframe 2 at 10 frames / 10 fps
    QTest::mouseClick(view_, Qt::LeftButton, {}, second.toPoint());
    QCOMPARE(strip->currentRow(), 1);
}

// Three keyframes, 10 frames a segment at 10 fps: keys at 0, 1 and 2 s. Dragging the middle one
// to 1.4 s gives the first segment 14 frames and the second 6, so the last key stays at 2 s;
// dragging the last one moves the end; the first one stays at 0; each drag is one undo step.
void TracksTest::draggingATfKeyMovesItByWholeFrames() {
    timeline_->addKeyframe(loadTransferFunction(samplePath("tf/ct-skin.json").toStdString()),
                           "third");
    timeline_->setSegment(1, {timeline::TweenMethod::Linear, 10});
    QCOMPARE(timeline_->keyTimes(), (std::vector<double>{0.0, 1.0, 2.0}));
    QUndoStack* undo = window_->model()->undoStack();
    const int steps = undo->index();
    const double pixel = view_->timeAt(1) - view_->timeAt(0);
    drag(view_->keyPoint(TrackView::TfRow, 1), 1.4);
    QCOMPARE(undo->index(), steps + 1);
    const auto frames = [&] {
        return std::vector<int>{timeline_->segments()[0].frames, timeline_->segments()[1].frames};
    };
    // The frame nearest the mouse: 1.4 s within a pixel's rounding.
    const int first = frames()[0];
    QVERIFY2(std::abs(first - 14) <= int(std::ceil(pixel * 10)),
             qPrintable(QString::number(first)));
    QCOMPARE(frames()[0] + frames()[1], 20);
    QCOMPARE(timeline_->keyTimes().back(), 2.0);
    QCOMPARE(timeline_->segments()[0].method, timeline::TweenMethod::Linear);  // only frames
    // Not past its neighbours: each segment keeps at least one frame.
    drag(view_->keyPoint(TrackView::TfRow, 1), 2.5);
    QCOMPARE(frames(), (std::vector<int>{19, 1}));
    drag(view_->keyPoint(TrackView::TfRow, 1), -1.0);
    QCOMPARE(frames(), (std::vector<int>{1, 19}));
    // The last key moves the end.
    drag(view_->keyPoint(TrackView::TfRow, 2), 3.0);
    QCOMPARE(timeline_->segments()[1].frames, 29);
    QCOMPARE(timeline_->keyTimes().back(), 3.0);
    QCOMPARE(undo->index(), steps + 4);
    // The first key stays at 0 and makes no step.
    drag(view_->keyPoint(TrackView::TfRow, 0), 0.5);
    QCOMPARE(timeline_->keyTimes().front(), 0.0);
    QCOMPARE(undo->index(), steps + 4);
    for (int i = 0; i < 4; ++i) undo->undo();
    QCOMPARE(frames(), (std::vector<int>{10, 10}));
    QCOMPARE(timeline_->keyTimes(), (std::vector<double>{0.0, 1.0, 2.0}));
    // Undo gives back the frames only: a method chosen in the segment table since stays.
    undo->redo();
    timeline_->setSegment(0, {timeline::TweenMethod::OptimalTransport, frames()[0]});
    undo->undo();
    QCOMPARE(frames(), (std::vector<int>{10, 10}));
    QCOMPARE(timeline_->segments()[0].method, timeline::TweenMethod::OptimalTransport);
    // Once the keyframes change, the step's frames are other segments': undo leaves them and
    // drops the step.
    undo->redo();
    const std::vector<int> moved = frames();
    timeline_->addKeyframe(loadTransferFunction(samplePath("tf/ct-bone.json").toStdString()),
                           "fourth");
    const int count = undo->count();
    undo->undo();
    QCOMPARE(frames(), moved);
    QCOMPARE(undo->count(), count - 1);
}

// The segment table's edits are undo steps: the spin box's steps on one segment merge into one,
// a method change is another; once the keyframes change the steps are dropped.
void TracksTest::segmentTableEditsAreUndoSteps() {
    SegmentTable* table = window_->timelinePanel()->segmentTable();
    auto* frames = qobject_cast<QSpinBox*>(table->cellWidget(0, SegmentTable::FramesColumn));
    auto* method = qobject_cast<QComboBox*>(table->cellWidget(0, SegmentTable::MethodColumn));
    QVERIFY(frames && method);
    QUndoStack* undo = window_->model()->undoStack();
    const int steps = undo->index();
    for (int i = 0; i < 3; ++i) frames->stepUp();
    QCOMPARE(timeline_->segments()[0].frames, 13);
    QCOMPARE(undo->index(), steps + 1);
    method->setCurrentIndex(method->findData(int(timeline::TweenMethod::OptimalTransport)));
    QCOMPARE(timeline_->segments()[0].method, timeline::TweenMethod::OptimalTransport);
    QCOMPARE(undo->index(), steps + 2);
    undo->undo();
    QCOMPARE(timeline_->segments()[0].method, timeline::TweenMethod::Linear);
    QCOMPARE(timeline_->segments()[0].frames, 13);
    QCOMPARE(table->segment(0).method, timeline::TweenMethod::Linear);  // the table follows
    undo->undo();
    QCOMPARE(timeline_->segments()[0].frames, 10);
    QCOMPARE(frames->value(), 10);
    undo->redo();
    QCOMPARE(timeline_->segments()[0].frames, 13);
    // Another keyframe: the step is another segment's now, and undo drops it.
    timeline_->addKeyframe(loadTransferFunction(samplePath("tf/ct-bone.json").toStdString()),
                           "third");
    const int count = undo->count();
    undo->undo();
    QCOMPARE(timeline_->segments()[0].frames, 13);
    QCOMPARE(undo->count(), count - 1);
}

// "Add target as keyframe" is an undo step, and the steps before it still undo after it is
// undone (their segments are the same again).
void TracksTest::addingAKeyframeIsAnUndoStep() {
    QVERIFY(window_->model()->targetTf());
    SegmentTable* table = window_->timelinePanel()->segmentTable();
    auto* frames = qobject_cast<QSpinBox*>(table->cellWidget(0, SegmentTable::FramesColumn));
    QVERIFY(frames);
    QUndoStack* undo = window_->model()->undoStack();
    const int steps = undo->index();
    frames->setValue(12);
    window_->timelinePanel()->addTargetAsKeyframe();
    QCOMPARE(int(timeline_->keyframes().size()), 3);
    QCOMPARE(undo->index(), steps + 2);
    undo->undo();
    QCOMPARE(int(timeline_->keyframes().size()), 2);
    QCOMPARE(int(timeline_->segments().size()), 1);
    undo->undo();
    QCOMPARE(timeline_->segments()[0].frames, 10);
    undo->redo();
    undo->redo();
    QCOMPARE(timeline_->segments()[0].frames, 12);
    QCOMPARE(int(timeline_->keyframes().size()), 3);
    QCOMPARE(QString::fromStdString(timeline_->keyframes()[2].label), QString("key 3"));
    QCOMPARE(undo->index(), steps + 2);
}

void TracksTest::keyedTracksAreSavedAndReloaded() {
    keyTwoCameras();
    timeline::Tracks tracks = timeline_->tracks();
    for (double t : {0.1, 0.9}) {
        timeline::ClippingKey key;
        key.time = t;
        key.clipping.planes.push_back({{1, 0, 0}, 20 + 100 * t});
        key.clipping.cap = true;
        tracks.clipping.push_back(key);
    }
    timeline_->setTracks(tracks);
    const QString path = scratch_.filePath("keyed.json");
    QVERIFY(window_->saveProject(path));
    timeline_->setTracks({});
    QVERIFY(window_->openProject(path));
    const timeline::Tracks& read = timeline_->tracks();
    QCOMPARE(int(read.camera.size()), 2);
    QCOMPARE(read.camera[1].time, 0.8);
    QCOMPARE(read.camera[1].camera.azimuth, 40.0);
    QCOMPARE(int(read.clipping.size()), 2);
    QCOMPARE(read.clipping[1].time, 0.9);
    QCOMPARE(read.clipping[1].clipping.planes[0].d, 110.0);
    QVERIFY(read.clipping[1].clipping.cap);
}

void TracksTest::scrubbingShowsTheTracksAtFullResolution() {
    keyTwoCameras();
    TimelinePanel* panel = window_->timelinePanel();
    timeline_->setFrameSize(48);
    panel->generate();
    QVERIFY(waitUntil([&] { return !panel->runner()->running(); }, 60000));
    const auto& frames = timeline_->frames();
    QCOMPARE(int(frames.size()), 11);
    // The frames follow the camera track (azimuth 0 until 0.2 s, 40 from 0.8 s) ...
    QCOMPARE(frames.front().camera.azimuth, 0.0);
    QCOMPARE(frames.back().camera.azimuth, 40.0);
    QVERIFY(frames[5].camera.azimuth > 0 && frames[5].camera.azimuth < 40);
    // ... and the scrubber shows each cached frame as it is, at the frame size.
    panel->scrubber()->setValue(5);
    QCOMPARE(panel->preview()->image().size(), QSize(48, 48));
    QCOMPARE(panel->preview()->image(), timeline_->frameImages()[5]);
    QCOMPARE(view_->playhead(), frames[5].time);
    // A click on the time axis scrubs to the frame nearest that time.
    const QPoint at(int(std::lround(view_->xOf(frames[8].time))), 2);
    QTest::mouseClick(view_, Qt::LeftButton, {}, at);
    QCOMPARE(panel->scrubber()->value(), 8);
    timeline_->setFrames({});
}

void TracksTest::turntableIsOneAction() {
    QUndoStack* undo = window_->model()->undoStack();
    const int steps = undo->index();
    Camera start;
    start.azimuth = 10;
    window_->renders()->setCamera(start, false);
    view_->setPlayhead(0.25);
    QMenu* moves = window_->timelinePanel()->cameraMoveButton()->menu();
    QVERIFY(moves);
    moves->actions()[0]->trigger();  // Turntable 360
    QCOMPARE(undo->index(), steps + 1);
    const auto& keys = timeline_->tracks().camera;
    QCOMPARE(int(keys.size()), 2);
    QCOMPARE(keys[0].time, 0.25);
    QCOMPARE(keys[1].time, timeline_->end());
    QCOMPARE(keys[0].camera.azimuth, 10.0);
    QVERIFY(keys[0].turntable.has_value());
    const auto up = superiorAxis(window_->model()->volume()->volume());
    for (int q = 0; q < 3; ++q) QCOMPARE(keys[0].turntable->axis[q], up[q]);
    QCOMPARE(keys[0].turntable->degrees, 360.0);
    // Half way through, the head has turned half way round its superior axis.
    const Camera half = timeline::cameraAt(keys, (keys[0].time + keys[1].time) / 2);
    const Camera expected = timeline::rotateCamera(keys[0].camera, up, 180.0);
    const auto dirOf = [](const Camera& c) { return makeFrame(c, {0, 0, 0}, 1.0).direction; };
    for (int q = 0; q < 3; ++q) QVERIFY(std::abs(dirOf(half)[q] - dirOf(expected)[q]) < 1e-3);
    undo->undo();
    QVERIFY(timeline_->tracks().camera.empty());
    // No time left after the playhead: refused, nothing keyed.
    view_->setPlayhead(timeline_->end());
    moves->actions()[0]->trigger();
    QVERIFY(timeline_->tracks().camera.empty());
    QVERIFY(window_->messageBar()->text().contains("no time left"));
}

void TracksTest::orbitToAViewReplacesTheKeysInItsWay() {
    view_->setPlayhead(0.5);
    window_->timelinePanel()->keyCameraButton()->click();
    QCOMPARE(int(timeline_->tracks().camera.size()), 1);
    view_->setPlayhead(0.25);
    QMenu* moves = window_->timelinePanel()->cameraMoveButton()->menu();
    QAction* left = nullptr;
    for (QAction* a : moves->actions())
        if (a->text() == "Orbit to left") left = a;
    QVERIFY(left);
    left->trigger();
    const auto& keys = timeline_->tracks().camera;
    QCOMPARE(int(keys.size()), 2);  // the key at 0.5 s gave way
    QCOMPARE(keys[0].time, 0.25);
    QCOMPARE(keys[1].time, timeline_->end());
    const Volume& volume = window_->model()->volume()->volume();
    const Camera want = viewCamera(volume, NamedView::Left, window_->model()->camera());
    QCOMPARE(keys[1].camera.azimuth, want.azimuth);
    QCOMPARE(keys[1].camera.elevation, want.elevation);
    window_->model()->undoStack()->undo();
    QCOMPARE(int(timeline_->tracks().camera.size()), 1);
    QCOMPARE(timeline_->tracks().camera[0].time, 0.5);
}

// The axis runs in the exported video's time: with a fisheye each frame starts where the
// duration ruler puts it (the display time before it), and a click there finds its time again.
void TracksTest::theFisheyeWarpsTheAxisLikeTheRuler() {
    TimelinePanel* panel = window_->timelinePanel();
    timeline_->setFrameSize(48);
    timeline_->setFisheye(1, 3.0);
    panel->generate();
    QVERIFY(waitUntil([&] { return !panel->runner()->running(); }, 60000));
    const auto& frames = timeline_->frames();
    QCOMPARE(int(frames.size()), 11);
    const std::vector<double> d = timeline_->displayDurations();
    QCOMPARE(int(d.size()), 11);
    QVERIFY(d[10] > d[9] && d[9] > d[0]);  // the focus, the last key, shows longest
    const double total = std::accumulate(d.begin(), d.end(), 0.0);
    QVERIFY(std::abs(total - timeline_->end()) < 1e-9);
    const double x0 = view_->xOf(0), x1 = view_->xOf(timeline_->end());
    double before = 0;
    for (int j = 0; j < 11; ++j) {
        const double x = view_->xOf(frames[j].time);
        QVERIFY2(std::abs(x - (x0 + before / total * (x1 - x0))) < 1e-6,
                 qPrintable(QString("frame %1 at %2 px").arg(j).arg(x)));
        QVERIFY(std::abs(view_->timeAt(x) - frames[j].time) < 1e-9);
        before += d[j];
    }
    // Without the warp the axis is even again.
    timeline_->setFisheye(1, 0.0);
    QVERIFY(std::abs(view_->xOf(0.5) - (x0 + 0.5 / 1.1 * (x1 - x0))) < 1e-6);
    timeline_->setFrames({});
}

// Answers the caption dialog that `open` asks for with `text` and `seconds` (an empty text:
// cancels it), running `during` while it is open; returns whether one came up. The poll is
// this call's own, so nothing of it outlives a failure.
bool answerCaptionDialog(const std::function<void()>& open, const QString& text, double seconds,
                         const std::function<void()>& during = {}) {
    bool shown = false;
    QTimer poll;
    poll.setInterval(5);
    QObject::connect(&poll, &QTimer::timeout, [&] {
        auto* dialog = qobject_cast<CaptionDialog*>(QApplication::activeModalWidget());
        if (!dialog) return;
        poll.stop();
        shown = true;
        if (during) during();
        if (text.isEmpty()) return dialog->reject();
        dialog->textEdit()->setText(text);
        dialog->durationBox()->setValue(seconds);
        dialog->accept();
    });
    poll.start();
    open();
    // A queued request (the double-click's) opens its dialog once the event loop runs.
    waitUntil([&] { return shown; }, 3000);
    return shown;
}

void TracksTest::captionsAreWrittenAndEditedInTheStudio() {
    TimelinePanel* panel = window_->timelinePanel();
    QUndoStack* undo = window_->model()->undoStack();
    const int steps = undo->index();
    // The button with no caption selected: a new caption at the playhead.
    view_->setPlayhead(0.3);
    view_->select(-1, -1);
    // Playback moving the playhead while the dialog is open does not move the caption.
    QVERIFY(answerCaptionDialog([&] { panel->captionButton()->click(); }, "  Skin  ", 1.5,
                                [&] { view_->setPlayhead(0.9); }));
    QCOMPARE(undo->index(), steps + 1);
    QCOMPARE(int(timeline_->tracks().captions.size()), 1);
    QCOMPARE(timeline_->tracks().captions[0].time, 0.3);
    QCOMPARE(timeline_->tracks().captions[0].duration, 1.5);
    QCOMPARE(QString::fromStdString(timeline_->tracks().captions[0].text), QString("Skin"));
    // A double-click on its key opens it for editing: new text and duration, same time.
    QTest::mouseClick(view_, Qt::LeftButton, {},
                      view_->keyPoint(TrackView::CaptionRow, 0).toPoint());
    QVERIFY(answerCaptionDialog(
        [&] {
            QTest::mouseDClick(view_, Qt::LeftButton, {},
                               view_->keyPoint(TrackView::CaptionRow, 0).toPoint());
        },
        "Skull", 3.0));
    QCOMPARE(undo->index(), steps + 2);
    QCOMPARE(int(timeline_->tracks().captions.size()), 1);
    QCOMPARE(timeline_->tracks().captions[0].time, 0.3);
    QCOMPARE(timeline_->tracks().captions[0].duration, 3.0);
    QCOMPARE(QString::fromStdString(timeline_->tracks().captions[0].text), QString("Skull"));
    // Cancelling changes nothing; a blank caption is refused with a message.
    QVERIFY(answerCaptionDialog([&] { panel->captionButton()->click(); }, "", 0.0));
    QCOMPARE(undo->index(), steps + 2);
    panel->addCaption("   ", 2.0, 0.5);
    QVERIFY2(window_->messageBar()->text().contains("blank"),
             qPrintable(window_->messageBar()->text()));
    panel->editCaption(0, "Bone", 0.0);
    QVERIFY2(window_->messageBar()->text().contains("more than 0 s"),
             qPrintable(window_->messageBar()->text()));
    QCOMPARE(undo->index(), steps + 2);
    // A click off the keys drops the selection: the button adds a caption again.
    QTest::mouseClick(
        view_, Qt::LeftButton, {},
        QPoint(int(view_->xOf(0.7)), int(view_->keyPoint(TrackView::CaptionRow, 0).y())));
    QCOMPARE(view_->selectedRow(), -1);
    QVERIFY(answerCaptionDialog([&] { panel->captionButton()->click(); }, "Bone", 2.0));
    QCOMPARE(int(timeline_->tracks().captions.size()), 2);
    QCOMPARE(QString::fromStdString(timeline_->tracks().captions[1].text), QString("Bone"));
    QVERIFY(std::abs(timeline_->tracks().captions[1].time - 0.7) < 0.05);
    undo->undo();
    // Each was one undo step.
    undo->undo();
    QCOMPARE(QString::fromStdString(timeline_->tracks().captions[0].text), QString("Skin"));
    undo->undo();
    QVERIFY(timeline_->tracks().captions.empty());
    undo->redo();
    QCOMPARE(int(timeline_->tracks().captions.size()), 1);
}

void TracksTest::cleanupTestCase() { window_.reset(); }

QTEST_MAIN(TracksTest)
#include "tracks_test.moc"
