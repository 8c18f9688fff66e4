#pragma once
// A Monte Carlo study (core/sim/MonteCarlo.h: N paired runs per policy) run for the compare panel
// without blocking the window.
//
// Threads: start() copies the scenario and returns at once. One task of QtConcurrent's pool calls
// runMonteCarlo(), which spreads the runs over its own worker threads, and then
// summarizeMonteCarlo(); it shares with the GUI thread only the job's atomics (the cancel flag the
// workers read between steps, and the runs done and in total, which the core's progress callback
// stores on that task's thread and a GUI-thread timer reads). finished() comes on the GUI thread;
// the study is then takeStudy(). cancel() and the destructor set the flag and wait: the workers stop
// within one step, and no finished() follows.
#include "model/Scenario.h"
#include "sim/MonteCarlo.h"

#include <QFutureWatcher>
#include <QObject>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace msts::ui {

// A finished study: what runMonteCarlo() gave and its summary (when the outcome is ok).
struct StudyResult {
    Scenario scenario; // as run
    MonteCarloOutcome outcome;
    MonteCarloSummary summary;
};

class StudyRunner : public QObject {
    Q_OBJECT

public:
    explicit StudyRunner(QObject *parent = nullptr);
    ~StudyRunner() override; // cancels a study in progress and waits (one step)

    // Starts `runs` paired runs of each of `policies` (registered names, no repeats) on every
    // core. A study in progress is cancelled first.
    void start(const Scenario &scenario, const std::vector<std::string> &policies, std::int64_t runs);
    // Stops the study in progress within one step and waits for it; no finished() follows.
    void cancel();
    bool isRunning() const { return m_watcher != nullptr; }

    // The progress of the study in progress (of the last one once it has finished).
    std::int64_t runsDone() const;
    std::int64_t runsTotal() const;

    // The study finished last (moved out); its outcome says whether it succeeded (ok) or why not.
    StudyResult takeStudy() { return std::move(m_study); }

signals:
    void finished();

private:
    struct Job {
        std::atomic<bool> cancel{false};
        std::atomic<std::int64_t> runsDone{0};
        std::atomic<std::int64_t> runsTotal{0};
    };
    void onFinished();

    std::shared_ptr<Job> m_job;
    QFutureWatcher<StudyResult> *m_watcher = nullptr; // the study in progress
    StudyResult m_study;
};

} // namespace msts::ui
