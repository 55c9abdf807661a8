#pragma once
// Ctrl+C and SIGTERM as a cancel request: the first signal asks the running work to stop at its
// next check (a generation, a frame), so temporary files are removed on the way out and the
// process exits with 130; a second signal ends it at once.
namespace tfs::cli {

/// Installs the SIGINT and SIGTERM handlers (once per process).
void installInterruptHandlers();
/// True once a SIGINT or SIGTERM has arrived.
bool interrupted();

}  // namespace tfs::cli
