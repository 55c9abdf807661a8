#pragma once
// The comparison view: the timeline's keyframes tweened by linear TF interpolation and by
// similarity side by side, with their smoothness curves (frame-to-frame change in CIELAB and
// the similarity to the first keyframe against its ideal ramp) in Qt Charts.
#include <QWidget>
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

struct ComparisonResult {
    timeline::Sequence linear, similarity;
    timeline::SequenceMetrics linearMetrics, similarityMetrics;
};

class ComparisonPanel : public QWidget {
    Q_OBJECT
  public:
    ComparisonPanel(StudioModel* studio, TimelineModel* timeline, QWidget* parent = nullptr);
    ~ComparisonPanel() override;

    /// Tweens both ways on a worker thread; false when it cannot start.
    bool compare();
    [[nodiscard]] bool running() const { return running_; }
    [[nodiscard]] const ComparisonResult* result() const { return result_.get(); }
    [[nodiscard]] QSlider* scrubber() const { return scrub_; }

  private:
    void showResult();
    void showFrame(int index);

    StudioModel* studio_;
    TimelineModel* timeline_;
    QPushButton* run_;
    QProgressBar* busy_;
    QLabel* summary_;
    ViewportWidget* linearView_;
    ViewportWidget* similarityView_;
    QSlider* scrub_;
    QChartView* changeChart_;
    QChartView* rampChart_;
    std::shared_ptr<const ComparisonResult> result_;
    bool running_ = false;
};

}  // namespace tfs::gui
