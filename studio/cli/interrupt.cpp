#include "interrupt.h"

#include <csignal>

namespace tfs::cli {
namespace {

volatile std::sig_atomic_t signalled = 0;

extern "C" void onSignal(int signal) {
    if (signalled) {
        // Asked twice: the user wants out now.
        std::signal(signal, SIG_DFL);
        std::raise(signal);
        return;
    }
    signalled = 1;
}

}  // namespace

void installInterruptHandlers() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

bool interrupted() { return signalled != 0; }

}  // namespace tfs::cli
