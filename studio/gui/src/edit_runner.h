#pragma once
// Runs one edit (tfs::runEdit) on a worker thread: per-generation progress and a preview of the
// best TF so far come back through queued signals; cancel() makes the progress callback return
// false, which the engine answers by throwing Cancelled.
#include <QImage>
#include <QObject>
#include <atomic>
#include <memory>

#include "tfs/edit/edit.h"

namespace tfs::gui {

class EditRunner : public QObject {
    Q_OBJECT
  public:
    explicit EditRunner(QObject* parent = nullptr);
    ~EditRunner() override;

    /// Starts unless one is running (returns false then).
    bool start(std::shared_ptr<const PreparedVolume> volume, EditRequest request);
    void cancel();
    [[nodiscard]] bool running() const { return running_; }
    /// Blocks (processing events) until the run ends; for shutdown and tests.
    void wait();

  signals:
    void progress(int generation, int maxGenerations, double bestEnergy, double meanEnergy);
    /// The best TF so far decoded and rendered at the edit size (about 4 per second at most).
    void preview(const QImage& image);
    void finished(std::shared_ptr<const tfs::EditResult> result);
    void cancelled();
    void failed(const QString& message);

  private:
    std::shared_ptr<std::atomic<bool>> cancel_;
    bool running_ = false;
};

}  // namespace tfs::gui
