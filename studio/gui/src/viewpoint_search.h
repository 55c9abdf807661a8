#pragma once
// "Best viewpoint": the viewpoint-entropy search of the selection module on a worker thread,
// for the selected features when there are any, else for the whole target TF.
#include <QObject>
#include <functional>
#include <memory>
#include <vector>

#include "tfs/selection/viewpoint.h"

namespace tfs::gui {

/// Calls onDone (or onError with the one-line message) on `context`'s thread when the search
/// ends; nothing is called once `context` is gone. What `clipping` cuts away is not looked at.
void findBestViewAsync(QObject* context, std::shared_ptr<const PreparedVolume> volume,
                       TransferFunction tf, std::vector<SelectedFeature> features, double zoom,
                       Clipping clipping, std::function<void(const ViewScore&)> onDone,
                       std::function<void(const QString&)> onError);

}  // namespace tfs::gui
