#pragma once
// The orientation letters and scale bar over the target view (a toggle under it): the same
// letters and bar length as `render --orientation-marker --scale-bar` (tfs/render/annotations.h),
// drawn at the screen's resolution on a transparent layer over the viewport. Only on screen:
// exports take the CLI's flags.
#include "viewport_overlay.h"

namespace tfs::gui {

class ViewAnnotations : public ViewportOverlay {
    Q_OBJECT
  public:
    /// Lies over `viewport` (following its size), off until the toggle turns it on.
    ViewAnnotations(ViewportWidget* viewport, StudioModel* model);
    /// The check box that turns the layer on and off (object name "view-annotations").
    [[nodiscard]] QCheckBox* makeToggle(QWidget* parent);

  protected:
    void paintEvent(QPaintEvent* event) override;
};

}  // namespace tfs::gui
