// Replay: the records a finished run keeps are the run's own (against a Simulation run here),
// and scrubbing moves the map's platforms and ellipses, the charts' cursor and the step inspector
// to the step chosen; a chart click jumps to its time; a new run returns to the latest step.
#include "MainWindow.h"
#include "RunHistory.h"
#include "ScenarioDocument.h"
#include "UiTestSupport.h"
#include "charts/ErrorChart.h"
#include "charts/HeadingChart.h"
#include "map/EllipseItems.h"
#include "map/MapCoordinates.h"
#include "map/MapScene.h"
#include "map/PlatformItem.h"
#include "panels/StepInspector.h"
#include "run/SimulationController.h"
#include "sim/Simulation.h"
#include "window/ReplayControls.h"
#include "window/RunStatusBar.h"

#include <QChart>
#include <QLabel>
#include <QStatusBar>
#include <QSlider>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTest>

using namespace msts;
using namespace msts::ui;
using State = SimulationController::State;

namespace {

std::vector<StepRecord> simulate(const Scenario &s)
{
    Simulation sim(s, 0, s.policy.name);
    std::vector<StepRecord> records{sim.initialRecord()};
    while (!sim.finished())
        records.push_back(sim.step());
    return records;
}

template <typename Item> Item *platformNamed(MapScene *scene, const QString &name)
{
    for (QGraphicsItem *i : scene->items())
        if (auto *p = dynamic_cast<Item *>(i); p && p->display().name == name)
            return p;
    return nullptr;
}

// Non-interactive (no dialogs), at a size the docks and charts have room in, shown.
void showForTest(MainWindow &window)
{
    window.setInteractive(false);
    window.resize(1400, 900);
    window.show();
}

void runToTheEnd(MainWindow &window, const Scenario &s)
{
    window.document()->reset(s);
    window.controller()->setSpeed(0);
    window.controller()->run();
    QTRY_COMPARE_WITH_TIMEOUT(window.controller()->state(), State::Finished, 20000);
    QCoreApplication::processEvents();
}

} // namespace

class TestUiReplay : public QObject {
    Q_OBJECT

  private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void historyKeepsTheRunsRecords();
    void thinnedHistoryKeepsEveryKeptRecord();
    void scrubbingMovesMapChartsAndInspector();
    void chartClickJumpsAndANewRunGoesLive();
    void chartClickDuringARunPausesThere();
};

void TestUiReplay::historyKeepsTheRunsRecords()
{
    const Scenario s = test::shortPaperScenario(120);
    const std::vector<StepRecord> records = simulate(s);
    RunHistory h;
    h.reset(s);
    TrackHealth health(s.divergenceM);
    std::vector<TrackState> states{TrackState::Tracking};
    for (const StepRecord &r : records) {
        QVERIFY(h.append(r));
        if (r.step > 0)
            health.add(r.timeS, r.tracks[0]);
        if (r.step > 0)
            states.push_back(health.state());
    }
    QCOMPARE(h.replayPointCount(), 121); // steps 0..120, all kept
    for (int k : {0, 1, 57, 120}) {
        QCOMPARE(h.recordAt(k).step, k);
        QCOMPARE(h.recordAt(k).platforms[1].positionM, records[k].platforms[1].positionM);
        QCOMPARE(h.recordAt(k).tracks[0].covariance, records[k].tracks[0].covariance);
        QCOMPARE(h.stateAt(k, 0), states[k]);
    }
    QCOMPARE(h.replayPointNear(56.6), 57);
    h.setReplayPoint(57);
    QCOMPARE(h.shown().step, 57);
    h.setReplayPoint(120); // the last point is the latest: live
    QVERIFY(!h.replayPoint());
    h.setReplayPoint(3);
    QVERIFY(h.append(records.back())); // steps drained after a pause keep the replay (the controller
    QCOMPARE(*h.replayPoint(), 3);     // returns to the latest when the run goes on)
}

void TestUiReplay::thinnedHistoryKeepsEveryKeptRecord()
{
    // 9000 steps: thinned once to every 2nd step; the last step (odd) is a point of its own.
    const Scenario s = test::shortPaperScenario(8999, "fixed");
    RunHistory h;
    h.reset(s);
    Simulation sim(s, 0, "fixed");
    QVERIFY(h.append(sim.initialRecord()));
    std::vector<Vec2> uavAt(9000);
    while (!sim.finished()) {
        const StepRecord r = sim.step();
        uavAt[r.step] = r.platforms[1].positionM;
        QVERIFY(h.append(r));
    }
    QCOMPARE(h.stride(), 2);
    QCOMPARE(h.replayPointCount(), h.pointCount() + 1);
    for (int i = 1; i < h.replayPointCount(); i += 997) {
        const StepRecord &r = h.recordAt(i);
        QCOMPARE(r.step, i < h.pointCount() ? 2 * i : 8999);
        QCOMPARE(r.platforms[1].positionM, uavAt[r.step]);
        if (i < h.pointCount())
            QCOMPARE(r.timeS, h.timesS()[i]);
    }
    QCOMPARE(h.recordAt(h.replayPointCount() - 1).step, 8999);
}

void TestUiReplay::scrubbingMovesMapChartsAndInspector()
{
    MainWindow window;
    showForTest(window);
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const Scenario s = test::shortPaperScenario(300);
    runToTheEnd(window, s);
    const std::vector<StepRecord> records = simulate(s);
    window::ReplayControls *replay = window.replayControls();
    QSlider *slider = replay->slider();
    QVERIFY(slider->isEnabled());
    QCOMPARE(slider->maximum(), 300);
    QCOMPARE(slider->value(), 300);

    slider->setValue(100);
    QCOMPARE(window.controller()->history().shown().step, 100);
    auto *uav = platformNamed<map::ReceiverItem>(window.mapScene(), QStringLiteral("UAV 1"));
    auto *target = platformNamed<map::TargetItem>(window.mapScene(), QStringLiteral("Target"));
    QVERIFY(uav && target);
    QCOMPARE(uav->pos(), map::toScene(records[100].platforms[1].positionM));
    QCOMPARE(target->pos(), map::toScene(positionOf(records[100].tracks[0].truth)));
    QCOMPARE(window.headingChart()->cursorTime(), std::optional<double>(100.0));
    QCOMPARE(window.errorChart()->positionChart()->cursorTime(), std::optional<double>(100.0));
    QVERIFY(window.headingChart()->isCursorShown() || !window.headingChart()->isVisible());
    // The status bar gives the replayed step's error, not the latest's.
    QStringList texts;
    for (const QLabel *label : window.statusBar()->findChildren<QLabel *>())
        texts << label->text();
    const QString expectedError = QStringLiteral("replay 1:40: error %1").arg(window::formatDistance(records[100].tracks[0].positionErrorM));
    QVERIFY2(texts.join(QLatin1Char('|')).contains(expectedError), qPrintable(texts.join(QLatin1Char('|'))));

    // The inspector lists step 100's channels: UAV 1's SNR and its sigma as a range sum.
    window.stepInspector()->showStep(window.controller()->history().shown());
    QTableWidget *table = window.stepInspector()->table();
    QCOMPARE(table->rowCount(), 2);
    const MeasurementRecord &m = records[100].measurements[0];
    QCOMPARE(table->item(0, panels::StepInspector::Snr)->text(), QString::number(m.snrDb, 'f', 1));
    QCOMPARE(table->item(0, panels::StepInspector::SigmaRange)->text(),
             QString::number(m.sigmaDelayS * 299792458.0, 'g', 4));

    // Back to the end: live, no cursor.
    replay->stepBy(1000);
    QVERIFY(!window.controller()->history().replayPoint());
    QCOMPARE(uav->pos(), map::toScene(records[300].platforms[1].positionM));
    QVERIFY(!window.headingChart()->cursorTime());
}

void TestUiReplay::chartClickJumpsAndANewRunGoesLive()
{
    MainWindow window;
    showForTest(window);
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    runToTheEnd(window, test::shortPaperScenario(300));
    HeadingChart *chart = window.headingChart();
    chart->raise();
    QCoreApplication::processEvents();
    // A click at a third of the plot's width: the time there, to a step.
    const QRectF area = chart->chart()->plotArea();
    const QPointF scenePoint = chart->chart()->mapToScene(QPointF(area.left() + area.width() / 3.0, area.center().y()));
    const QPoint viewPoint = chart->mapFromScene(scenePoint);
    const std::optional<double> t = chart->timeAt(viewPoint);
    QVERIFY(t && std::abs(*t - 100.0) < 2.0);
    QTest::mouseClick(chart->viewport(), Qt::LeftButton, {}, viewPoint);
    QVERIFY(window.controller()->history().replayPoint());
    QCOMPARE(window.controller()->history().shown().step, static_cast<int>(std::lround(*t)));

    // Run on: the latest step again.
    window.controller()->reset();
    window.controller()->run();
    QVERIFY(!window.controller()->history().replayPoint());
    window.controller()->pause();

    // Reset and run again: the replay is over, the cursor gone, the slider disabled while running.
    window.controller()->reset();
    QVERIFY(!window.controller()->history().replayPoint());
    QVERIFY(!window.replayControls()->slider()->isEnabled());
    QVERIFY(!chart->cursorTime());
}

// A click on a chart while the run goes on pauses it and shows the clicked time, though the
// worker's last batch is drained after the pause (each drained step used to return to the latest).
void TestUiReplay::chartClickDuringARunPausesThere()
{
    MainWindow window;
    showForTest(window);
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.document()->reset(test::shortPaperScenario(200000));
    window.controller()->setSpeed(0);
    window.controller()->run();
    QTRY_VERIFY_WITH_TIMEOUT(window.controller()->simTimeS() > 2000.0, 20000);
    window.replayControls()->showTime(1000.0);
    QCOMPARE(window.controller()->state(), State::Paused);
    QTest::qWait(300); // the drained frames
    QVERIFY(window.controller()->history().replayPoint());
    QVERIFY2(std::abs(window.controller()->history().shown().timeS - 1000.0) <=
                 2.0 * window.controller()->history().recordStride(),
             qPrintable(QString::number(window.controller()->history().shown().timeS)));
    QCOMPARE(window.headingChart()->cursorTime(), std::optional<double>(window.controller()->history().shown().timeS));
}

QTEST_MAIN(TestUiReplay)
#include "tst_ui_replay.moc"
