// A lost track is shown as lost (issue: Target B of two-targets diverged while the status bar
// showed Target A's 104 m). The shipped scenario is run to the end through the core's Simulation,
// and what the app derives from its records is checked against the records themselves: the step
// the position error first exceeded metrics.divergence_m, the target's label and ring on the map,
// the status bar's text for the worst target, and the mark on the position-error chart.
#include "RunHistory.h"
#include "charts/ErrorChart.h"
#include "map/RunDisplay.h"
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"
#include "sim/Simulation.h"
#include "window/RunStatusBar.h"

#include <QTest>

#include <optional>

using namespace msts;
using namespace msts::ui;

class TestUiTrackHealth : public QObject {
    Q_OBJECT

private slots:
    void initTestCase();
    void theLostTargetIsFlaggedWhereItsErrorLeftTheThreshold();
    void theMapLabelsTheLostTarget();
    void theStatusBarNamesTheWorstTarget();
    void thePositionChartMarksTheStep();
    void timesAndDistancesReadable();

private:
    Scenario m_scenario;
    RunHistory m_history;
    std::vector<std::optional<double>> m_lostAtS; // per target, from the records' errors
};

void TestUiTrackHealth::initTestCase()
{
    const ScenarioLoadResult loaded =
        loadScenarioFile(MSTS_SOURCE_DIR "/scenarios/two-targets.msts.json", policyNames());
    QVERIFY(loaded.ok());
    m_scenario = *loaded.scenario;
    m_scenario.policy.standoffM = 0.0; // the file's standoff keeps both tracks; without it B is lost
    Simulation sim(m_scenario);
    m_history.reset(m_scenario);
    m_history.append(sim.initialRecord());
    m_lostAtS.assign(m_scenario.targets.size(), std::nullopt);
    while (!sim.finished()) {
        const StepRecord &r = sim.step();
        for (std::size_t t = 0; t < r.tracks.size(); ++t)
            if (!m_lostAtS[t] && r.tracks[t].positionErrorM > m_scenario.divergenceM)
                m_lostAtS[t] = r.timeS;
        QVERIFY(m_history.append(r));
    }
    // The scenario's documented behaviour: Target B is lost, Target A is not.
    QVERIFY(!m_lostAtS[0]);
    QVERIFY(m_lostAtS[1]);
}

void TestUiTrackHealth::theLostTargetIsFlaggedWhereItsErrorLeftTheThreshold()
{
    const std::vector<TrackHealth> &health = m_history.health();
    QCOMPARE(health.size(), std::size_t(2));
    QCOMPARE(health[1].state(), TrackState::Diverged);
    QCOMPARE(*health[1].divergedAtS(), *m_lostAtS[1]);
    QVERIFY(health[0].state() != TrackState::Diverged);
    QCOMPARE(worstTrack(health), std::size_t(1));
}

void TestUiTrackHealth::theMapLabelsTheLostTarget()
{
    const std::vector<map::PlatformDisplay> displays = map::targetDisplays(m_scenario, &m_history);
    QCOMPARE(displays.size(), std::size_t(2));
    QCOMPARE(displays[1].status, QStringLiteral("diverged"));
    QVERIFY(displays[1].statusColor.isValid());
    if (m_history.health()[0].state() == TrackState::Tracking)
        QVERIFY(displays[0].status.isEmpty());
    // Without a run nothing is flagged.
    for (const map::PlatformDisplay &d : map::targetDisplays(m_scenario, nullptr))
        QVERIFY(d.status.isEmpty());
}

void TestUiTrackHealth::theStatusBarNamesTheWorstTarget()
{
    const std::size_t worst = worstTrack(m_history.health());
    const QString text =
        window::trackHealthText(QStringLiteral("Target B"), m_history.health()[worst], m_history.latest().tracks[worst]);
    QVERIFY2(text.startsWith(QStringLiteral("Target B: diverged at t = %1").arg(window::formatRunTime(*m_lostAtS[1]))),
             qPrintable(text));
    QVERIFY2(text.contains(window::formatDistance(m_history.latest().tracks[1].positionErrorM)), qPrintable(text));
}

void TestUiTrackHealth::thePositionChartMarksTheStep()
{
    ErrorChart chart;
    chart.setScenario(m_scenario);
    chart.setHistory(&m_history);
    chart.resize(800, 600);
    chart.show();
    QVERIFY(QTest::qWaitForWindowExposed(&chart));
    chart.refresh();
    ErrorNormChart *position = chart.positionChart();
    QCOMPARE(position->marksCount(), 2);
    QVERIFY(position->marksPoints(0).isEmpty());
    const QList<QPointF> mark = position->marksPoints(1);
    QCOMPARE(mark.size(), 1);
    QCOMPARE(mark.front().x(), *m_lostAtS[1]);
    QCOMPARE(mark.front().y(), m_history.health()[1].errorWhenDivergedM());
    QVERIFY(position->marksName(1).contains(QStringLiteral("Target B")));
    QVERIFY(position->marksInLegend(1));
    QVERIFY(!position->marksInLegend(0));
    chart.setLogScale(true); // the mark is set again on the new axis
    chart.refresh();
    QCOMPARE(position->marksPoints(1).size(), 1);
    QVERIFY(position->marksInLegend(1));
    QCOMPARE(chart.velocityChart()->marksCount(), 0);
}

void TestUiTrackHealth::timesAndDistancesReadable()
{
    QCOMPARE(window::formatRunTime(65.0), QStringLiteral("1:05"));
    QCOMPARE(window::formatRunTime(10968.0 * 60 + 57), QStringLiteral("182:48:57"));
    QCOMPARE(window::formatRunTime(3600.0), QStringLiteral("1:00:00"));
    QCOMPARE(window::formatDistance(104.14), QStringLiteral("104.1 m"));
    QCOMPARE(window::formatDistance(104100.0), QStringLiteral("104.1 km"));
    QCOMPARE(window::formatDistance(81831539.4), QStringLiteral("8.18e+04 km"));
}

QTEST_MAIN(TestUiTrackHealth)
#include "tst_ui_trackhealth.moc"
