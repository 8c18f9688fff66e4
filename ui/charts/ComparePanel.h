#pragma once
// "Which policy tracks best, and is its filter consistent?": a Monte Carlo study of the checked
// policies on the current scenario, N paired runs each (core/sim/MonteCarlo.h: run r of every
// policy sees the same truth and the same noise), as `msts montecarlo` runs it. The study runs on
// worker threads (StudyRunner) with a progress bar and a Cancel button; then the position RMSE per
// step is drawn with the PCRLB along one policy (RmseComparisonChart) in a tab beside the summary
// table (StudyTable). The chart exports as PNG or SVG, the study as `msts montecarlo` writes it
// (summary.csv, per_step.csv, run.json). A study in progress is cancelled (within one step) by
// Cancel, a scenario change and destruction, and leaves nothing behind.
#include "model/Scenario.h"
#include "run/StudyRunner.h"

#include <QStringList>
#include <QTimer>
#include <QWidget>

#include <optional>

class QCheckBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QTabWidget;

namespace msts::ui {

class NeesComparisonChart;
class RmseComparisonChart;
class StudyTable;
namespace panels {
class IntegerSpinBox;
}

class ComparePanel : public QWidget {
    Q_OBJECT

public:
    static constexpr int kDefaultRuns = 20;
    static constexpr int kMaxRuns = 1000; // `msts montecarlo` is the tool for larger studies

    explicit ComparePanel(QWidget *parent = nullptr);
    ~ComparePanel() override; // cancels a study in progress and waits for it (one step)

    // Cancels a study in progress and clears the results (they belonged to the old scenario).
    void setScenario(const Scenario &scenario);

    QStringList selectedPolicies() const;
    void setSelectedPolicies(const QStringList &policies);
    int runs() const;
    void setRuns(int runs);

    // Starts a study of the selected policies (a running one is cancelled first).
    void run();
    // Stops the study in progress within one step; nothing is shown of it.
    void cancel();
    bool isRunning() const;

    // The study shown, if any: it succeeded and belongs to the current scenario.
    const StudyResult *study() const { return m_study ? &*m_study : nullptr; }

    // The exports the Export menu offers, after its dialog (tests call them directly). False with
    // the reason in `error` when there is no study or the file or folder cannot be written.
    // The chart on show (the RMSE, or the NEES tab's) as PNG, or SVG when the path ends in .svg.
    bool exportChart(const QString &path, QString *error);
    // The study as `msts montecarlo --out folder` writes it; an unrelated folder is never replaced.
    bool exportData(const QString &folder, QString *error);

    RmseComparisonChart *chart() const { return m_chart; }
    NeesComparisonChart *neesChart() const { return m_neesChart; }
    QTabWidget *views() const { return m_views; }
    StudyTable *table() const { return m_table; }
    QProgressBar *progressBar() const { return m_progress; }
    panels::IntegerSpinBox *runsField() const { return m_runsField; }
    QString statusText() const;

signals:
    void finished(); // a study has finished and is shown (not emitted when cancelled or failed)

private:
    void showStatus(const QString &text);
    void onStudyFinished();
    void updateProgress();
    void setRunningUi(bool running);
    void clearStudy();
    void exportChartDialog();
    void exportDataDialog();

    Scenario m_scenario;
    bool m_hasScenario = false;
    QList<QCheckBox *> m_policyBoxes;
    panels::IntegerSpinBox *m_runsField = nullptr;
    QCheckBox *m_logBox = nullptr;
    QPushButton *m_runButton = nullptr;
    QPushButton *m_exportButton = nullptr;
    QPushButton *m_cancelButton = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_status = nullptr;
    QTabWidget *m_views = nullptr; // the table and the chart
    RmseComparisonChart *m_chart = nullptr;
    NeesComparisonChart *m_neesChart = nullptr;
    StudyTable *m_table = nullptr;
    QTimer m_progressTimer;

    StudyRunner m_runner;
    std::optional<StudyResult> m_study;
};

} // namespace msts::ui
