#pragma once
// Ctrl-C (SIGINT) and SIGTERM (what Slurm sends to a cancelled or preempted job) for the long
// commands: the first signal sets a flag the computation checks between steps, so the command
// can stop within a second and leave nothing behind; a second one stops the process at once.
#include <atomic>
#include <csignal>

namespace msts::cli {

// Installs the handlers for its lifetime (one at a time).
class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard &) = delete;
    InterruptGuard &operator=(const InterruptGuard &) = delete;

    // Set by the first SIGINT or SIGTERM; for MonteCarloOptions::cancel and the like.
    static const std::atomic<bool> *flag();
    static bool interrupted();
    // 128 + the signal, as a shell reports a process killed by it.
    static int exitCode();

private:
    struct sigaction m_previousInt = {};
    struct sigaction m_previousTerm = {};
};

} // namespace msts::cli
