#pragma once
// The votes of an LOD merge, inline under the keyframe strip: one row per selected keyframe
// with a spin box (0..1). A vote is remembered per keyframe while the keyframes stay the same.
#include <QTableWidget>
#include <map>
#include <vector>

class QDoubleSpinBox;

namespace tfs::gui {

class VoteTable : public QTableWidget {
    Q_OBJECT
  public:
    explicit VoteTable(QWidget* parent = nullptr);

    /// Shows a row for each of `keyframes` (sorted indices) labelled by `labels`.
    void setRows(const std::vector<int>& keyframes, const QStringList& labels);
    /// Forgets every vote (the keyframes changed): all back to 1.
    void reset();
    [[nodiscard]] double vote(int keyframe) const;
    [[nodiscard]] QDoubleSpinBox* spinBox(int row) const;

  private:
    std::map<int, double> votes_;
};

}  // namespace tfs::gui
