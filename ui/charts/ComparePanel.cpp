#include "ComparePanel.h"

#include "Palette.h"
#include "policy/PolicyRegistry.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>

namespace msts::ui {

// --- CompareChart ------------------------------------------------------------------------------

CompareChart::CompareChart(QWidget *parent)
    : ChartView(parent)
{
    setTitles(tr("Position error by policy (same seed)"), tr("position error (m)"));
}

void CompareChart::setRuns(const std::vector<HeadlessRunResult> *runs, int boundRun, double durationS,
                           const QStringList &targetNames)
{
    m_runs = runs;
    m_boundRun = boundRun;
    m_durationS = durationS;
    m_targetNames = targetNames;
    rebuild();
}

void CompareChart::setLogScale(bool log)
{
    if (log == isLogScale())
        return;
    setValueAxisLog(log);
    rebuild();
}

int CompareChart::errorLine(int run, int target) const
{
    if (run < 0 || run >= static_cast<int>(m_errorLines.size()))
        return -1;
    const auto &lines = m_errorLines[run];
    return target >= 0 && target < static_cast<int>(lines.size()) ? lines[target] : -1;
}

int CompareChart::boundLine(int target) const
{
    return target >= 0 && target < static_cast<int>(m_boundLines.size()) ? m_boundLines[target] : -1;
}

void CompareChart::rebuild()
{
    removeAllLines();
    m_errorLines.clear();
    m_boundLines.clear();
    noteRebuild();
    setTimeRange(m_durationS);
    if (!m_runs)
        return;
    const std::vector<HeadlessRunResult> &runs = *m_runs;
    const bool boundDrawn = m_boundRun >= 0 && m_boundRun < static_cast<int>(runs.size()) && runs[m_boundRun].steps > 0;

    ValueExtent extent;
    for (int r = 0; r < static_cast<int>(runs.size()); ++r) {
        const RunHistory &h = runs[r].history;
        for (int t = 0; t < h.targetCount(); ++t) {
            for (double v : h.positionErrorM(t))
                extent.include(v);
            if (boundDrawn && r == m_boundRun)
                for (double v : h.pcrlbPositionM(t))
                    extent.include(v);
        }
    }
    fitValueAxis(extent, ValueFit::FromZero);

    const auto targetLabel = [this](int t) {
        return t < m_targetNames.size() ? m_targetNames[t] : tr("Target %1").arg(t + 1);
    };
    for (int r = 0; r < static_cast<int>(runs.size()); ++r) {
        const HeadlessRunResult &run = runs[r];
        const RunHistory &h = run.history;
        const bool several = h.targetCount() > 1;
        m_errorLines.emplace_back();
        if (run.steps == 0)
            continue; // not finished yet, or failed at once
        const QString policy = QString::fromStdString(run.policyName);
        for (int t = 0; t < h.targetCount(); ++t) {
            LineStyle style;
            style.name = several ? QStringLiteral("%1 \u00B7 %2").arg(policy, targetLabel(t)) : policy;
            style.color = policyColor(run.policyName);
            style.penStyle = targetPenStyle(t);
            style.quantity = tr("position error");
            style.unit = QStringLiteral("m");
            style.decimals = 2;
            const int line = addLine(style);
            m_errorLines.back().push_back(line);
            const std::vector<double> &times = h.timesS();
            const std::vector<double> &error = h.positionErrorM(t);
            for (std::size_t k = 0; k < times.size(); ++k)
                appendPoint(line, times[k], error[k]);
        }
    }
    if (boundDrawn) {
        const HeadlessRunResult &run = runs[m_boundRun];
        const RunHistory &h = run.history;
        for (int t = 0; t < h.targetCount(); ++t) {
            LineStyle style;
            const QString of = QString::fromStdString(run.policyName);
            style.name = h.targetCount() > 1 ? tr("PCRLB along %1 (%2)").arg(of, targetLabel(t)) : tr("PCRLB along %1").arg(of);
            style.color = referenceColor(targetColor(t)); // a neutral grey: the bound is no policy's line
            style.penStyle = Qt::DashLine;
            style.width = 1.4;
            style.quantity = tr("PCRLB");
            style.unit = QStringLiteral("m");
            style.decimals = 2;
            const int line = addLine(style);
            m_boundLines.push_back(line);
            const std::vector<double> &times = h.timesS();
            const std::vector<double> &bound = h.pcrlbPositionM(t);
            for (std::size_t k = 0; k < times.size(); ++k)
                appendPoint(line, times[k], bound[k]);
        }
    }
    flushLines();
}

// --- ComparePanel ------------------------------------------------------------------------------

ComparePanel::ComparePanel(QWidget *parent)
    : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);

    auto *controls = new QHBoxLayout;
    controls->addWidget(new QLabel(tr("Policies:"), this));
    for (const std::string &name : policyNames()) {
        auto *box = new QCheckBox(QString::fromStdString(name), this);
        box->setChecked(name == "ecm" || name == "mii" || name == "mia");
        box->setToolTip(tr("Include the %1 policy in the comparison").arg(box->text()));
        m_policyBoxes << box;
        controls->addWidget(box);
    }
    controls->addStretch(1);
    m_logBox = new QCheckBox(tr("Log scale"), this);
    m_logBox->setChecked(true);
    controls->addWidget(m_logBox);
    m_runButton = new QPushButton(tr("Run"), this);
    m_runButton->setToolTip(tr("Run every checked policy on the current scenario, same seed, in parallel"));
    controls->addWidget(m_runButton);
    layout->addLayout(controls);

    auto *progressRow = new QHBoxLayout;
    m_progress = new QProgressBar(this);
    m_progress->setTextVisible(true);
    m_progress->setVisible(false);
    m_status = new QLabel(tr("Check the policies to compare and press Run."), this);
    progressRow->addWidget(m_status, 1);
    progressRow->addWidget(m_progress, 1);
    layout->addLayout(progressRow);

    m_chart = new CompareChart(this);
    m_chart->setLogScale(true);
    m_chart->setMinimumHeight(220);
    layout->addWidget(m_chart, 1);
    m_table = new QTableWidget(0, 5, this);
    m_table->setHorizontalHeaderLabels({tr("Policy"), tr("RMS position error (m)"), tr("RMS velocity error (m/s)"),
                                        tr("Compute per step (\u00B5s)"), tr("Steps")});
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->horizontalHeader()->setStretchLastSection(false);
    m_table->verticalHeader()->setVisible(false);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->setSelectionMode(QAbstractItemView::NoSelection);
    m_table->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    m_table->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
    layout->addWidget(m_table);

    m_progressTimer.setInterval(100);
    connect(&m_progressTimer, &QTimer::timeout, this, &ComparePanel::updateProgress);
    connect(m_runButton, &QPushButton::clicked, this, [this] {
        if (isRunning())
            cancel();
        else
            run();
    });
    connect(m_logBox, &QCheckBox::toggled, m_chart, &CompareChart::setLogScale);
    setRunningUi(false);
    updateTable();
}

ComparePanel::~ComparePanel()
{
    cancel();
}

void ComparePanel::setScenario(const Scenario &scenario)
{
    cancel();
    m_scenario = scenario;
    m_hasScenario = true;
    m_results.clear();
    m_done.clear();
    updateChart();
    updateTable();
    m_status->setText(tr("Check the policies to compare and press Run."));
}

QStringList ComparePanel::selectedPolicies() const
{
    QStringList names;
    for (const QCheckBox *box : m_policyBoxes)
        if (box->isChecked())
            names << box->text();
    return names;
}

void ComparePanel::setSelectedPolicies(const QStringList &policies)
{
    for (QCheckBox *box : m_policyBoxes)
        box->setChecked(policies.contains(box->text()));
}

void ComparePanel::run()
{
    cancel();
    const QStringList policies = selectedPolicies();
    if (!m_hasScenario || policies.isEmpty()) {
        m_status->setText(m_hasScenario ? tr("Check at least one policy.") : tr("No scenario to run."));
        return;
    }
    m_results.assign(policies.size(), {});
    m_done.assign(policies.size(), 0);
    for (int i = 0; i < policies.size(); ++i) {
        m_results[i].policyName = policies[i].toStdString();
        m_results[i].stepCount = m_scenario.time.steps();
    }
    m_job = std::make_shared<Job>();
    // Each task keeps the job (the cancel flag) and its own copy of the scenario alive.
    const std::shared_ptr<Job> job = m_job;
    const Scenario scenario = m_scenario;
    std::vector<std::string> names;
    for (const QString &p : policies)
        names.push_back(p.toStdString());
    QFuture<HeadlessRunResult> future = QtConcurrent::mapped(std::move(names), [job, scenario](const std::string &policy) {
        return runHeadless(scenario, policy, job->cancel, &job->stepsDone);
    });

    auto *watcher = new QFutureWatcher<HeadlessRunResult>(this);
    m_watcher = watcher;
    connect(watcher, &QFutureWatcherBase::resultReadyAt, this, [this, watcher](int index) {
        if (watcher == m_watcher)
            resultReady(index);
    });
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher] {
        if (watcher == m_watcher)
            allFinished();
    });
    watcher->setFuture(future);

    m_progress->setRange(0, std::max(1, static_cast<int>(std::min<std::int64_t>(
                                            static_cast<std::int64_t>(m_scenario.time.steps()) * policies.size(), 1 << 30))));
    m_progress->setValue(0);
    m_progressTimer.start();
    m_status->setText(tr("Running %1 on the same seed\u2026").arg(policies.join(QStringLiteral(", "))));
    setRunningUi(true);
    updateChart();
    updateTable();
}

void ComparePanel::cancel()
{
    if (!m_watcher)
        return;
    QFutureWatcher<HeadlessRunResult> *watcher = m_watcher;
    m_watcher = nullptr; // from now on its signals are ignored
    m_job->cancel.store(true);
    QFuture<HeadlessRunResult> future = watcher->future();
    future.cancel();
    future.waitForFinished(); // every run stops before its next step
    watcher->deleteLater();
    m_progressTimer.stop();
    setRunningUi(false);
    m_status->setText(tr("Comparison cancelled."));
}

void ComparePanel::resultReady(int index)
{
    if (index < 0 || index >= static_cast<int>(m_results.size()))
        return;
    m_results[index] = m_watcher->resultAt(index);
    m_done[index] = 1;
    updateChart();
    updateTable();
}

void ComparePanel::allFinished()
{
    QFutureWatcher<HeadlessRunResult> *watcher = m_watcher;
    // Results not announced yet (resultReadyAt and finished can arrive together).
    const QFuture<HeadlessRunResult> future = watcher->future();
    for (int i = 0; i < static_cast<int>(m_results.size()); ++i)
        if (!m_done[i] && future.isResultReadyAt(i)) {
            m_results[i] = future.resultAt(i);
            m_done[i] = 1;
        }
    m_watcher = nullptr;
    watcher->deleteLater();
    m_progressTimer.stop();
    setRunningUi(false);
    QStringList failed;
    for (const HeadlessRunResult &r : m_results)
        if (!r.error.empty())
            failed << QStringLiteral("%1: %2").arg(QString::fromStdString(r.policyName), QString::fromStdString(r.error));
    m_status->setText(failed.isEmpty() ? tr("Done: %n policies on the same seed.", nullptr, static_cast<int>(m_results.size()))
                                       : tr("Failed: %1").arg(failed.join(QStringLiteral("; "))));
    updateChart();
    updateTable();
    emit finished();
}

void ComparePanel::updateProgress()
{
    if (m_job)
        m_progress->setValue(static_cast<int>(std::min<std::int64_t>(m_job->stepsDone.load(), m_progress->maximum())));
}

void ComparePanel::updateChart()
{
    // The PCRLB along the scenario's own policy if it ran, else along the first run.
    int bound = -1;
    for (int i = 0; i < static_cast<int>(m_results.size()); ++i) {
        if (m_results[i].steps == 0)
            continue;
        if (m_results[i].policyName == m_scenario.policy.name) {
            bound = i;
            break;
        }
        if (bound < 0)
            bound = i;
    }
    QStringList targets;
    for (const Target &t : m_scenario.targets)
        targets << QString::fromStdString(t.name);
    m_chart->setRuns(&m_results, bound, m_scenario.time.steps() * m_scenario.time.stepS, targets);
}

void ComparePanel::updateTable()
{
    m_table->setRowCount(static_cast<int>(m_results.size()));
    // As tall as its rows (at least three, at most eight): the chart takes the rest.
    const int rows = std::clamp(m_table->rowCount(), 3, 8);
    const int rowHeight = m_table->verticalHeader()->defaultSectionSize();
    m_table->setFixedHeight(m_table->horizontalHeader()->sizeHint().height() + rows * rowHeight + 2 * m_table->frameWidth());
    for (int i = 0; i < static_cast<int>(m_results.size()); ++i) {
        const HeadlessRunResult &r = m_results[i];
        const bool done = i < static_cast<int>(m_done.size()) && m_done[i];
        auto cell = [this, i](int column, const QString &text, bool number) {
            auto *item = new QTableWidgetItem(text);
            item->setTextAlignment(number ? (Qt::AlignRight | Qt::AlignVCenter) : (Qt::AlignLeft | Qt::AlignVCenter));
            m_table->setItem(i, column, item);
        };
        auto *name = new QTableWidgetItem(QString::fromStdString(r.policyName));
        name->setForeground(policyColor(r.policyName));
        m_table->setItem(i, 0, name);
        const QString dash = QStringLiteral("\u2013");
        if (!done) {
            for (int c = 1; c < 4; ++c)
                cell(c, dash, true);
            cell(4, tr("running"), true);
        } else if (!r.error.empty()) {
            for (int c = 1; c < 4; ++c)
                cell(c, dash, true);
            cell(4, tr("failed"), true);
            m_table->item(i, 4)->setToolTip(QString::fromStdString(r.error));
        } else {
            cell(1, QString::number(r.rmsPositionM, 'f', 2), true);
            cell(2, QString::number(r.rmsVelocityMps, 'f', 3), true);
            cell(3, QString::number(r.meanComputeUs, 'f', 1), true);
            cell(4, QStringLiteral("%1 / %2").arg(r.steps).arg(r.stepCount), true);
        }
    }
}

void ComparePanel::setRunningUi(bool running)
{
    m_runButton->setText(running ? tr("Cancel") : tr("Run"));
    m_progress->setVisible(running);
    for (QCheckBox *box : m_policyBoxes)
        box->setEnabled(!running);
}

} // namespace msts::ui
