#pragma once
// The clipping's handles over the target view (a toggle under it): the crop box's edges with a
// handle at each face's centre, and each plane's handle at its point nearest the volume centre.
// Dragging a face handle moves that face along its axis, a plane's handle the plane along its
// normal, by the drag's screen motion along the axis's screen direction converted to mm; the
// view renders at reduced resolution meanwhile and the release is one undo step. A press off
// the handles goes on to the view (it still orbits); with the toggle off the layer is hidden.
#include <optional>

#include "clip_geometry.h"
#include "viewport_overlay.h"

namespace tfs::gui {

class ClipHandles : public ViewportOverlay {
    Q_OBJECT
  public:
    ClipHandles(ViewportWidget* viewport, StudioModel* model);
    /// The check box that shows the handles (object name "clip-handles").
    [[nodiscard]] QCheckBox* makeToggle(QWidget* parent);
    /// Handle i of clipHandles(the model's clipping) in the viewport's coordinates (tests drag
    /// it); nothing when it is not drawn.
    [[nodiscard]] std::optional<QPointF> handlePoint(int i) const;
    /// Widget pixels the drag travels per mm along handle i's axis (0 when the axis points
    /// along the view: that handle does not move).
    [[nodiscard]] QPointF pixelsPerMm(int i) const;

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

  private:
    [[nodiscard]] std::optional<QPointF> toWidget(const Point3& p) const;
    [[nodiscard]] QPointF perMm(const ClipHandle& h) const;
    /// Shows the clipping of the drag so far (reduced resolution); a position the volume would
    /// refuse (the box off the volume) leaves the last one.
    void dragTo(const QPointF& at);

    bool dragging_ = false;
    ClipHandle handle_;
    QPointF pressAt_;
    Clipping start_;
};

}  // namespace tfs::gui
