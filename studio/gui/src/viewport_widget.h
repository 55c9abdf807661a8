#pragma once
// Shows a rendered image (QPainter; no OpenGL) and turns mouse input into camera moves: drag to
// orbit, wheel to zoom. While the user drags, `interactive` is true so the owner renders at a
// reduced resolution; the release asks for the full one.
#include <QImage>
#include <QPoint>
#include <QWidget>

#include "tfs/core/camera.h"

namespace tfs::gui {

class ViewportWidget : public QWidget {
    Q_OBJECT
  public:
    explicit ViewportWidget(QWidget* parent = nullptr);

    void setImage(const QImage& image);
    [[nodiscard]] const QImage& image() const { return image_; }
    void setCamera(const Camera& camera) { camera_ = camera; }
    [[nodiscard]] const Camera& camera() const { return camera_; }
    void setPlaceholder(const QString& text);
    /// Image rectangle inside the widget (aspect kept, centred).
    [[nodiscard]] QRect imageRect() const;
    QSize sizeHint() const override { return {420, 420}; }

  signals:
    void cameraEdited(const tfs::Camera& camera, bool interactive);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

  private:
    QImage image_;
    QString placeholder_;
    Camera camera_;
    QPoint last_;
    bool dragging_ = false;
};

}  // namespace tfs::gui
