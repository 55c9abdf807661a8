#pragma once
// What the studio calls each tween method (the segment table and the comparison view).
#include <QString>

#include "tfs/timeline/project.h"

namespace tfs::gui {

/// "Linear", "Optimal transport" or "Similarity", translatable.
QString methodName(timeline::TweenMethod method);
/// A column title: "Linear TF interpolation", "Optimal transport" or "Similarity tweening" (the
/// comparison video's titles, docs/export.md).
QString methodTitle(timeline::TweenMethod method);

}  // namespace tfs::gui
