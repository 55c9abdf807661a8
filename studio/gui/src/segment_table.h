#pragma once
// The segments of the timeline, one row per pair of keyframes: the tween method, the frame
// count N and the easing. Edits come out as segmentEdited; setSegments shows the model's values
// (in place while the rows stay, so the widget being edited is never deleted under the user).
#include <QTableWidget>
#include <vector>

#include "tfs/timeline/project.h"

namespace tfs::gui {

class SegmentTable : public QTableWidget {
    Q_OBJECT
  public:
    enum Column { SegmentColumn, MethodColumn, FramesColumn, EasingColumn };
    explicit SegmentTable(QWidget* parent = nullptr);

    void setSegments(const std::vector<timeline::Segment>& segments);
    /// The segment row `row` shows.
    [[nodiscard]] timeline::Segment segment(int row) const;

  signals:
    void segmentEdited(int index, const tfs::timeline::Segment& segment);

  private:
    void addRow(int row);
};

}  // namespace tfs::gui
