#pragma once
// "Run several policies on the same seed and overlay their errors": each checked policy runs
// headless on the current scenario (Simulation(scenario, run 0, policy), full duration), in
// parallel on the global thread pool (QtConcurrent), and the position error norm of each is drawn
// on one chart, with the PCRLB along one of them (the scenario's own policy if it ran, else the
// first) dashed, and a table of RMS errors. Same seed and run index: the truth and the noise are
// the same for every policy (paired comparison). A comparison in progress is cancelled (within
// one step) by a scenario change, by cancel() and by destruction.
#include "ChartView.h"
#include "run/HeadlessRun.h"
#include "model/Scenario.h"

#include <QFutureWatcher>
#include <QStringList>
#include <QTimer>
#include <QWidget>

#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTableWidget;

namespace msts::ui {

// The overlay: one line per (policy, target), coloured by policy (policyColor of its index in
// policyNames()); the reference run's PCRLB dashed.
class CompareChart : public ChartView {
    Q_OBJECT

public:
    explicit CompareChart(QWidget *parent = nullptr);

    // Draws `runs` (not owned: must stay valid until the next call) over [0, durationS].
    void setRuns(const std::vector<HeadlessRunResult> *runs, int boundRun, double durationS,
                 const QStringList &targetNames);
    void setLogScale(bool log);
    bool logScale() const { return isLogScale(); }
    // Line indices: -1 when absent.
    int errorLine(int run, int target) const;
    int boundLine(int target) const;
    int boundRun() const { return m_boundRun; }

private:
    void rebuild();

    const std::vector<HeadlessRunResult> *m_runs = nullptr;
    int m_boundRun = -1;
    double m_durationS = 1.0;
    QStringList m_targetNames;
    std::vector<std::vector<int>> m_errorLines; // [run][target]
    std::vector<int> m_boundLines;              // [target]
};

class ComparePanel : public QWidget {
    Q_OBJECT

public:
    explicit ComparePanel(QWidget *parent = nullptr);
    ~ComparePanel() override; // cancels a comparison in progress and waits for it (one step)

    // Cancels a comparison in progress and clears the results (they belonged to the old scenario).
    void setScenario(const Scenario &scenario);

    QStringList selectedPolicies() const;
    void setSelectedPolicies(const QStringList &policies);

    // Starts a comparison of the selected policies (a running one is cancelled first).
    void run();
    void cancel();
    bool isRunning() const { return m_watcher != nullptr; }

    // One per policy of the last run(), in the order of selectedPolicies() then; a policy still
    // running has steps == 0 and an empty history.
    const std::vector<HeadlessRunResult> &results() const { return m_results; }
    CompareChart *chart() const { return m_chart; }
    QTableWidget *table() const { return m_table; }

signals:
    void finished(); // every policy of a run() has finished (not emitted when cancelled)

private:
    struct Job {
        std::atomic<bool> cancel{false};
        std::atomic<std::int64_t> stepsDone{0};
    };
    void resultReady(int index);
    void allFinished();
    void updateProgress();
    void updateTable();
    void updateChart();
    void setRunningUi(bool running);

    Scenario m_scenario;
    bool m_hasScenario = false;
    QList<QCheckBox *> m_policyBoxes;
    QCheckBox *m_logBox = nullptr;
    QPushButton *m_runButton = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_status = nullptr;
    CompareChart *m_chart = nullptr;
    QTableWidget *m_table = nullptr;
    QTimer m_progressTimer;

    std::shared_ptr<Job> m_job;
    QFutureWatcher<HeadlessRunResult> *m_watcher = nullptr; // the comparison in progress
    std::vector<HeadlessRunResult> m_results;
    std::vector<char> m_done;
};

} // namespace msts::ui
