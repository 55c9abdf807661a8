// The timeline and the comparison as a user meets them: removing a keyframe is one undo step
// and the ruler follows it, the displayed durations are the export library's, and the
// comparison's chart plots what its text measures.
#include <QLabel>
#include <QListWidget>
#include <QProgressBar>
#include <QPushButton>
#include <QSlider>
#include <QtCharts>
#include <QtTest>

#include "comparison_panel.h"
#include "duration_ruler.h"
#include "gui_test_support.h"
#include "method_names.h"
#include "segment_table.h"
#include "tfs/tf/tf_io.h"
#include "tfs/timeline/durations.h"
#include "timeline_model.h"
#include "tween_runner.h"

using namespace tfs;
using namespace tfs::gui;
using namespace tfs::gui::testing;

namespace {

std::vector<double> yValues(const QLineSeries* series) {
    std::vector<double> v;
    for (const QPointF& p : series->points()) v.push_back(p.y());
    return v;
}

}  // namespace

class TimelineTest : public QObject {
    Q_OBJECT
  private slots:
    void initTestCase();
    void removingAKeyframeIsOneUndoStep();
    void durationsAreTheLibrarys();
    void comparisonPlotsWhatItsTextMeasures();
    void similarityProgressMovesPerGeneration();
    void cleanupTestCase();

  private:
    /// Keyframes skin, bone (and skull) with linear segments of the given frame counts, tweened.
    void tween(const std::vector<int>& frames);

    std::unique_ptr<MainWindow> window_;
    std::vector<TransferFunction> tfs_;
};

void TimelineTest::initTestCase() {
    isolate("tfstudio-timeline-tests");
    window_ = windowOnSampleVolume();
    QVERIFY(window_);
    window_->setUnsavedPrompt([](const QString&) { return MainWindow::UnsavedAnswer::Discard; });
    for (const char* name : {"tf/ct-skin.json", "tf/ct-bone.json", "tf/ct-skull-skin.json"})
        tfs_.push_back(loadTransferFunction(samplePath(name).toStdString()));
    window_->timeline()->setFrameSize(32);
    window_->tabs()->setCurrentWidget(window_->timelinePanel());
}

void TimelineTest::tween(const std::vector<int>& frames) {
    TimelineModel* timeline = window_->timeline();
    TimelinePanel* panel = window_->timelinePanel();
    while (!timeline->keyframes().empty()) timeline->removeKeyframe(0);
    const char* labels[] = {"skin", "bone", "skull"};
    for (std::size_t k = 0; k <= frames.size(); ++k) timeline->addKeyframe(tfs_[k], labels[k]);
    for (std::size_t s = 0; s < frames.size(); ++s)
        timeline->setSegment(int(s), {timeline::TweenMethod::Linear, frames[s]});
    panel->generate();
    QVERIFY(waitUntil([&] { return !panel->runner()->running(); }, 60000));
    int expected = 1;
    for (int n : frames) expected += n;
    QCOMPARE(int(timeline->frames().size()), expected);
}

void TimelineTest::removingAKeyframeIsOneUndoStep() {
    TimelineModel* timeline = window_->timeline();
    TimelinePanel* panel = window_->timelinePanel();
    QUndoStack* undo = window_->model()->undoStack();
    tween({3, 5});
    if (QTest::currentTestFailed()) return;
    const std::vector<double> before = panel->ruler()->durations();
    QCOMPARE(int(before.size()), 9);
    const int steps = undo->index();

    panel->keyframeStrip()->setCurrentRow(1);
    QTest::mouseClick(panel->removeKeyframeButton(), Qt::LeftButton);
    QCOMPARE(undo->index(), steps + 1);
    QCOMPARE(undo->undoText(), QString("Remove keyframe 2 (bone)"));
    QCOMPARE(int(timeline->keyframes().size()), 2);
    QCOMPARE(timeline->keyframes()[1].label, std::string("skull"));
    QCOMPARE(int(timeline->segments().size()), 1);
    QCOMPARE(panel->segmentTable()->rowCount(), 1);
    // The tweens showed the keyframe that went: the ruler and the model agree there are none.
    QCOMPARE(int(timeline->frames().size()), 0);
    QCOMPARE(int(panel->ruler()->durations().size()), 0);
    QVERIFY(!panel->scrubber()->isEnabled());

    undo->undo();
    QCOMPARE(int(timeline->keyframes().size()), 3);
    QCOMPARE(timeline->keyframes()[1].label, std::string("bone"));
    QCOMPARE(panel->keyframeStrip()->count(), 3);
    QCOMPARE(panel->keyframeStrip()->item(1)->text(), QString("bone"));
    QCOMPARE(timeline->segments()[0].frames, 3);
    QCOMPARE(timeline->segments()[1].frames, 5);
    QCOMPARE(panel->segmentTable()->segment(1).frames, 5);
    QCOMPARE(int(timeline->frames().size()), 9);
    QCOMPARE(panel->ruler()->durations(), before);
    QCOMPARE(panel->scrubber()->maximum(), 8);

    undo->redo();
    QCOMPARE(int(timeline->keyframes().size()), 2);
    QCOMPARE(int(panel->ruler()->durations().size()), 0);
    undo->undo();
}

void TimelineTest::durationsAreTheLibrarys() {
    TimelineModel* timeline = window_->timeline();
    TimelinePanel* panel = window_->timelinePanel();
    // Segments of different frame counts, a hold and the fisheye on the middle keyframe: where
    // a rule of the studio's own (positions per segment) and the library's (per frame) differ.
    tween({3, 6});
    if (QTest::currentTestFailed()) return;
    timeline->setHold(2, 0.5);
    panel->keyframeStrip()->setCurrentRow(1);
    panel->distortionBox()->setValue(2.0);
    QCOMPARE(timeline->fisheyeFocus(), 1);

    timeline::Sequence sequence;
    sequence.frames = timeline->frames();
    timeline::Animation animation = timeline->toAnimation(*window_->model());
    const std::vector<double> expected = timeline::frameDurations(animation, sequence);
    animation.fisheye.reset();
    const std::vector<double> unwarped = timeline::frameDurations(animation, sequence);
    double warp = 0;
    for (std::size_t j = 0; j < expected.size(); ++j)
        warp = std::max(warp, std::abs(expected[j] - unwarped[j]));
    QVERIFY2(warp > 1e-3, "the fisheye must be in effect for this test to mean anything");

    const std::vector<double> shown = timeline->displayDurations();
    const std::vector<double>& ruler = panel->ruler()->durations();
    QCOMPARE(shown.size(), expected.size());
    QCOMPARE(ruler.size(), expected.size());
    for (std::size_t j = 0; j < expected.size(); ++j) {
        QVERIFY2(std::abs(shown[j] - expected[j]) < 1e-12, qPrintable(QString::number(j)));
        QVERIFY2(std::abs(ruler[j] - expected[j]) < 1e-12, qPrintable(QString::number(j)));
    }
    panel->distortionBox()->setValue(0.0);
}

void TimelineTest::comparisonPlotsWhatItsTextMeasures() {
    StudioModel* model = window_->model();
    tween({3});
    if (QTest::currentTestFailed()) return;
    // Searches long enough (several hundred ms per in-between) that the bar's states outlast the
    // 100 ms progress throttle and the polling below (3 x 8 finished between two polls).
    model->editSettings().generations = 4;
    model->editSettings().population = 16;
    ComparisonPanel* panel = window_->comparisonPanel();
    window_->tabs()->setCurrentWidget(panel);
    QVERIFY(panel->compare());
    // The bar follows the similarity tween's in-betweens (it was a busy bar throughout).
    auto* bar = panel->findChild<QProgressBar*>();
    QStringList texts;
    QVERIFY(waitUntil(
        [&] {
            if (bar->maximum() > 0 && (texts.isEmpty() || texts.back() != bar->text()))
                texts << bar->text();
            return !panel->running();
        },
        120000));
    QVERIFY2(texts.join(" | ").contains("similarity: in-between 1/2"),
             qPrintable(texts.join(" | ")));
    QVERIFY(panel->result());
    const auto& runs = panel->result()->runs;
    QCOMPARE(runs.size(), kComparedMethods.size());

    QList<QLineSeries*> lines;
    for (QAbstractSeries* s : panel->similarityChart()->chart()->series())
        if (auto* line = qobject_cast<QLineSeries*>(s)) lines << line;
    auto named = [&](const QString& name) -> QLineSeries* {
        for (QLineSeries* line : lines)
            if (line->name() == name) return line;
        return nullptr;
    };
    const QString summary = panel->summary()->text();
    QVERIFY2(summary.contains("Mean |S - target|") && summary.contains("aimed at"),
             qPrintable(summary));
    int targetLines = 0;
    for (QLineSeries* line : lines)
        if (line->name().startsWith("target: ")) ++targetLines;
    QVERIFY(targetLines >= 1);
    for (const ComparisonRun& run : runs) {
        const QString name = methodName(run.method).toLower();
        std::vector<double> s1, target1;
        for (const timeline::FrameMetrics& f : run.metrics.frames) {
            s1.push_back(f.s1);
            target1.push_back(f.target1);
        }
        QLineSeries* measured = named(name + " S");
        QVERIFY2(measured, qPrintable(name));
        QCOMPARE(yValues(measured), s1);
        // Exactly one dashed line holds the targets this method's frames aimed at.
        int holding = 0;
        for (QLineSeries* line : lines) {
            if (!line->name().startsWith("target: ")) continue;
            const QStringList methods = line->name().mid(8).split(", ");
            if (!methods.contains(name)) continue;
            ++holding;
            QCOMPARE(yValues(line), target1);
            QCOMPARE(line->pen().style(), Qt::DashLine);
        }
        QCOMPARE(holding, 1);
        // The text's number for this method is the metric's mean |S - target|.
        const QString quoted =
            QString("%1 %2").arg(name).arg(run.metrics.meanTargetError, 0, 'f', 3);
        QVERIFY2(summary.contains(quoted), qPrintable(summary));
    }

    // Another project: the comparison of this one goes.
    QVERIFY(window_->openProject(samplePath("projects/ct-skin-bone.json")));
    QVERIFY(!panel->result());
    QVERIFY(panel->similarityChart()->chart()->series().isEmpty());
    QVERIFY(panel->summary()->text().isEmpty());
}

// Issue 12/15: the bar moved only between segments (0 % for the whole of a one-segment tween);
// now it follows the generations of every in-between and says which, with the time left.
void TimelineTest::similarityProgressMovesPerGeneration() {
    TimelineModel* timeline = window_->timeline();
    TimelinePanel* panel = window_->timelinePanel();
    while (!timeline->keyframes().empty()) timeline->removeKeyframe(0);
    timeline->addKeyframe(tfs_[0], "skin");
    timeline->addKeyframe(tfs_[1], "bone");
    timeline->setSegment(0, {timeline::TweenMethod::Similarity, 3});
    EditSettings& settings = window_->model()->editSettings();
    const EditSettings before = settings;
    // Long enough per in-between to outlast the 100 ms progress throttle: a 3 x 8 search could
    // finish the second in-between between two reports.
    settings.generations = 4;
    settings.population = 16;
    QStringList texts;
    std::vector<int> values;
    auto* bar = panel->findChild<QProgressBar*>();
    QObject::connect(panel->runner(), &TweenRunner::workProgress, bar, [&] {
        texts << bar->text();
        values.push_back(bar->value());
    });
    panel->generate();
    QVERIFY(waitUntil([&] { return !panel->runner()->running(); }, 120000));
    settings = before;
    QVERIFY2(texts.size() >= 4, qPrintable(texts.join(" | ")));  // generations of 2 in-betweens
    QVERIFY2(texts.front().contains("in-between 1/2, generation"), qPrintable(texts.front()));
    QVERIFY2(texts.join(" | ").contains("in-between 2/2"), qPrintable(texts.join(" | ")));
    QVERIFY2(texts.join(" | ").contains("s left"), qPrintable(texts.join(" | ")));
    for (std::size_t i = 1; i < values.size(); ++i) QVERIFY(values[i] >= values[i - 1]);
    QVERIFY(values.front() < 500);  // within the first of two in-betweens
    QCOMPARE(bar->text(), QString("1 / 1 segments"));
    QCOMPARE(int(timeline->frames().size()), 4);
}

void TimelineTest::cleanupTestCase() { window_.reset(); }

QTEST_MAIN(TimelineTest)
#include "timeline_test.moc"
