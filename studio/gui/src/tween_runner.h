#pragma once
// Tweens an animation on a worker thread. Progress comes per generation of every similarity
// in-between (the library's TweenOptions::onProgress), and Cancel takes effect between them.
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
    /// All `segments` are tweened (just before finished).
    void segmentsDone(int segments);
    /// Where the run is: in-between, generation, share done and the time left.
    void workProgress(const tfs::timeline::TweenProgress& progress);
    void finished(std::shared_ptr<const std::vector<tfs::timeline::Frame>> frames);
    void cancelled();
    void failed(const QString& message);

  private:
    std::shared_ptr<std::atomic<bool>> cancel_;
    bool running_ = false;
};

}  // namespace tfs::gui
