#pragma once
// Keeps every picture of the document up to date: the target viewport (reduced resolution while
// the camera is dragged), the source images at the edit size and the history thumbnails. All
// rendering goes through AsyncRenderer, so none of it runs on the GUI thread.
#include <QImage>
#include <QObject>
#include <QSet>

#include "async_renderer.h"

namespace tfs::gui {

/// The largest image rendered while the camera is dragged: the direct path renders 256 px in
/// 19 ms on two free cores (docs/benchmarks.md), 512 px in 68, so a drag stays above 10 frames
/// a second at 256 under load too.
inline constexpr int kMaxDragRender = 256;

class StudioModel;

class RenderController : public QObject {
    Q_OBJECT
  public:
    RenderController(StudioModel* model, QObject* parent = nullptr);

    /// Moves the common camera; interactive = the user is still dragging. Not undoable.
    void setCamera(const Camera& camera, bool interactive);
    /// A finished camera move as one undo step (renders `after` at full resolution).
    void moveCamera(const Camera& before, const Camera& after, const QString& text,
                    bool zoomStep = false);
    [[nodiscard]] AsyncRenderer* renderer() { return &renderer_; }
    [[nodiscard]] const QImage& viewportImage() const { return viewport_; }
    /// Size of the full-resolution viewport image and of the one shown while dragging;
    /// `rerender`: render the view again at the new size when it changed.
    void setViewportSizes(int full, int interactive, bool rerender = false);
    [[nodiscard]] int lastViewportSize() const { return lastViewportSize_; }
    [[nodiscard]] int fullViewportSize() const { return fullSize_; }
    [[nodiscard]] int interactiveViewportSize() const { return interactiveSize_; }

  signals:
    void viewportRendered(const QImage& image);

  private:
    enum Channel { Viewport = 0, SourceBase = 100, HistoryBase = 10000 };
    void renderViewport(int size);
    void renderSource(int index);
    void renderAllSources();
    void renderMissingThumbnails();
    void onRendered(int channel, const QImage& image, std::shared_ptr<const Image> raw);

    StudioModel* model_;
    AsyncRenderer renderer_;
    QImage viewport_;
    int fullSize_ = 384, interactiveSize_ = kMaxDragRender, lastViewportSize_ = 0;
    int thumbnailSize_ = 72;
    QSet<int> thumbnailsAsked_;  ///< history items whose thumbnail is on its way
};

}  // namespace tfs::gui
