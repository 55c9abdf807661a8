#pragma once
// Names for history items and undo steps that say what changed: an edit's operations with their
// sources and votes and the search's time, a curve edit's moved, added or removed point.
#include <QString>
#include <vector>

#include "studio_model.h"
#include "tfs/tf/transfer_function.h"

namespace tfs::gui {

/// "fuse ct-skin 0.60 + ct-bone 1.00 (4.9 s)"; operations joined by "; ". `slotOf[op][k]` is the
/// source slot of operation op's k-th source (StudioModel::buildRequest).
QString describeEdit(const std::vector<SourceSlot>& sources,
                     const std::vector<std::vector<int>>& slotOf, const std::vector<EditOp>& ops,
                     double seconds);

/// "point 3 to 240 HU, 0.42", "+ point at 240 HU", "- point at 240 HU", "colour at 240 HU",
/// "colour stop 2 to 300 HU" or "3 points"; `unit` as the editor's value axis.
QString describeCurveChange(const TransferFunction1D& before, const TransferFunction1D& after,
                            const QString& unit);

/// "widget 2 moved", "+ widget", "- widget" or "widgets".
QString describeWidgetChange(const TransferFunction2D& before, const TransferFunction2D& after);

}  // namespace tfs::gui
