#pragma once
// Keeps every picture of the document up to date: the target viewport (reduced resolution while
// the camera is dragged), the source images at the edit size and at their shown size, the
// search's preview and the history thumbnails. All rendering goes through AsyncRenderer, so none
// of it runs on the GUI thread.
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
    /// The side the source images are shown at: each source is rendered at it too, for the eye
    /// (SourceSlot::display), when it is larger than the edit size. `rerender`: render the
    /// display copies again when it changed.
    void setSourceDisplaySize(int side, bool rerender = false);
    [[nodiscard]] int sourceDisplaySize() const { return displaySize_; }
    /// Renders `tf` from `camera` at the viewport's full size: a search's best TF so far.
    void renderPreview(const TransferFunction& tf, const Camera& camera);

  signals:
    void viewportRendered(const QImage& image);
    void previewRendered(const QImage& image);

  private:
    enum Channel {
        Viewport = 0,
        Preview = 1,
        SourceBase = 100,
        SourceDisplayBase = 5000,
        HistoryBase = 10000
    };
    void renderViewport(int size);
    /// `display`: the display copy too (else only the edit-size image).
    void renderSource(int index, bool display = true);
    void renderSourceDisplay(int index);
    void renderAllSources();
    void renderMissingThumbnails();
    void onRendered(int channel, const QImage& image, std::shared_ptr<const Image> raw);

    StudioModel* model_;
    AsyncRenderer renderer_;
    QImage viewport_;
    int fullSize_ = 384, interactiveSize_ = kMaxDragRender, lastViewportSize_ = 0;
    int thumbnailSize_ = 72;
    int displaySize_ = 0;        ///< of the source images as shown (0: not shown yet)
    QSet<int> thumbnailsAsked_;  ///< history items whose thumbnail is on its way
};

}  // namespace tfs::gui
