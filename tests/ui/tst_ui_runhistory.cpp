// RunHistory keeps only records of the shape of the scenario it was reset with (targets,
// transmitters, receivers): a record of another scenario (an earlier run, or one edited since) is
// refused and counted, and nothing is read out of bounds (which AddressSanitizer, the MSTS_SANITIZE
// build, would report). And the app's path, SimulationController, never hands the history a record
// of the scenario it replaced.
#include "RunHistory.h"
#include "UiTestSupport.h"
#include "run/SimulationController.h"

#include <QTest>

using msts::Scenario;
using msts::StepRecord;
using msts::ui::RunHistory;
using msts::ui::SimulationController;

namespace {

// A record of `targets` targets, `transmitters` transmitters and `receivers` receivers, with
// `channels` measurements (-1: all of them).
StepRecord shapedRecord(int step, int targets, int transmitters, int receivers, int channels = -1)
{
    StepRecord r;
    r.step = step;
    r.timeS = step;
    r.tracks.resize(static_cast<std::size_t>(targets));
    r.platforms.resize(static_cast<std::size_t>(transmitters + receivers));
    r.measurements.resize(static_cast<std::size_t>(channels >= 0 ? channels : targets * transmitters * receivers));
    return r;
}

// The paper scenario (1 transmitter, 2 receivers) with `targets` targets.
Scenario scenarioWithTargets(int targets)
{
    Scenario s = msts::test::shortPaperScenario(200.0);
    while (static_cast<int>(s.targets.size()) < targets) {
        msts::Target t = s.targets.front();
        t.name.append(" ").append(std::to_string(s.targets.size() + 1));
        t.positionM.x() += 5000.0;
        s.targets.push_back(t);
    }
    return s;
}

} // namespace

class TestUiRunHistory : public QObject {
    Q_OBJECT

private slots:
    void refusesARecordOfAnotherShape_data();
    void refusesARecordOfAnotherShape();
    void acceptsStepZeroWithOrWithoutMeasurements();
    void controllerNeverAppendsARecordOfTheReplacedScenario();
};

void TestUiRunHistory::refusesARecordOfAnotherShape_data()
{
    // The history is reset to 2 targets, 1 transmitter, 2 receivers (4 channels).
    QTest::addColumn<int>("step");
    QTest::addColumn<int>("targets");
    QTest::addColumn<int>("transmitters");
    QTest::addColumn<int>("receivers");
    QTest::addColumn<int>("channels");
    // tst_ui_map's old misuse: a one-target record after a reset to two targets.
    QTest::newRow("one target fewer, step 0") << 0 << 1 << 1 << 2 << -1;
    QTest::newRow("one target fewer") << 5 << 1 << 1 << 2 << -1;
    QTest::newRow("one target more") << 5 << 3 << 1 << 2 << -1;
    QTest::newRow("one receiver fewer") << 5 << 2 << 1 << 1 << -1;
    QTest::newRow("one transmitter more") << 5 << 2 << 2 << 2 << -1;
    QTest::newRow("no platforms") << 5 << 2 << 0 << 0 << 4;
    QTest::newRow("measurements missing after step 0") << 5 << 2 << 1 << 2 << 0;
    QTest::newRow("one measurement too many") << 5 << 2 << 1 << 2 << 5;
}

void TestUiRunHistory::refusesARecordOfAnotherShape()
{
    QFETCH(int, step);
    QFETCH(int, targets);
    QFETCH(int, transmitters);
    QFETCH(int, receivers);
    QFETCH(int, channels);
    RunHistory history;
    history.reset(scenarioWithTargets(2));
    QCOMPARE(history.targetCount(), 2);
    QVERIFY(history.append(shapedRecord(0, 2, 1, 2, 0)));
    QVERIFY(history.append(shapedRecord(1, 2, 1, 2)));
    const int points = history.pointCount();
    const int markers = static_cast<int>(history.targetMarkers(0).size());

    QVERIFY(!history.append(shapedRecord(step, targets, transmitters, receivers, channels)));
    QCOMPARE(history.refusedRecords(), 1);
    QCOMPARE(history.pointCount(), points);
    QCOMPARE(history.lastStep(), 1); // the latest record is still the last one kept
    QCOMPARE(static_cast<int>(history.latest().tracks.size()), 2);
    QCOMPARE(static_cast<int>(history.targetMarkers(0).size()), markers);
    QCOMPARE(static_cast<int>(history.trueTrack(1).size()), points);

    // A record of the right shape is kept after it; a reset clears the count.
    QVERIFY(history.append(shapedRecord(2, 2, 1, 2)));
    QCOMPARE(history.pointCount(), points + 1);
    QCOMPARE(history.refusedRecords(), 1);
    history.reset(scenarioWithTargets(1));
    QCOMPARE(history.refusedRecords(), 0);
    QVERIFY(history.isEmpty());
}

void TestUiRunHistory::acceptsStepZeroWithOrWithoutMeasurements()
{
    // Simulation's step 0 has none; a fabricated one (the map tests) may have them all.
    RunHistory history;
    history.reset(scenarioWithTargets(1));
    QVERIFY(history.append(shapedRecord(0, 1, 1, 2, 0)));
    history.reset(scenarioWithTargets(1));
    QVERIFY(history.append(shapedRecord(0, 1, 1, 2)));
    QVERIFY(!history.append(shapedRecord(1, 1, 1, 2, 0))); // but every later step has them all
    QCOMPARE(history.refusedRecords(), 1);
    QCOMPARE(history.pointCount(), 1);
}

void TestUiRunHistory::controllerNeverAppendsARecordOfTheReplacedScenario()
{
    // Running with two targets, then an edit (setScenario) to one: the records of the first run
    // still in flight are dropped before they reach the history, which then holds the new run only.
    SimulationController c;
    c.setScenario(scenarioWithTargets(2));
    c.run();
    QTRY_VERIFY_WITH_TIMEOUT(c.currentStep() > 20, 10000);
    c.setScenario(scenarioWithTargets(1));
    QCOMPARE(c.history().targetCount(), 1);
    QCOMPARE(c.currentStep(), 0);
    c.run();
    QTRY_COMPARE_WITH_TIMEOUT(c.state(), SimulationController::State::Finished, 20000);
    QCOMPARE(c.currentStep(), c.stepCount());
    QCOMPARE(c.history().refusedRecords(), 0); // none even reached the shape check
    QCOMPARE(static_cast<int>(c.history().latest().tracks.size()), 1);
    QCOMPARE(c.history().pointCount(), c.stepCount() + 1);
}

QTEST_MAIN(TestUiRunHistory)
#include "tst_ui_runhistory.moc"
