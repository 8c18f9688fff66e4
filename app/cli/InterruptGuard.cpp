#include "InterruptGuard.h"

namespace msts::cli {
namespace {

std::atomic<bool> g_interrupted{false};
volatile std::sig_atomic_t g_signal = 0;

void onInterrupt(int signal)
{
    if (g_interrupted.load()) { // a second Ctrl-C: stop at once
        std::signal(signal, SIG_DFL);
        std::raise(signal);
        return;
    }
    g_signal = signal;
    g_interrupted.store(true);
}

} // namespace

InterruptGuard::InterruptGuard()
{
    g_interrupted = false;
    g_signal = 0;
    struct sigaction action = {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &m_previousInt);
    sigaction(SIGTERM, &action, &m_previousTerm);
}

InterruptGuard::~InterruptGuard()
{
    sigaction(SIGINT, &m_previousInt, nullptr);
    sigaction(SIGTERM, &m_previousTerm, nullptr);
}

const std::atomic<bool> *InterruptGuard::flag() { return &g_interrupted; }

bool InterruptGuard::interrupted() { return g_interrupted.load(); }

int InterruptGuard::exitCode() { return 128 + (g_signal != 0 ? static_cast<int>(g_signal) : SIGINT); }

} // namespace msts::cli
