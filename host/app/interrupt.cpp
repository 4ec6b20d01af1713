#include "app/interrupt.h"

#include <csignal>

namespace hollow {
namespace {

volatile std::sig_atomic_t received = 0;

extern "C" void onSignal(int signal) {
    received = signal;
    // A second signal ends the process at once, the default way.
    std::signal(signal, SIG_DFL);
}

}  // namespace

void installInterruptHandlers() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

int interruptSignal() { return received; }

}  // namespace hollow
