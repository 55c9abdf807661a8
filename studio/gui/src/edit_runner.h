#pragma once
// Runs one edit (tfs::runEdit) on a worker thread: per-generation progress and the best TF so
// far come back through queued signals; cancel() makes the progress callback return false, which
// the engine answers by throwing Cancelled.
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
    /// The best TF so far, as the engine decodes it (at most every 250 ms): the workspace has it
    /// rendered at the size it is shown at, which the search's own edit-size images are not.
    void bestTf(const tfs::TransferFunction& tf);
    void finished(std::shared_ptr<const tfs::EditResult> result);
    void cancelled();
    void failed(const QString& message);

  private:
    std::shared_ptr<std::atomic<bool>> cancel_;
    bool running_ = false;
};

}  // namespace tfs::gui
