#include "ComparePanel.h"

#include "NeesComparisonChart.h"
#include "RmseComparisonChart.h"
#include "StudyTable.h"
#include "output/MonteCarloWriter.h"
#include "panels/FormFields.h"
#include "policy/PolicyRegistry.h"
#include "window/RememberedFolders.h"

#include <QCheckBox>
#include <QDir>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QLabel>
#include <QMenu>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>

namespace msts::ui {
namespace {

const QString kFoldersKey = QStringLiteral("exports"); // shared with File > Export
const QSize kChartExportSize(1200, 700);               // as File > Export Chart

QString readyText() { return ComparePanel::tr("Check the policies, set the runs and press Run."); }

// "1 run", "20 paired runs" (no translations are loaded, so %n would read "20 run(s)").
QString runsText(std::int64_t runs)
{
    return runs == 1 ? ComparePanel::tr("1 run") : ComparePanel::tr("%1 paired runs").arg(runs);
}

// A file or folder name from the scenario's name: characters a name cannot hold become "-".
QString nameFor(const Scenario &scenario)
{
    QString name = QString::fromStdString(scenario.name).trimmed();
    for (QChar &c : name)
        if (c == QLatin1Char('/') || c == QLatin1Char('\\') || c == QChar(0))
            c = QLatin1Char('-');
    return name.isEmpty() || name == QLatin1String(".") || name == QLatin1String("..") ? QStringLiteral("untitled")
                                                                                       : name;
}

// Where a study exported "into" the chosen folder goes: the folder itself when it is empty or an
// earlier study (the writer may replace it), else a new "<scenario>-study" folder inside it (the
// user picked the folder to hold it, e.g. the scenario's own folder).
QString studyFolderIn(const QString &chosen, const Scenario &scenario)
{
    std::string ignored;
    if (checkMonteCarloTarget(chosen.toStdString(), ignored))
        return chosen;
    return QDir(chosen).filePath(nameFor(scenario) + QStringLiteral("-study"));
}

// An earlier study the export would replace (a folder in the way is refused by the writer).
bool holdsEarlierStudy(const QString &path)
{
    const QDir dir(path);
    std::string ignored;
    return dir.exists() && !dir.isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden | QDir::System) &&
           checkMonteCarloTarget(path.toStdString(), ignored);
}

} // namespace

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
        box->setToolTip(tr("Include the %1 policy in the study").arg(box->text()));
        m_policyBoxes << box;
        controls->addWidget(box);
    }
    controls->addSpacing(12);
    auto *runsLabel = new QLabel(tr("Runs:"), this);
    controls->addWidget(runsLabel);
    m_runsField = panels::makeInteger(1, kMaxRuns);
    m_runsField->setParent(this);
    m_runsField->setValue(kDefaultRuns);
    m_runsField->setToolTip(tr("Paired runs per policy (1 to %1): run r of every policy sees the same truth and "
                               "the same noise, from the scenario's seed")
                                .arg(kMaxRuns));
    runsLabel->setBuddy(m_runsField);
    runsLabel->setToolTip(m_runsField->toolTip());
    controls->addWidget(m_runsField);
    controls->addStretch(1);
    // The buttons share the progress row: in a 900 px window, beside the policies, Run and Export
    // were pushed out of view.
    auto *actions = new QHBoxLayout;
    m_logBox = new QCheckBox(tr("Log scale"), this);
    m_logBox->setChecked(true);
    m_logBox->setToolTip(tr("A logarithmic error axis: errors that differ by decades between policies"));
    actions->addWidget(m_logBox);
    m_runButton = new QPushButton(tr("Run"), this);
    m_runButton->setToolTip(tr("Run the study: the runs of every checked policy on the current scenario, on every "
                               "core"));
    actions->addWidget(m_runButton);
    m_exportButton = new QPushButton(tr("Export"), this);
    m_exportButton->setToolTip(tr("Save the chart as an image, or the study as `msts montecarlo` writes it"));
    auto *exportMenu = new QMenu(m_exportButton);
    exportMenu->addAction(tr("Chart as PNG or SVG..."), this, &ComparePanel::exportChartDialog);
    exportMenu->addAction(tr("Study Data (summary.csv, per_step.csv, run.json)..."), this,
                          &ComparePanel::exportDataDialog);
    m_exportButton->setMenu(exportMenu);
    actions->addWidget(m_exportButton);
    layout->addLayout(controls);

    auto *progressRow = new QHBoxLayout;
    m_status = new QLabel(this);
    // One line that may be cut short (its tooltip holds all of it): a wrapped label would make
    // the panel's height depend on its width, and the dock's scroll area would then give the panel
    // its preferred height instead of the dock's.
    m_status->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse); // a folder or an error can be copied
    m_progress = new QProgressBar(this);
    m_progress->setFormat(tr("%v / %m runs"));
    m_progress->setTextVisible(true);
    m_cancelButton = new QPushButton(tr("Cancel"), this);
    m_cancelButton->setToolTip(tr("Stop the study; nothing of it is kept"));
    progressRow->addWidget(m_status, 1);
    progressRow->addWidget(m_progress, 1);
    progressRow->addWidget(m_cancelButton);
    progressRow->addLayout(actions);
    layout->addLayout(progressRow);

    // The table and the chart as tabs: the dock has a third of the window's height, too little
    // for a readable chart above a table of a row per policy.
    m_views = new QTabWidget(this);
    m_views->setDocumentMode(true);
    m_table = new StudyTable(m_views);
    m_chart = new RmseComparisonChart(m_views);
    m_chart->setLogScale(true);
    m_chart->setMinimumHeight(140); // the dock may be short: the panel scrolls below this
    m_views->addTab(m_table, tr("Summary"));
    m_views->setTabToolTip(0, tr("Per policy and target: the errors over all runs and steps, and the filter's "
                                 "consistency"));
    m_views->addTab(m_chart, tr("RMSE per step"));
    m_views->setTabToolTip(1, tr("The position RMSE over the runs at every step, with the PCRLB"));
    m_neesChart = new NeesComparisonChart(m_views);
    m_neesChart->setMinimumHeight(140);
    m_views->addTab(m_neesChart, tr("NEES per step"));
    m_views->setTabToolTip(2, tr("The filter's consistency: the mean NEES over the runs at every step against its "
                                 "95% band (Bar-Shalom's test; a consistent filter keeps about 95% of the steps "
                                 "in it)"));
    layout->addWidget(m_views, 1);

    m_progressTimer.setInterval(100);
    connect(&m_progressTimer, &QTimer::timeout, this, &ComparePanel::updateProgress);
    connect(m_runButton, &QPushButton::clicked, this, &ComparePanel::run);
    connect(m_cancelButton, &QPushButton::clicked, this, &ComparePanel::cancel);
    connect(m_logBox, &QCheckBox::toggled, m_chart, &RmseComparisonChart::setLogScale);
    // The NEES chart is always logarithmic (4 against 1e12): the box belongs to the RMSE chart.
    connect(m_views, &QTabWidget::currentChanged, this,
            [this] { m_logBox->setEnabled(m_views->currentWidget() != m_neesChart); });
    connect(m_runsField, &panels::NumberSpinBox::inputRejected, this, &ComparePanel::showStatus);
    connect(&m_runner, &StudyRunner::finished, this, &ComparePanel::onStudyFinished);
    setRunningUi(false);
    showStatus(readyText());
}

ComparePanel::~ComparePanel() { m_runner.cancel(); }

void ComparePanel::setScenario(const Scenario &scenario)
{
    const bool running = m_runner.isRunning();
    const bool shown = m_study.has_value();
    cancel();
    m_scenario = scenario;
    m_hasScenario = true;
    clearStudy();
    // Said, not silent: an edit (a stray drag on the map) costs the user a study.
    if (running)
        showStatus(tr("The scenario was edited: the study in progress was cancelled. %1").arg(readyText()));
    else if (shown)
        showStatus(tr("The scenario was edited: the study of the old one was cleared. %1").arg(readyText()));
    else
        showStatus(readyText());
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

int ComparePanel::runs() const { return m_runsField->intValue(); }

void ComparePanel::setRuns(int runs) { m_runsField->setValue(std::clamp(runs, 1, kMaxRuns)); }

bool ComparePanel::isRunning() const { return m_runner.isRunning(); }

void ComparePanel::showStatus(const QString &text)
{
    m_status->setText(text);
    m_status->setToolTip(text);
}

QString ComparePanel::statusText() const { return m_status->text(); }

void ComparePanel::run()
{
    cancel();
    clearStudy();
    const QStringList policies = selectedPolicies();
    if (!m_hasScenario || policies.isEmpty()) {
        showStatus(m_hasScenario ? tr("Check at least one policy.") : tr("No scenario to run."));
        return;
    }
    std::vector<std::string> names;
    for (const QString &p : policies)
        names.push_back(p.toStdString());
    const int runCount = runs();
    m_runner.start(m_scenario, names, runCount);
    m_progress->setRange(0, runCount * static_cast<int>(names.size()));
    m_progress->setValue(0);
    m_progressTimer.start();
    showStatus(tr("Running %1 of %2\u2026").arg(runsText(runCount), policies.join(QStringLiteral(", "))));
    setRunningUi(true);
}

void ComparePanel::cancel()
{
    if (!m_runner.isRunning())
        return;
    m_runner.cancel();
    m_progressTimer.stop();
    setRunningUi(false);
    showStatus(tr("Study cancelled: nothing was kept."));
}

void ComparePanel::updateProgress()
{
    m_progress->setValue(static_cast<int>(std::min<std::int64_t>(m_runner.runsDone(), m_progress->maximum())));
}

void ComparePanel::onStudyFinished()
{
    m_progressTimer.stop();
    setRunningUi(false);
    StudyResult study = m_runner.takeStudy();
    const MonteCarloOutcome &outcome = study.outcome;
    if (!outcome.ok) {
        showStatus(tr("The study failed: %1").arg(QString::fromStdString(outcome.error)));
        return;
    }
    const MonteCarloData &data = outcome.data;
    m_chart->setStudy(data, study.summary, study.scenario, comparisonBoundPolicy(data.policies, study.scenario));
    m_neesChart->setStudy(data, study.summary, study.scenario);
    m_table->setSummary(study.summary, data.targetCount());
    QStringList policies;
    for (const std::string &p : data.policies)
        policies << QString::fromStdString(p);
    showStatus(tr("%1 of %2, %3 steps each, in %4 s on %5 threads.")
                   .arg(runsText(data.runs), policies.join(QStringLiteral(", ")))
                   .arg(data.steps)
                   .arg(outcome.wallTimeS, 0, 'f', 1)
                   .arg(outcome.threads));
    m_study = std::move(study);
    m_exportButton->setEnabled(true);
    emit finished();
}

void ComparePanel::clearStudy()
{
    m_study.reset();
    m_chart->clearStudy();
    m_neesChart->clearStudy();
    m_table->clearSummary();
    m_exportButton->setEnabled(false);
}

void ComparePanel::setRunningUi(bool running)
{
    m_runButton->setEnabled(!running);
    m_progress->setVisible(running);
    m_cancelButton->setVisible(running);
    m_runsField->setEnabled(!running);
    for (QCheckBox *box : m_policyBoxes)
        box->setEnabled(!running);
}

// --- Exports -----------------------------------------------------------------------------------

bool ComparePanel::exportChart(const QString &path, QString *error)
{
    if (!m_study) {
        if (error)
            *error = tr("There is no study to export: run one first.");
        return false;
    }
    // The chart on show: the RMSE chart unless the NEES tab is the current one.
    ChartView *chart = m_views->currentWidget() == m_neesChart ? static_cast<ChartView *>(m_neesChart) : m_chart;
    return path.endsWith(QStringLiteral(".svg"), Qt::CaseInsensitive) ? chart->exportSvg(path, kChartExportSize, error)
                                                                      : chart->exportPng(path, kChartExportSize, error);
}

bool ComparePanel::exportData(const QString &folder, QString *error)
{
    if (!m_study) {
        if (error)
            *error = tr("There is no study to export: run one first.");
        return false;
    }
    // run.json as `msts montecarlo` fills it (app/cli/MonteCarloCommand.cpp).
    const MonteCarloOutcome &outcome = m_study->outcome;
    MonteCarloProvenance provenance;
    provenance.scenario = m_study->scenario;
    provenance.policies = outcome.data.policies;
    provenance.runs = outcome.data.runs;
    provenance.threads = outcome.threads;
    provenance.wallTimeS = outcome.wallTimeS;
    std::string message;
    std::string target;
    std::string warning;
    if (!writeMonteCarloStudy(QDir::cleanPath(folder).toStdString(), outcome.data, m_study->summary, provenance,
                              message, &target, nullptr, &warning)) {
        if (error)
            *error = QString::fromStdString(message);
        return false;
    }
    QString text = tr("Wrote %1 (summary.csv, per_step.csv, run.json).")
                       .arg(QDir::toNativeSeparators(QString::fromStdString(target)));
    if (!warning.empty())
        text += QLatin1Char(' ') + tr("Warning: %1").arg(QString::fromStdString(warning));
    showStatus(text);
    return true;
}

void ComparePanel::exportChartDialog()
{
    const QString start =
        QDir(window::lastFolder(kFoldersKey))
            .filePath(nameFor(m_scenario) + (m_views->currentWidget() == m_neesChart ? QStringLiteral("-nees.png")
                                                                                     : QStringLiteral("-rmse.png")));
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Study Chart"), start,
                                                      tr("PNG image (*.png);;SVG drawing (*.svg)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportChart(path, &error)) {
        QMessageBox::warning(this, tr("Export failed"), error);
        return;
    }
    window::rememberFolder(kFoldersKey, path);
    showStatus(tr("Wrote %1.").arg(QDir::toNativeSeparators(path)));
}

void ComparePanel::exportDataDialog()
{
    const QString chosen = QFileDialog::getExistingDirectory(
        this,
        tr("Export Study Data: choose an empty folder, or one to hold a new \"%1-study\" folder")
            .arg(nameFor(m_scenario)),
        window::lastFolder(kFoldersKey), QFileDialog::ShowDirsOnly);
    if (chosen.isEmpty())
        return;
    const QString folder = studyFolderIn(chosen, m_scenario);
    if (holdsEarlierStudy(folder) &&
        QMessageBox::question(this, tr("Export Study Data"),
                              tr("%1 holds an earlier study. Replace it?").arg(QDir::toNativeSeparators(folder))) !=
            QMessageBox::Yes)
        return;
    QString error;
    if (!exportData(folder, &error)) {
        QMessageBox::warning(this, tr("Export failed"), error);
        return;
    }
    window::rememberFolder(kFoldersKey, folder); // its parent: the next export starts beside it
}

} // namespace msts::ui
