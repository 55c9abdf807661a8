#pragma once
// Shows a rendered image (QPainter; no OpenGL) and turns mouse input into camera moves with the
// 3D Slicer/ParaView conventions: left drag orbits (a turntable about the patient's superior
// axis, or a trackball when chosen), right drag or the wheel zooms, middle or Shift+left drag
// pans. While the user drags,
// cameraEdited() has `interactive` true so the owner renders at a reduced resolution; the
// release sends cameraMoved() once with the camera of before, so a drag is one undo step.
#include <QImage>
#include <QPoint>
#include <QWidget>
#include <array>

#include "tfs/core/camera.h"

namespace tfs::gui {

enum class OrbitMode { Turntable, Trackball };

/// The orbit mode the user chose (QSettings "view/orbit"); turntable unless set.
OrbitMode orbitMode();
void setOrbitMode(OrbitMode mode);

class ViewportWidget : public QWidget {
    Q_OBJECT
  public:
    explicit ViewportWidget(QWidget* parent = nullptr);

    void setImage(const QImage& image);
    [[nodiscard]] const QImage& image() const { return image_; }
    void setCamera(const Camera& camera) { camera_ = camera; }
    [[nodiscard]] const Camera& camera() const { return camera_; }
    /// The axis the turntable keeps upright, in the renderer's frame (the volume's superior).
    void setUpAxis(const std::array<double, 3>& up) { up_ = up; }
    void setPlaceholder(const QString& text);
    /// Image rectangle inside the widget (aspect kept, centred).
    [[nodiscard]] QRect imageRect() const;
    QSize sizeHint() const override { return {420, 420}; }

  signals:
    void cameraEdited(const tfs::Camera& camera, bool interactive);
    /// A finished drag or wheel turn; `zoomOnly` steps may merge into one undo step.
    void cameraMoved(const tfs::Camera& before, const tfs::Camera& after, bool zoomOnly);
    /// The side of the square the image is shown in changed (device pixels).
    void shownSizeChanged(int side);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void showEvent(QShowEvent* event) override;

  private:
    QImage image_;
    QString placeholder_;
    Camera camera_, dragStart_;
    std::array<double, 3> up_{0, 0, 1};
    QPoint last_;
    Qt::MouseButton dragButton_ = Qt::NoButton;
    bool panning_ = false;
    OrbitMode mode_ = OrbitMode::Turntable;
};

class RenderController;
class StudioModel;

/// Makes `viewport`'s finished moves undo steps, keeps its turntable axis on the open volume's
/// superior direction, and renders the view at the size it is shown at (capped at
/// kMaxViewportRender; while dragging at that size up to kMaxDragRender).
void connectCameraMoves(ViewportWidget* viewport, StudioModel* model, RenderController* renders);

inline constexpr int kMaxViewportRender = 1024;

}  // namespace tfs::gui
