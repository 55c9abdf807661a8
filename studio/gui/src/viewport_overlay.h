#pragma once
// A transparent layer over the target view that follows the viewport's size and is shown by a
// check box under it: the orientation letters (ViewAnnotations) and the clip handles
// (ClipHandles) are two.
#include <QWidget>

class QCheckBox;

namespace tfs::gui {

class StudioModel;
class ViewportWidget;

class ViewportOverlay : public QWidget {
    Q_OBJECT
  public:
    /// Lies over `viewport` (following its size), hidden until its toggle turns it on.
    ViewportOverlay(ViewportWidget* viewport, StudioModel* model);

  protected:
    /// A check box named `objectName` that shows and hides the layer.
    [[nodiscard]] QCheckBox* makeToggle(QWidget* parent, const QString& text,
                                        const QString& objectName, const QString& toolTip);
    bool eventFilter(QObject* watched, QEvent* event) override;

    ViewportWidget* viewport_;
    StudioModel* model_;
};

}  // namespace tfs::gui
