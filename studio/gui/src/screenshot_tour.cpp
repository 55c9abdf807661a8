#include "screenshot_tour.h"

#include <QCoreApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QListWidget>
#include <QSlider>
#include <QTabWidget>
#include <QThread>
#include <QTimer>
#include <cstdio>
#include <memory>

#include "async_renderer.h"
#include "comparison_panel.h"
#ifdef TFS_STUDIO_HAVE_EXPORT
#include "export_dialog.h"
#endif
#include <QFile>

#include "edit_runner.h"
#include "edit_workspace.h"
#include "main_window.h"
#include "message_bar.h"
#include "render_controller.h"
#include "studio_model.h"
#include "tf_curve_editor.h"
#include "tf_panel.h"
#include "tf_widget_editor.h"
#include "tfs/selection/masks.h"
#include "timeline_model.h"
#include "timeline_panel.h"
#include "track_view.h"
#include "tween_runner.h"
#include "vote_table.h"

namespace tfs::gui {

bool waitUntil(const std::function<bool()>& done, int timeoutMs) {
    QElapsedTimer clock;
    clock.start();
    while (!done()) {
        if (clock.elapsed() > timeoutMs) return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
        // Outside exec() deleteLater() would never run: replaced widgets would linger.
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        QThread::msleep(5);
    }
    QCoreApplication::processEvents();
    QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
    return true;
}

namespace {

/// The longest gap between ticks of a 10 ms timer: how long the event loop was kept from
/// answering (the studio promises no stall over 100 ms while it renders, edits and tweens).
class StallMeter {
  public:
    StallMeter() {
        timer_.setInterval(10);
        QObject::connect(&timer_, &QTimer::timeout,
                         [this] { longest_ = std::max(longest_, clock_.restart()); });
        clock_.start();
        timer_.start();
    }
    [[nodiscard]] qint64 longestMs() const { return longest_; }

  private:
    QTimer timer_;
    QElapsedTimer clock_;
    qint64 longest_ = 0;
};

/// The promise is 100 ms on an idle machine. The tour runs beside other tests on 2 shared cores,
/// so it allows 250 ms (TFS_STALL_BUDGET_MS overrides): a search or tween on the GUI thread
/// blocks for seconds and fails it; the scheduler's hiccups on a loaded machine do not.
qint64 stallBudgetMs() {
    bool ok = false;
    const qint64 budget = qEnvironmentVariableIntValue("TFS_STALL_BUDGET_MS", &ok);
    return ok && budget > 0 ? budget : 250;
}

bool fail(const char* what) {
    std::fprintf(stderr, "tfstudio --screenshot: %s\n", what);
    return false;
}

bool save(MainWindow& window, const QDir& dir, const QString& name) {
    QCoreApplication::processEvents();
    return window.grab().save(dir.filePath(name)) || fail("cannot write a screenshot");
}

bool idle(MainWindow& window) {
    return waitUntil([&] { return !window.renders()->renderer()->busy(); }, 60000);
}

bool tour(MainWindow& window, const QDir& dir, const QString& volume, const QString& tfA,
          const QString& tfB) {
    StudioModel* model = window.model();
    window.openVolume(volume);
    if (!waitUntil([&] { return !model->loading(); }, 60000) || !model->volume())
        return fail("the volume did not open");
    if (!model->addSourceFromFile(tfA) || !model->addSourceFromFile(tfB))
        return fail("the source TFs did not load");
    model->editSettings().generations = 15;
    model->editSettings().population = 24;
    if (!waitUntil([&] { return model->sources().back().image != nullptr; }, 60000) ||
        !idle(window))
        return fail("the sources did not render");
    // The user's selection: the skull's upper half on the bone source, all of the skin.
    const int n = model->sources().back().image->width;
    model->setSourceMask(1, rectangleMask(n, n, {n / 4, n / 8, n / 2, n / 3}));
    model->setSourceMask(0, rectangleMask(n, n, {n / 8, n / 2, 3 * n / 4, n / 3}));
    model->setSourceVote(0, 0.6);
    auto editStall = std::make_unique<StallMeter>();
    window.editWorkspace()->runEdit();
    if (!waitUntil([&] { return !window.editWorkspace()->runner()->running(); }, 120000))
        return fail("the edit did not finish");
    std::fprintf(stderr, "longest event-loop gap during the edit: %lld ms\n",
                 static_cast<long long>(editStall->longestMs()));
    if (editStall->longestMs() > stallBudgetMs())
        return fail("the event loop stalled during the edit (longer than the budget)");
    editStall.reset();
    if (!idle(window) || !save(window, dir, "edit.png")) return false;

    window.tabs()->setCurrentWidget(window.tfPanel());
    if (!waitUntil([&] { return window.tfPanel()->editor()->hasHistogram(); }, 30000))
        return fail("the histogram did not arrive");
    if (!save(window, dir, "tf-editor.png")) return false;
    {
        // A 2D TF shows the widget editor: one widget on bone, one on the skin's boundary.
        TransferFunction2D two;
        const double g = model->volume()->gradientMax();
        two.widgets.push_back({500, 900, 0.9 * g, 100, {0.95f, 0.9f, 0.8f}, 0.8});
        two.widgets.push_back({-400, 500, 0.6 * g, 0, {0.9f, 0.6f, 0.45f}, 0.3});
        model->changeTargetTf(two, "2D");
        // The value x gradient histogram behind the widgets comes from a worker too.
        waitUntil([&] { return !window.tfPanel()->widgetEditor()->histogram().isNull(); }, 30000);
        if (!idle(window) || !save(window, dir, "tf-editor-2d.png")) return false;
        model->undoStack()->undo();
        if (!idle(window)) return fail("the 1D target did not render again");
    }

    TimelineModel* timeline = window.timeline();
    timeline->setFrameSize(128);
    timeline->addKeyframe(model->sources()[0].tf, "skin");
    timeline->addKeyframe(*model->targetTf(), "edit");
    timeline->addKeyframe(model->sources()[1].tf, "bone");
    window.tabs()->setCurrentWidget(window.timelinePanel());
    // The tab's first layout and paint, before the tweens start.
    if (!waitUntil([&] { return window.timelinePanel()->isVisible(); }, 5000))
        return fail("the timeline tab did not show");
    auto tweenStall = std::make_unique<StallMeter>();
    window.timelinePanel()->generate();
    if (!waitUntil([&] { return !window.timelinePanel()->runner()->running(); }, 120000) ||
        timeline->frames().empty())
        return fail("the tweens did not finish");
    std::fprintf(stderr, "longest event-loop gap during the tweens: %lld ms\n",
                 static_cast<long long>(tweenStall->longestMs()));
    if (tweenStall->longestMs() > stallBudgetMs())
        return fail("the event loop stalled during the tweens (longer than the budget)");
    tweenStall.reset();
    waitUntil([&] { return !window.timelinePanel()->thumbnailRenderer()->busy(); }, 30000);
    TimelinePanel* panel = window.timelinePanel();
    panel->keyframeStrip()->setCurrentRow(1);  // the fisheye's focus
    panel->distortionBox()->setValue(3.0);
    // Two keyframes selected for an LOD merge, the second with a lower vote; and a hold.
    panel->keyframeStrip()->item(2)->setSelected(true);
    if (QDoubleSpinBox* vote = panel->voteTable()->spinBox(1)) vote->setValue(0.4);
    timeline->setHold(2, 0.5);
    // Two captions on their track row, the way the Caption... button keys them.
    panel->addCaption(QObject::tr("Skin"), 1.5, 0.0);
    panel->addCaption(QObject::tr("The skull beneath"), 2.0, timeline->keyTimes().back() * 0.55);
    window.timelinePanel()->scrubber()->setValue(int(timeline->frames().size()) / 3);
    if (!save(window, dir, "timeline.png")) return false;

#ifdef TFS_STUDIO_HAVE_EXPORT
    if (ExportDialog* dialog = window.exportDialog()) {
        const QString video = QDir::temp().filePath("tfstudio-tour.mp4");
        dialog->setOutputPath(video);
        // 16:9 and small: the tour's seconds (the dialog opens on 1080p).
        dialog->setSize(256, 144);
        dialog->show();
        if (!dialog->startExport() || !waitUntil([&] { return !dialog->running(); }, 120000) ||
            !dialog->lastError().isEmpty())
            return fail("the export did not finish");
        QCoreApplication::processEvents();
        if (!dialog->grab().save(dir.filePath("export.png"))) return fail("cannot write");
        dialog->hide();
        QFile::remove(video);
    }
#endif
    // The comparison: short segments and a small search keep the tour to seconds.
    for (int i = 0; i < int(timeline->segments().size()); ++i) {
        timeline::Segment s = timeline->segments()[i];
        s.frames = 6;
        timeline->setSegment(i, s);
    }
    model->editSettings().generations = 8;
    model->editSettings().population = 16;
    window.tabs()->setCurrentWidget(window.comparisonPanel());
    if (!window.comparisonPanel()->compare() ||
        !waitUntil([&] { return !window.comparisonPanel()->running(); }, 300000) ||
        !window.comparisonPanel()->result())
        return fail("the comparison did not finish");
    if (window.comparisonPanel()->result()->runs.size() != kComparedMethods.size())
        return fail("the comparison did not run every method");
    if (!save(window, dir, "compare.png")) return false;

    window.tabs()->setCurrentIndex(0);
    window.openVolume(dir.filePath("no-such-volume.nhdr"));
    waitUntil([&] { return !model->loading(); }, 10000);
    return save(window, dir, "message-bar.png");
}

}  // namespace

int runScreenshotTour(MainWindow& window, const QString& dir, const QString& volume,
                      const QString& tfA, const QString& tfB) {
    if (!QDir().mkpath(dir)) return fail("cannot create the output folder"), 1;
    window.resize(1280, 820);
    window.show();
    return tour(window, QDir(dir), volume, tfA, tfB) ? 0 : 1;
}

}  // namespace tfs::gui
