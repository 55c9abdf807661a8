#pragma once
// Waiting on the GUI thread for background work to end (shutdown, tests) without blocking the
// event loop that delivers the work's results.
#include <functional>

namespace tfs::gui {

/// Processes events until busy() is false, sleeping 2 ms between rounds so the wait does not
/// spin a core the workers need.
void processEventsWhile(const std::function<bool()>& busy);

}  // namespace tfs::gui
