// SimulationController: the run/pause/step/reset state machine, responsiveness (each command takes
// effect within 100 ms even at "as fast as possible"), stale batches discarded after a reset,
// pacing at 1x/10x, the history holding exactly what the core produced, bounded memory, failures.
#include "RunHistory.h"
#include "sim/Simulation.h"
#include "UiTestSupport.h"
#include "run/SimulationController.h"
#include "run/SimulationWorker.h"

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

#include <memory>

using msts::Scenario;
using msts::Simulation;
using msts::StepRecord;
using msts::ui::RunHistory;
using msts::ui::SimulationController;
using State = msts::ui::SimulationController::State;

namespace {

using msts::test::kResponseMs;

using msts::test::shortPaperScenario;

// The step shown at `ms` after now, while events are processed.
int stepAfter(const SimulationController &c, int ms)
{
    QTest::qWait(ms);
    return c.currentStep();
}

} // namespace

class TestUiController : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { qRegisterMetaType<State>(); }

    void resetShowsStepZero()
    {
        SimulationController c;
        QSignalSpy progressed(&c, &SimulationController::progressed);
        c.setScenario(shortPaperScenario(1500));
        QCOMPARE(c.state(), State::Idle);
        QCOMPARE(c.stepCount(), 1500);
        QCOMPARE(c.currentStep(), 0);
        QCOMPARE(c.simTimeS(), 0.0);
        QVERIFY(c.errorString().isEmpty());
        QCOMPARE(c.history().pointCount(), 1); // step 0, at once: the map shows the initial state
        QCOMPARE(c.history().lastStep(), 0);
        QVERIFY(progressed.wait(500)); // and the views are told at the next frame
    }

    void stepFromIdleAdvancesExactlyOne()
    {
        SimulationController c;
        c.setScenario(shortPaperScenario(1500));
        QSignalSpy states(&c, &SimulationController::stateChanged);
        c.step();
        QCOMPARE(c.state(), State::Paused);
        QCOMPARE(states.count(), 1);
        QTRY_COMPARE_WITH_TIMEOUT(c.currentStep(), 1, 1000);
        QCOMPARE(stepAfter(c, 200), 1); // exactly one
        QCOMPARE(c.history().pointCount(), 2);
        c.step();
        c.step();
        QTRY_COMPARE_WITH_TIMEOUT(c.currentStep(), 3, 1000);
        QCOMPARE(stepAfter(c, 200), 3);
        QCOMPARE(c.state(), State::Paused);
        QVERIFY(c.meanComputeUs() > 0.0);
    }

    void stepWhileRunningPauses()
    {
        SimulationController c;
        c.setScenario(shortPaperScenario(1e6));
        c.run();
        QTRY_VERIFY_WITH_TIMEOUT(c.currentStep() > 10, 2000);
        c.step();
        QCOMPARE(c.state(), State::Paused);
        const int shown = stepAfter(c, kResponseMs);
        QCOMPARE(stepAfter(c, 300), shown);
    }

    void runToFinished()
    {
        SimulationController c;
        c.setScenario(shortPaperScenario(400, "fixed"));
        QSignalSpy states(&c, &SimulationController::stateChanged);
        c.run();
        QCOMPARE(c.state(), State::Running);
        QTRY_COMPARE_WITH_TIMEOUT(c.state(), State::Finished, 10000);
        QCOMPARE(c.history().lastStep(), c.stepCount());
        QCOMPARE(c.currentStep(), 400);
        QCOMPARE(c.simTimeS(), 400.0);
        QCOMPARE(states.count(), 2);
        QCOMPARE(states.at(0).at(0).value<State>(), State::Running);
        QCOMPARE(states.at(1).at(0).value<State>(), State::Finished);
        // Nothing more to run or step.
        c.run();
        c.step();
        QCOMPARE(c.state(), State::Finished);
        QCOMPARE(stepAfter(c, 100), 400);
        c.reset();
        QCOMPARE(c.state(), State::Idle);
        QCOMPARE(c.currentStep(), 0);
    }

    void pauseWithin100msAtFullSpeed()
    {
        SimulationController c;
        c.setSpeed(0);
        c.setScenario(shortPaperScenario(1e6));
        c.run();
        QTRY_VERIFY_WITH_TIMEOUT(c.currentStep() > 100, 2000);
        QVERIFY(c.stepsPerSecond() > 0.0 || c.currentStep() > 0);
        const int before = c.currentStep();
        QElapsedTimer clock;
        clock.start();
        c.pause();
        QVERIFY(clock.elapsed() < kResponseMs);
        QCOMPARE(c.state(), State::Paused);
        const int at100 = stepAfter(c, kResponseMs);
        QVERIFY(at100 >= before);
        QCOMPARE(stepAfter(c, 400), at100); // stopped: nothing arrives after 100 ms
        // Resuming continues from there, with no step lost or repeated.
        c.run();
        QTRY_VERIFY_WITH_TIMEOUT(c.currentStep() > at100 + 10, 2000);
        c.pause();
        QTest::qWait(kResponseMs);
        const RunHistory &h = c.history();
        for (int k = 1; k < h.pointCount(); ++k)
            QCOMPARE(h.timesS()[k] - h.timesS()[k - 1], h.stride() * 1.0);
    }

    void resetWithin100msDiscardsStaleBatches()
    {
        SimulationController c;
        c.setSpeed(0);
        c.setScenario(shortPaperScenario(1e6));
        c.run();
        QTRY_VERIFY_WITH_TIMEOUT(c.currentStep() > 100, 2000);
        QElapsedTimer clock;
        clock.start();
        c.reset();
        QVERIFY2(clock.elapsed() < kResponseMs, qPrintable(QString::number(clock.elapsed())));
        QCOMPARE(c.state(), State::Idle);
        QCOMPARE(c.history().pointCount(), 1);
        QCOMPARE(c.history().lastStep(), 0);
        // Batches computed before the reset never arrive.
        QTest::qWait(300);
        QCOMPARE(c.history().pointCount(), 1);
        QCOMPARE(c.history().lastStep(), 0);
        QCOMPARE(c.currentStep(), 0);
        // The new run starts at step 1.
        c.step();
        QTRY_COMPARE_WITH_TIMEOUT(c.currentStep(), 1, 1000);
        QCOMPARE(c.history().pointCount(), 2);
        QCOMPARE(c.history().timesS()[1], 1.0);
    }

    void setScenarioMidRunResets()
    {
        SimulationController c;
        c.setScenario(shortPaperScenario(1e6));
        c.run();
        QTRY_VERIFY_WITH_TIMEOUT(c.currentStep() > 100, 2000);
        Scenario other = shortPaperScenario(500, "fixed");
        other.receivers.pop_back();
        c.setScenario(other);
        QCOMPARE(c.state(), State::Idle);
        QCOMPARE(c.stepCount(), 500);
        QCOMPARE(c.history().receiverCount(), 1);
        QCOMPARE(c.history().lastStep(), 0);
        QCOMPARE(stepAfter(c, 300), 0);
    }

    void destroyWithin100msMidRun_data()
    {
        QTest::addColumn<int>("speed");
        QTest::newRow("as fast as possible") << 0;
        QTest::newRow("1x (worker waiting)") << 1;
        QTest::newRow("100x") << 100;
    }
    void destroyWithin100msMidRun()
    {
        QFETCH(int, speed);
        auto c = std::make_unique<SimulationController>();
        c->setSpeed(speed);
        c->setScenario(shortPaperScenario(1e6));
        c->run();
        QTRY_VERIFY_WITH_TIMEOUT(c->currentStep() >= 1, 2000);
        QTest::qWait(50);
        QElapsedTimer clock;
        clock.start();
        c.reset(); // the main window closing
        QVERIFY2(clock.elapsed() < kResponseMs, qPrintable(QString::number(clock.elapsed())));
    }

    void commandsRespondAtPacedSpeed()
    {
        SimulationController c;
        c.setSpeed(1); // one step per second: the worker sleeps between steps
        c.setScenario(shortPaperScenario(1500));
        c.run();
        QTRY_COMPARE_WITH_TIMEOUT(c.currentStep(), 1, 1000); // the first step comes at once
        QElapsedTimer clock;
        clock.start();
        c.pause();
        c.step(); // not paced: at once
        QTRY_COMPARE_WITH_TIMEOUT(c.currentStep(), 2, 1000);
        QVERIFY2(clock.elapsed() < 3 * kResponseMs, qPrintable(QString::number(clock.elapsed())));
        clock.restart();
        c.reset();
        QVERIFY(clock.elapsed() < kResponseMs);
        QCOMPARE(c.currentStep(), 0);
    }

    void pacing_data()
    {
        QTest::addColumn<int>("speed");
        QTest::addColumn<double>("stepS");
        QTest::addColumn<int>("waitMs");
        QTest::newRow("1x, dt 0.05 s") << 1 << 0.05 << 600;
        QTest::newRow("10x, dt 0.05 s") << 10 << 0.05 << 500;
        QTest::newRow("100x, dt 1 s") << 100 << 1.0 << 500;
    }
    void pacing()
    {
        QFETCH(int, speed);
        QFETCH(double, stepS);
        QFETCH(int, waitMs);
        SimulationController c;
        c.setSpeed(speed);
        QCOMPARE(c.speed(), speed);
        c.setScenario(shortPaperScenario(1000 * stepS * 100, "fixed", stepS));
        QElapsedTimer clock;
        clock.start();
        c.run();
        QTest::qWait(waitMs);
        c.pause();
        const double elapsedS = clock.elapsed() / 1000.0;
        QTest::qWait(kResponseMs);
        // Steps are due at 0, dt/m, 2 dt/m, ... on the steady clock.
        const double expected = 1.0 + elapsedS * speed / stepS;
        const int steps = c.currentStep();
        QVERIFY2(steps >= 0.6 * expected && steps <= expected + 2,
                 qPrintable(QStringLiteral("%1 steps, expected about %2").arg(steps).arg(expected)));
        QVERIFY(c.stepsPerSecond() > 0.0);
    }

    void historyHoldsWhatTheCoreProduced_data()
    {
        QTest::addColumn<QString>("policy");
        QTest::addColumn<double>("durationS");
        QTest::newRow("mia, 600 steps (every step kept)") << QStringLiteral("mia") << 600.0;
        QTest::newRow("ecm, 300 steps") << QStringLiteral("ecm") << 300.0;
        QTest::newRow("mia, 20000 steps (thinned)") << QStringLiteral("mia") << 20000.0;
    }
    void historyHoldsWhatTheCoreProduced()
    {
        QFETCH(QString, policy);
        QFETCH(double, durationS);
        const Scenario s = shortPaperScenario(durationS, policy.toStdString());
        SimulationController c;
        c.setScenario(s);
        c.run();
        QTRY_COMPARE_WITH_TIMEOUT(c.state(), State::Finished, 60000);

        // The same run straight from the core, decimated the same way.
        Simulation direct(s);
        RunHistory expected;
        expected.reset(s);
        expected.append(direct.initialRecord());
        while (!direct.finished())
            expected.append(direct.step());

        const RunHistory &h = c.history();
        QCOMPARE(h.lastStep(), c.stepCount());
        QCOMPARE(h.pointCount(), expected.pointCount());
        QCOMPARE(h.stride(), expected.stride());
        QVERIFY(h.pointCount() <= RunHistory::kMaxPoints);
        for (int k = 0; k < h.pointCount(); ++k) {
            QCOMPARE(h.timesS()[k], expected.timesS()[k]);
            QCOMPARE(h.positionErrorM(0)[k], expected.positionErrorM(0)[k]); // bit for bit
            QCOMPARE(h.velocityErrorMps(0)[k], expected.velocityErrorMps(0)[k]);
            QCOMPARE(h.pcrlbPositionM(0)[k], expected.pcrlbPositionM(0)[k]);
            for (int i = 0; i < h.receiverCount(); ++i) {
                QCOMPARE(h.headingDeg(i)[k], expected.headingDeg(i)[k]);
                QCOMPARE(h.receiverTrack(i)[k], expected.receiverTrack(i)[k]);
            }
        }
        QCOMPARE(h.latest().tracks[0].estimate, expected.latest().tracks[0].estimate);
        if (h.stride() == 1) {
            // Every step kept: compare against the records themselves too.
            Simulation again(s);
            for (int k = 1; k <= 50; ++k) {
                const StepRecord &r = again.step();
                QCOMPARE(h.positionErrorM(0)[k], r.tracks[0].positionErrorM);
                QCOMPARE(h.snrDb(0)[k], r.measurements[0].snrDb);
            }
        }
    }

    void longRunStaysBounded()
    {
        // 100 000 steps as fast as possible: the history decimates, the pending batch is drained
        // every frame and never exceeds its cap.
        SimulationController c;
        c.setScenario(shortPaperScenario(100000, "fixed"));
        QSignalSpy progressed(&c, &SimulationController::progressed);
        QElapsedTimer clock;
        clock.start();
        c.run();
        QTRY_COMPARE_WITH_TIMEOUT(c.state(), State::Finished, 120000);
        const qint64 ms = clock.elapsed();
        QCOMPARE(c.history().lastStep(), 100000);
        QVERIFY(c.history().pointCount() <= RunHistory::kMaxPoints);
        QVERIFY(c.history().stride() >= 16);
        QVERIFY(c.frameStats().maxBatch <= static_cast<int>(msts::ui::SimulationWorker::kMaxPendingRecords));
        QCOMPARE(c.frameStats().recordsDrained, qint64(100000)); // steps 1..K (step 0 came with the reset)
        // progressed() at most once per frame interval (+ the reset's).
        QVERIFY2(progressed.count() <= ms / c.frameIntervalMs() + 2,
                 qPrintable(QStringLiteral("%1 frames in %2 ms").arg(progressed.count()).arg(ms)));
        qInfo("100000 steps in %lld ms (%.0f steps/s), %d frames, largest batch %d, slowest drain %.2f ms", ms,
              100000.0 * 1000.0 / static_cast<double>(ms), int(progressed.count()), c.frameStats().maxBatch,
              c.frameStats().maxDrainMs);
    }

    void frameInterval()
    {
        SimulationController c;
        QCOMPARE(c.frameIntervalMs(), SimulationController::kDefaultFrameIntervalMs);
        c.setFrameIntervalMs(50);
        QCOMPARE(c.frameIntervalMs(), 50);
        c.setFrameIntervalMs(0);
        QCOMPARE(c.frameIntervalMs(), 1);
        c.setFrameIntervalMs(50);
        c.setScenario(shortPaperScenario(1e6));
        QSignalSpy progressed(&c, &SimulationController::progressed);
        QElapsedTimer clock;
        clock.start();
        c.run();
        QTest::qWait(600);
        c.pause();
        const qint64 ms = clock.elapsed();
        QVERIFY(progressed.count() >= 5);
        QVERIFY2(progressed.count() <= ms / 50 + 2, qPrintable(QString::number(progressed.count())));
    }

    void badPolicyFails()
    {
        SimulationController c;
        QSignalSpy failed(&c, &SimulationController::runFailed);
        c.setScenario(shortPaperScenario(100, "no-such-policy"));
        QCOMPARE(c.state(), State::Idle);
        QVERIFY(c.errorString().contains(QStringLiteral("no-such-policy")));
        QVERIFY(c.history().isEmpty());
        c.run();
        QCOMPARE(failed.count(), 1);
        QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("no-such-policy")));
        QCOMPARE(c.state(), State::Idle);
        c.step();
        QCOMPARE(failed.count(), 2);
        QCOMPARE(c.state(), State::Idle);
        // A good scenario clears the error.
        c.setScenario(shortPaperScenario(100, "fixed"));
        QVERIFY(c.errorString().isEmpty());
        c.step();
        QTRY_COMPARE_WITH_TIMEOUT(c.currentStep(), 1, 1000);
        QCOMPARE(failed.count(), 2);
    }

    void workerDropsChunksOfAReplacedRun()
    {
        // The worker on its own: a load() while a chunk is in flight drops that chunk.
        msts::ui::SimulationWorker worker;
        worker.load(std::make_unique<Simulation>(shortPaperScenario(1e6)), 1);
        worker.setRunning(true);
        QTest::qWait(50);
        worker.load(std::make_unique<Simulation>(shortPaperScenario(1e6)), 2);
        msts::ui::WorkerBatch batch;
        worker.take(batch);
        QCOMPARE(batch.generation, std::uint64_t(2));
        QCOMPARE(batch.count, std::size_t(0)); // run 1's records and its chunk in flight are gone
        QTest::qWait(50);
        worker.take(batch);
        QCOMPARE(batch.count, std::size_t(0)); // run 2 is idle until told
        QVERIFY(!batch.busy);
        worker.requestStep();
        QElapsedTimer clock;
        clock.start();
        do { // take() consumes: no QTRY_ macro, which evaluates its expression again
            QTest::qWait(5);
            worker.take(batch);
        } while (batch.count == 0 && clock.elapsed() < 1000);
        QCOMPARE(batch.count, std::size_t(1));
        QCOMPARE(batch.records.front().step, 1);
        QCOMPARE(batch.generation, std::uint64_t(2));
    }
};

QTEST_MAIN(TestUiController)
#include "tst_ui_controller.moc"
