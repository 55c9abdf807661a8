#pragma once
// Background work (renders, edits, tweens, exports) runs niced below the GUI thread, so that on
// a busy machine the event loop still gets the CPU in time to answer the user.

namespace tfs::gui {

/// Lowers the calling thread's scheduling priority (Linux: nice +10; the engine's worker threads
/// that this thread starts inherit it). Idempotent; does nothing where unsupported.
void lowerThreadPriority();

}  // namespace tfs::gui
