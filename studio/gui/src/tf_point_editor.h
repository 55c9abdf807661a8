#pragma once
// Numbers for the 1D curve editor: the selected point's value and opacity typed in (one undo
// step each), and the window of values shown (from/to, with its width and level) with a button
// back to the data's range.
#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace tfs::gui {

class TfCurveEditor;

class TfPointEditor : public QWidget {
    Q_OBJECT
  public:
    TfPointEditor(TfCurveEditor* editor, QWidget* parent = nullptr);

    [[nodiscard]] QDoubleSpinBox* valueBox() const { return value_; }
    [[nodiscard]] QDoubleSpinBox* opacityBox() const { return opacity_; }
    [[nodiscard]] QDoubleSpinBox* windowLowBox() const { return low_; }
    [[nodiscard]] QDoubleSpinBox* windowHighBox() const { return high_; }
    [[nodiscard]] QLabel* windowLabel() const { return level_; }

  private:
    void syncPoint();
    void syncWindow();
    void applyPoint();

    TfCurveEditor* editor_;
    QDoubleSpinBox* value_;
    QDoubleSpinBox* opacity_;
    QDoubleSpinBox* low_;
    QDoubleSpinBox* high_;
    QLabel* level_;
    QPushButton* fit_;
};

}  // namespace tfs::gui
