#pragma once
// The studio's clipping as numbers (a tool window of the Edit tab): the crop box's bounds in mm,
// up to six planes (normal nx ny nz, distance d in mm: the kept side is n . x >= d) and the cap.
// Every change that the volume accepts (clipping.h validate) is one undo step; one it refuses
// is named under the fields and not applied.
#include <QDialog>
#include <array>

#include "tfs/render/clipping.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;

namespace tfs::gui {

class StudioModel;

class ClippingPanel : public QDialog {
    Q_OBJECT
  public:
    ClippingPanel(StudioModel* model, QWidget* parent = nullptr);

    [[nodiscard]] QCheckBox* boxToggle() const { return boxOn_; }
    /// x0, x1, y0, y1, z0, z1.
    [[nodiscard]] QDoubleSpinBox* boundBox(int i) const { return bounds_[i]; }
    [[nodiscard]] QCheckBox* planeToggle(int i) const { return planeOn_[i]; }
    /// nx, ny, nz, d of plane i.
    [[nodiscard]] QDoubleSpinBox* planeBox(int plane, int i) const { return plane_[plane][i]; }
    [[nodiscard]] QCheckBox* capToggle() const { return cap_; }
    [[nodiscard]] QLabel* problemLabel() const { return problem_; }

  private:
    /// The fields as a Clipping (planes through makePlane); throws InputError for a bad one.
    [[nodiscard]] Clipping fromFields() const;
    void showClipping();
    /// Applies the fields as one undo step when the volume accepts them.
    void apply();
    /// A toggle turned on starts from the volume: the box at its bounds, a plane through its
    /// centre across z.
    void seedBox();
    void seedPlane(int i);

    StudioModel* model_;
    QCheckBox* boxOn_;
    std::array<QDoubleSpinBox*, 6> bounds_{};
    std::array<QCheckBox*, kMaxClipPlanes> planeOn_{};
    std::array<std::array<QDoubleSpinBox*, 4>, kMaxClipPlanes> plane_{};
    QCheckBox* cap_;
    QLabel* problem_;
    bool showing_ = false;  ///< the fields are being set from the model: no apply
};

}  // namespace tfs::gui
