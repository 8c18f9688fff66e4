#pragma once
// "Export run data" as a job on a worker thread: the run is re-run headless from step 0 to the
// step the view has reached and written as a run folder (core/output/RunToFolder), which takes
// seconds for a long run and must not freeze the window. The run is deterministic given the
// scenario and its seed, so this reproduces exactly the records the live run produced, with
// nothing kept in memory.
//
// Threads: start() copies the scenario and returns at once; the worker (QtConcurrent's pool) owns
// its Simulation and writer, and shares with the GUI thread only two atomics: the cancel flag it
// reads before every step, and the last step written, which a GUI-thread timer turns into
// progressed(). finished() comes on the GUI thread, after the folder is published (or, on failure
// or cancel, after everything is removed). The destructor cancels and waits (within one step).
#include "model/Scenario.h"

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QTimer>

#include <atomic>

namespace msts::ui {

class RunDataExport : public QObject {
    Q_OBJECT

public:
    static constexpr int kProgressIntervalMs = 100;

    explicit RunDataExport(QObject *parent = nullptr);
    ~RunDataExport() override;

    // Writes steps 0..lastStep of `scenario` (all K steps when lastStep < 0) into `folder`. False,
    // and nothing started, while another export is running.
    bool start(const Scenario &scenario, int lastStep, const QString &folder);
    // Stops before the next step; finished(false, ..., "cancelled") follows, the folder untouched.
    void cancel();
    bool isRunning() const { return m_running; }

    int stepsWritten() const { return m_stepsWritten.load(std::memory_order_relaxed); }
    int lastStep() const { return m_lastStep; } // of the export running or last run

signals:
    void progressed(int stepsWritten, int lastStep);
    // `error` names the file or folder when !ok; "cancelled" after cancel().
    void finished(bool ok, const QString &folder, const QString &error);

private:
    struct Outcome {
        bool ok = false;
        QString error;
    };
    void onFinished();

    QFutureWatcher<Outcome> m_watcher;
    QTimer m_progressTimer;
    std::atomic<bool> m_cancel{false};
    std::atomic<int> m_stepsWritten{0};
    QString m_folder;
    int m_lastStep = 0;
    bool m_running = false;
};

} // namespace msts::ui
