// The compare panel's Monte Carlo study: its table and chart against runs simulated one by one
// with Simulation(scenario, r, policy), a single run without intervals, Cancel and a scenario
// change that stop within a step and keep nothing, the data export against `msts montecarlo`'s
// files of the same study, and the chart's PNG and SVG export.
#include "OutputFiles.h"
#include "UiTestSupport.h"
#include "charts/ComparePanel.h"
#include "charts/NeesComparisonChart.h"
#include "charts/RmseComparisonChart.h"
#include "charts/StudyTable.h"
#include "output/MonteCarloWriter.h"
#include "panels/FormFields.h"
#include "sim/MonteCarlo.h"
#include "sim/MonteCarloStatistics.h"
#include "sim/Simulation.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLineEdit>
#include <QLogValueAxis>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <string>
#include <vector>

using namespace msts;
using namespace msts::ui;

namespace {

using msts::test::kResponseMs;
using msts::test::readAll;
using msts::test::shortPaperScenario;
using msts::test::withoutColumn;

constexpr int kStudyTimeoutMs = 120000;
// A study that takes far longer than a test (a run of MIA here is ~10 s), cancelled mid-run. Not
// 1e6 s: the core zeroes a run's K per-step sums before its first step, 32 MB at K = 1e6, and a
// cancel waits for that on a loaded machine.
constexpr double kLongS = 1e5;

// A study's figures for one policy, from runs simulated one by one outside the panel and the core's
// study runner (steps 1..K, as the study counts them).
struct Independent {
    double positionRmseM = 0.0; // sqrt of the mean over runs and steps of |p_hat - p|^2
    double velocityRmseMps = 0.0;
    double meanNees = 0.0;
    int diverged = 0;
    double stepsInBand = 0.0;          // Bar-Shalom's test
    std::vector<double> stepRmseM;     // [step - 1]: sqrt of the mean over runs
    std::vector<double> stepMeanNees;  // [step - 1]: the mean over runs
    double bandLow = 0.0, bandHigh = 0.0;
    std::vector<double> positionMsRun; // [run]: the mean over steps of |p_hat - p|^2
};

Independent simulateIndependently(const Scenario &s, const std::string &policy, int runs)
{
    const int K = s.time.steps();
    std::vector<double> stepPosition(K, 0.0), stepNees(K, 0.0);
    double position = 0.0, velocity = 0.0, nees = 0.0;
    Independent out;
    for (int r = 0; r < runs; ++r) {
        Simulation sim(s, static_cast<std::uint64_t>(r), policy);
        double runPosition = 0.0;
        for (int k = 0; !sim.finished(); ++k) {
            const TrackRecord &track = sim.step().tracks.front();
            const double p2 = track.positionErrorM * track.positionErrorM;
            runPosition += p2;
            velocity += track.velocityErrorMps * track.velocityErrorMps;
            nees += track.nees;
            stepPosition[k] += p2;
            stepNees[k] += track.nees;
        }
        position += runPosition;
        out.positionMsRun.push_back(runPosition / K);
        out.diverged += sim.counters().diverged.front() != 0 ? 1 : 0;
    }
    const double samples = static_cast<double>(runs) * K;
    out.positionRmseM = std::sqrt(position / samples);
    out.velocityRmseMps = std::sqrt(velocity / samples);
    out.meanNees = nees / samples;
    // The mean NEES of a step over N runs of a consistent filter: chi-square with 4N dof, over N.
    const double low = chiSquareQuantile(0.025, 4.0 * runs) / runs;
    const double high = chiSquareQuantile(0.975, 4.0 * runs) / runs;
    int inBand = 0;
    for (int k = 0; k < K; ++k) {
        out.stepRmseM.push_back(std::sqrt(stepPosition[k] / runs));
        const double mean = stepNees[k] / runs;
        out.stepMeanNees.push_back(mean);
        inBand += mean >= low && mean <= high ? 1 : 0;
    }
    out.stepsInBand = static_cast<double>(inBand) / K;
    out.bandLow = low;
    out.bandHigh = high;
    return out;
}

QString cellText(const ComparePanel &panel, int row, StudyTable::Column column)
{
    const QTableWidgetItem *item = panel.table()->item(row, column);
    return item ? item->text() : QString();
}

// Runs the panel's study of `policies` and waits for it; false when it did not finish.
bool runStudy(ComparePanel &panel, const QStringList &policies, int runs)
{
    panel.setSelectedPolicies(policies);
    panel.setRuns(runs);
    QSignalSpy finished(&panel, &ComparePanel::finished);
    panel.run();
    return finished.wait(kStudyTimeoutMs) && panel.study() != nullptr;
}

} // namespace

class TestUiCompare : public QObject {
    Q_OBJECT

private slots:
    void tableAndChartHoldTheFiguresOfIndependentRuns()
    {
        const Scenario s = shortPaperScenario(30, "mia");
        ComparePanel panel;
        panel.setScenario(s);
        panel.chart()->setLogScale(false); // values as they are
        const QStringList policies{QStringLiteral("mia"), QStringLiteral("fixed")};
        panel.setSelectedPolicies(policies);
        QCOMPARE(panel.selectedPolicies(), policies);
        panel.setRuns(3);
        QSignalSpy finished(&panel, &ComparePanel::finished);
        panel.run();
        QVERIFY(panel.isRunning());
        QCOMPARE(panel.progressBar()->maximum(), 6); // runs done of 3 runs x 2 policies
        QVERIFY(finished.wait(kStudyTimeoutMs));
        QVERIFY(!panel.isRunning());
        QVERIFY(panel.study());

        QCOMPARE(panel.table()->rowCount(), 2);
        QVERIFY(panel.table()->isColumnHidden(StudyTable::TargetColumn)); // one target
        RmseComparisonChart *chart = panel.chart();
        QCOMPARE(chart->lineCount(), 3); // two policies and the PCRLB along the scenario's own (mia)
        QVERIFY(chart->boundLine(0) >= 0);
        for (int p = 0; p < 2; ++p) {
            const Independent ind = simulateIndependently(s, policies[p].toStdString(), 3);
            QCOMPARE(cellText(panel, p, StudyTable::PolicyColumn), policies[p]);
            QCOMPARE(cellText(panel, p, StudyTable::PositionRmseColumn), QString::number(ind.positionRmseM, 'f', 2));
            QCOMPARE(cellText(panel, p, StudyTable::VelocityRmseColumn), QString::number(ind.velocityRmseMps, 'f', 3));
            QVERIFY(ind.meanNees < 1e6); // shown with two decimals (tableShowsHugeAndMissingFiguresShortly)
            QCOMPARE(cellText(panel, p, StudyTable::MeanNeesColumn), QString::number(ind.meanNees, 'f', 2));
            QCOMPARE(cellText(panel, p, StudyTable::DivergedColumn), QStringLiteral("%1 / 3").arg(ind.diverged));
            QCOMPARE(cellText(panel, p, StudyTable::NeesInBandColumn),
                     QString::number(100.0 * ind.stepsInBand, 'f', 1) + QLatin1Char('%'));
            // The interval brackets the RMSE: Student's t with 2 dof on the runs' mean squares.
            double mean = 0.0, ss = 0.0;
            for (double m : ind.positionMsRun)
                mean += m / 3.0;
            for (double m : ind.positionMsRun)
                ss += (m - mean) * (m - mean);
            const double half = 4.302652729911275 * std::sqrt(ss / 2.0) / std::sqrt(3.0); // t(0.975, 2)
            QCOMPARE(cellText(panel, p, StudyTable::PositionIntervalColumn),
                     QStringLiteral("[%1, %2]")
                         .arg(QString::number(std::sqrt(std::max(0.0, mean - half)), 'f', 2),
                              QString::number(std::sqrt(mean + half), 'f', 2)));
            // The chart: the RMSE of every step over the runs, at the step's time.
            const QList<QPointF> points = chart->linePoints(chart->errorLine(p, 0));
            QCOMPARE(points.size(), static_cast<int>(ind.stepRmseM.size()));
            for (int k = 0; k < points.size(); ++k) {
                QCOMPARE(points[k].x(), s.time.timeAt(k + 1));
                QVERIFY2(std::abs(points[k].y() - ind.stepRmseM[k]) <= 1e-9 * (1.0 + ind.stepRmseM[k]),
                         qPrintable(
                             QStringLiteral("step %1: %2 vs %3").arg(k + 1).arg(points[k].y()).arg(ind.stepRmseM[k])));
            }
        }
        // The NEES tab: each policy's mean NEES over the runs at every step over the shaded band,
        // the legend saying its share of steps inside.
        NeesComparisonChart *nees = panel.neesChart();
        for (int p = 0; p < 2; ++p) {
            const Independent ind = simulateIndependently(s, policies[p].toStdString(), 3);
            QVERIFY(nees->band());
            QVERIFY(std::abs(nees->band()->first - ind.bandLow) <= 1e-12 &&
                    std::abs(nees->band()->second - ind.bandHigh) <= 1e-12);
            const QList<QPointF> points = nees->linePoints(nees->neesLine(p, 0));
            QCOMPARE(points.size(), static_cast<int>(ind.stepMeanNees.size()));
            // On the log axis a value below its floor (6 decades under the top) is drawn at the floor.
            const auto *axis = qobject_cast<QLogValueAxis *>(nees->valueAxis());
            QVERIFY(axis);
            for (int k = 0; k < points.size(); ++k) {
                const double expected = std::max(ind.stepMeanNees[k], axis->min());
                QVERIFY2(std::abs(points[k].y() - expected) <= 1e-6 * expected,
                         qPrintable(QStringLiteral("step %1: %2 vs %3").arg(k + 1).arg(points[k].y()).arg(expected)));
            }
            QVERIFY2(nees->lineName(nees->neesLine(p, 0))
                         .contains(QStringLiteral("%1% in band").arg(100.0 * ind.stepsInBand, 0, 'f', 0)),
                     qPrintable(nees->lineName(nees->neesLine(p, 0))));
        }
        // The policies' figures differ: a row showing the other policy's would fail.
        QVERIFY(cellText(panel, 0, StudyTable::PositionRmseColumn) !=
                cellText(panel, 1, StudyTable::PositionRmseColumn));
        // Every column says what it means.
        for (int c = 0; c < StudyTable::ColumnCount; ++c)
            QVERIFY(!panel.table()->horizontalHeaderItem(c)->toolTip().isEmpty());
        // The log scale keeps the data.
        const int n = chart->linePoints(0).size();
        chart->setLogScale(true);
        QCOMPARE(chart->linePoints(0).size(), n);
    }

    void singleRunHasNoInterval()
    {
        const Scenario s = shortPaperScenario(20, "fixed");
        ComparePanel panel;
        panel.setScenario(s);
        QVERIFY(runStudy(panel, {QStringLiteral("fixed")}, 1));
        QCOMPARE(panel.table()->rowCount(), 1);
        QCOMPARE(cellText(panel, 0, StudyTable::PositionIntervalColumn), QStringLiteral("-"));
        const Independent ind = simulateIndependently(s, "fixed", 1);
        QCOMPARE(cellText(panel, 0, StudyTable::PositionRmseColumn), QString::number(ind.positionRmseM, 'f', 2));
        QCOMPARE(cellText(panel, 0, StudyTable::DivergedColumn), QStringLiteral("%1 / 1").arg(ind.diverged));
        QCOMPARE(panel.chart()->lineCount(), 2); // fixed and the PCRLB along it
    }

    void tableShowsHugeAndMissingFiguresShortly()
    {
        // An overconfident filter's mean NEES reaches 1e11 (mii on paper-2010): three significant
        // digits, not a 15-character column; a figure that is not finite is "-".
        MonteCarloSummary summary;
        MonteCarloSummaryRow row;
        row.policy = "mii";
        row.target = "Target";
        row.runs = 10;
        row.positionRmseM = 44.654;
        row.meanNees = 142178603821.11;
        row.velocityRmseMps = std::nan("");
        row.neesStepsInBand = 0.475;
        summary.rows.push_back(row);
        StudyTable table;
        table.setSummary(summary, 1);
        QCOMPARE(table.item(0, StudyTable::MeanNeesColumn)->text(), QStringLiteral("1.42e+11"));
        QCOMPARE(table.item(0, StudyTable::VelocityRmseColumn)->text(), QStringLiteral("-"));
        QCOMPARE(table.item(0, StudyTable::PositionRmseColumn)->text(), QStringLiteral("44.65"));
        QCOMPARE(table.item(0, StudyTable::PositionIntervalColumn)->text(), QStringLiteral("-")); // no interval
        QCOMPARE(table.item(0, StudyTable::NeesInBandColumn)->text(), QStringLiteral("47.5%"));
        QCOMPARE(table.item(0, StudyTable::DivergedColumn)->text(), QStringLiteral("0 / 10"));
    }

    void runsFieldDefaultsAndRefusesOutOfRange()
    {
        ComparePanel panel;
        panel.setScenario(shortPaperScenario(20, "fixed"));
        panels::IntegerSpinBox *field = panel.runsField();
        QCOMPARE(panel.runs(), ComparePanel::kDefaultRuns);
        QCOMPARE(field->minimum(), 1.0);
        QCOMPARE(field->maximum(), 1000.0);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        field->setFocus();
        field->selectAll();
        QTest::keyClicks(field, QStringLiteral("5000"));
        QTest::keyClick(field, Qt::Key_Return);
        QCOMPARE(panel.runs(), ComparePanel::kDefaultRuns); // refused, not clamped to 1000
        QVERIFY(!field->rejection().isEmpty());
        QCOMPARE(panel.statusText(), field->rejection()); // said in the panel
    }

    void cancelStopsPromptlyAndKeepsNothing()
    {
        ComparePanel panel;
        panel.setScenario(shortPaperScenario(kLongS, "mia"));
        panel.setSelectedPolicies({QStringLiteral("mia"), QStringLiteral("ecm")});
        panel.setRuns(20);
        QSignalSpy finished(&panel, &ComparePanel::finished);
        panel.show();
        panel.run();
        QTest::qWait(300);
        QVERIFY(panel.isRunning());
        QVERIFY(panel.progressBar()->isVisible());
        QCOMPARE(panel.progressBar()->maximum(), 40);
        QPushButton *cancel = nullptr;
        for (QPushButton *button : panel.findChildren<QPushButton *>())
            if (button->text() == QStringLiteral("Cancel"))
                cancel = button;
        QVERIFY(cancel && cancel->isVisible());
        QElapsedTimer clock;
        clock.start();
        QTest::mouseClick(cancel, Qt::LeftButton);
        QVERIFY2(clock.elapsed() < kResponseMs, qPrintable(QString::number(clock.elapsed())));
        QVERIFY(!panel.isRunning());
        QVERIFY(!panel.study());
        QCOMPARE(panel.table()->rowCount(), 0);
        QCOMPARE(panel.chart()->lineCount(), 0);
        QVERIFY(!panel.progressBar()->isVisible());
        QTest::qWait(200);
        QCOMPARE(finished.count(), 0);
        QString error;
        QVERIFY(!panel.exportChart(QDir::temp().filePath(QStringLiteral("never.png")), &error));
        QVERIFY(!error.isEmpty());
    }

    void scenarioChangeCancelsAndDestructionWaits()
    {
        ComparePanel panel;
        panel.setScenario(shortPaperScenario(kLongS, "mia"));
        panel.setSelectedPolicies({QStringLiteral("mia"), QStringLiteral("ecm")});
        QSignalSpy finished(&panel, &ComparePanel::finished);
        panel.run();
        QTest::qWait(100);
        QElapsedTimer clock;
        clock.start();
        panel.setScenario(shortPaperScenario(100, "mia"));
        QVERIFY2(clock.elapsed() < kResponseMs, qPrintable(QString::number(clock.elapsed())));
        QVERIFY(!panel.isRunning());
        QVERIFY(!panel.study());
        QTest::qWait(200);
        QCOMPARE(finished.count(), 0);

        // A study shown is cleared by a scenario change: it belonged to the old scenario.
        panel.setScenario(shortPaperScenario(10, "fixed"));
        QVERIFY(runStudy(panel, {QStringLiteral("fixed")}, 2));
        panel.setScenario(shortPaperScenario(20, "fixed"));
        QVERIFY(!panel.study());
        QCOMPARE(panel.table()->rowCount(), 0);
        QCOMPARE(panel.chart()->lineCount(), 0);

        // Destruction mid-run returns at once too.
        auto *other = new ComparePanel;
        other->setScenario(shortPaperScenario(kLongS, "mia"));
        other->run();
        QTest::qWait(50);
        clock.restart();
        delete other;
        QVERIFY2(clock.elapsed() < kResponseMs, qPrintable(QString::number(clock.elapsed())));
    }

    void dataExportIsTheCommandLineStudy()
    {
        const Scenario s = shortPaperScenario(25, "mia");
        ComparePanel panel;
        panel.setScenario(s);
        QVERIFY(runStudy(panel, {QStringLiteral("mia"), QStringLiteral("fixed")}, 3));
        QTemporaryDir parent;
        QVERIFY(parent.isValid());
        const QString folder = parent.filePath(QStringLiteral("study"));
        QString error;
        QVERIFY2(panel.exportData(folder, &error), qPrintable(error));
        QVERIFY(panel.statusText().contains(QStringLiteral("study")));

        // The same study as `msts montecarlo` runs it.
        MonteCarloOptions options;
        options.policies = {"mia", "fixed"};
        options.runs = 3;
        const MonteCarloOutcome direct = runMonteCarlo(s, options);
        QVERIFY(direct.ok);
        const MonteCarloSummary summary = summarizeMonteCarlo(direct.data);
        const QByteArray expected = QByteArray::fromStdString(monteCarloSummaryCsv(summary));
        const QByteArray written = readAll(folder + QStringLiteral("/summary.csv"));
        QVERIFY(!written.isEmpty());
        QCOMPARE(withoutColumn(written, "mean_compute_us"), withoutColumn(expected, "mean_compute_us"));
        QCOMPARE(readAll(folder + QStringLiteral("/per_step.csv")),
                 QByteArray::fromStdString(monteCarloPerStepCsv(direct.data, summary, s)));
        const QJsonObject run = QJsonDocument::fromJson(readAll(folder + QStringLiteral("/run.json"))).object();
        QCOMPARE(run.value(QStringLiteral("format")).toString(), QStringLiteral("msts-montecarlo"));
        QCOMPARE(run.value(QStringLiteral("runs")).toInt(), 3);

        // Again into the same folder: an earlier study is replaced.
        QVERIFY2(panel.exportData(folder, &error), qPrintable(error));
        // An unrelated folder is refused in words, and left as it was.
        const QString unrelated = parent.filePath(QStringLiteral("notes"));
        QVERIFY(QDir().mkpath(unrelated));
        QFile note(unrelated + QStringLiteral("/keep.txt"));
        QVERIFY(note.open(QIODevice::WriteOnly));
        note.write("mine");
        note.close();
        error.clear();
        QVERIFY(!panel.exportData(unrelated, &error));
        QVERIFY(!error.isEmpty());
        QCOMPARE(QDir(unrelated).entryList(QDir::AllEntries | QDir::NoDotAndDotDot), QStringList{"keep.txt"});
        QCOMPARE(readAll(unrelated + QStringLiteral("/keep.txt")), QByteArray("mine"));
    }

    void chartExportsLoadablePngAndSvg()
    {
        ComparePanel panel;
        panel.setScenario(shortPaperScenario(20, "fixed"));
        QVERIFY(runStudy(panel, {QStringLiteral("fixed"), QStringLiteral("random")}, 2));
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QString error;
        const QString png = dir.filePath(QStringLiteral("rmse.png"));
        QVERIFY2(panel.exportChart(png, &error), qPrintable(error));
        const QImage image(png);
        QVERIFY(!image.isNull());
        QVERIFY(image.width() >= 1200 && image.height() >= 700);
        const QString svg = dir.filePath(QStringLiteral("rmse.svg"));
        QVERIFY2(panel.exportChart(svg, &error), qPrintable(error));
        QSvgRenderer renderer(svg);
        QVERIFY(renderer.isValid());
        QVERIFY(!renderer.defaultSize().isEmpty());
        // A folder that does not exist: refused in words.
        error.clear();
        QVERIFY(!panel.exportChart(dir.filePath(QStringLiteral("no/such/folder/rmse.png")), &error));
        QVERIFY(!error.isEmpty());
    }
};

QTEST_MAIN(TestUiCompare)
#include "tst_ui_compare.moc"
