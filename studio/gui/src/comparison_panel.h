#pragma once
// The comparison view: the timeline's keyframes tweened by linear TF interpolation, by optimal
// transport and by similarity side by side, with their smoothness curves in Qt Charts: the
// frame-to-frame change in CIELAB, and each frame's similarity S to its segment's first
// keyframe beside the S that frame aimed at (similarity tweens aim at targets mapped onto the
// reachable range; the others at the plain ramp), the distance the summary averages.
#include <QWidget>
#include <array>
#include <memory>

#include "tfs/timeline/sequence_metrics.h"

class QChartView;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;

namespace tfs::gui {

class StudioModel;
class TimelineModel;
class ViewportWidget;

/// The methods compared, in column order.
inline constexpr std::array<timeline::TweenMethod, 3> kComparedMethods{
    timeline::TweenMethod::Linear, timeline::TweenMethod::OptimalTransport,
    timeline::TweenMethod::Similarity};

struct ComparisonRun {
    timeline::TweenMethod method = timeline::TweenMethod::Linear;
    timeline::Sequence sequence;
    timeline::SequenceMetrics metrics;
};

struct ComparisonResult {
    std::vector<ComparisonRun> runs;  ///< one per kComparedMethods entry, in that order
};

class ComparisonPanel : public QWidget {
    Q_OBJECT
  public:
    ComparisonPanel(StudioModel* studio, TimelineModel* timeline, QWidget* parent = nullptr);
    ~ComparisonPanel() override;

    /// Tweens every way on a worker thread; false when it cannot start.
    bool compare();
    [[nodiscard]] bool running() const { return running_; }
    [[nodiscard]] const ComparisonResult* result() const { return result_.get(); }
    [[nodiscard]] QSlider* scrubber() const { return scrub_; }
    [[nodiscard]] const std::vector<ViewportWidget*>& views() const { return views_; }
    [[nodiscard]] QChartView* changeChart() const { return changeChart_; }
    /// S per method and the targets its frames aimed at (series named "<method> S" and
    /// "target: <methods>").
    [[nodiscard]] QChartView* similarityChart() const { return rampChart_; }
    [[nodiscard]] QLabel* summary() const { return summary_; }
    /// Forgets the result (another project was opened); a comparison still running is dropped.
    void clear();

  private:
    void showResult();
    void showFrame(int index);

    StudioModel* studio_;
    TimelineModel* timeline_;
    QPushButton* run_;
    QProgressBar* busy_;
    QLabel* summary_;
    std::vector<ViewportWidget*> views_;  ///< one per kComparedMethods entry
    QSlider* scrub_;
    QChartView* changeChart_;
    QChartView* rampChart_;
    std::shared_ptr<const ComparisonResult> result_;
    bool running_ = false;
    quint64 generation_ = 0;  ///< bumped by clear(): a run started before it is stale
};

}  // namespace tfs::gui
