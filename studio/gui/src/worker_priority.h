#pragma once
// Background work (renders, edits, tweens, exports) runs niced below the GUI thread, so that on
// a busy machine the event loop still gets the CPU in time to answer the user, and on a pool of
// its own, so that it never holds the threads Qt's painting waits for.

class QThreadPool;

namespace tfs::gui {

/// The pool every background job of the studio runs on (as many threads as cores). Not Qt's
/// global pool: the GUI thread's raster painting and image conversions hand parts of their work
/// to that one and wait for them, so an edit holding one of its threads and a render the other
/// stalled the event loop for as long as the render took (300-900 ms in the screenshot tour
/// while a search's preview rendered), and its threads, once niced by a job, stayed niced.
/// Owned by the application object (its end waits for the jobs).
QThreadPool* backgroundPool();

/// Lowers the calling thread's scheduling priority (Linux: nice +10; the engine's worker threads
/// that this thread starts inherit it). Idempotent; does nothing where unsupported.
void lowerThreadPriority();

}  // namespace tfs::gui
