#pragma once
// Renders off the GUI thread: one job per channel (the viewport, each source slot, ...) runs on
// Qt's thread pool; a request made while its channel is busy replaces any request still
// waiting, so dragging the camera never queues stale frames and the event loop never waits.
#include <QHash>
#include <QImage>
#include <QObject>
#include <memory>
#include <optional>

#include "tfs/core/camera.h"
#include "tfs/render/renderer.h"
#include "tfs/tf/transfer_function.h"

namespace tfs::gui {

struct RenderJob {
    std::shared_ptr<const PreparedVolume> volume;
    TransferFunction tf;
    Camera camera;
    int size = 256;  ///< square image
    Clipping clipping;
};

class AsyncRenderer : public QObject {
    Q_OBJECT
  public:
    explicit AsyncRenderer(QObject* parent = nullptr);
    ~AsyncRenderer() override;

    void request(int channel, RenderJob job);
    /// True while any channel renders or waits (tests poll it).
    [[nodiscard]] bool busy() const;
    /// Blocks until every job finished (used on shutdown and in tests).
    void waitForIdle();

  signals:
    /// `image` is at the job's size; `raw` is the engine's image (for the selection tools).
    void rendered(int channel, const QImage& image, std::shared_ptr<const tfs::Image> raw);
    void failed(int channel, const QString& message);

  private:
    void start(int channel, RenderJob job);

    QHash<int, bool> running_;
    QHash<int, RenderJob> pending_;
    int inFlight_ = 0;
};

}  // namespace tfs::gui
