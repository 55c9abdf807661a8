#pragma once
// Tweens an animation on a worker thread, one segment at a time, so progress can be shown per
// segment and Cancel takes effect between segments.
#include <QObject>
#include <atomic>
#include <memory>

#include "tfs/timeline/tween.h"

namespace tfs::gui {

class TweenRunner : public QObject {
    Q_OBJECT
  public:
    explicit TweenRunner(QObject* parent = nullptr);
    ~TweenRunner() override;

    bool start(std::shared_ptr<const PreparedVolume> volume, timeline::Animation animation,
               timeline::SequenceOptions options);
    void cancel();
    void wait();
    [[nodiscard]] bool running() const { return running_; }

  signals:
    void progress(int segmentsDone, int segments);
    void finished(std::shared_ptr<const std::vector<tfs::timeline::Frame>> frames);
    void cancelled();
    void failed(const QString& message);

  private:
    std::shared_ptr<std::atomic<bool>> cancel_;
    bool running_ = false;
};

}  // namespace tfs::gui
