// The simulation loop against its promises: filter consistency (NEES), a positive definite
// covariance everywhere, paired randomness across policies, and the policies' constraints.
#include "TestSupport.h"
#include "filter/Ekf.h"
#include "policy/PolicyObjectives.h"
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"
#include "sim/Simulation.h"

#include <Eigen/Cholesky>
#include <QDir>
#include <QtTest>

#include <limits>

using namespace msts;

namespace {

std::vector<std::string> scenarioFiles()
{
    std::vector<std::string> files;
    const QDir dir(QStringLiteral(MSTS_SOURCE_DIR "/scenarios"));
    for (const QString &name : dir.entryList({QStringLiteral("*.msts.json")}, QDir::Files, QDir::Name))
        files.push_back(dir.filePath(name).toStdString());
    return files;
}

bool symmetricPositiveDefinite(const Mat4 &P)
{
    const double scale = P.cwiseAbs().maxCoeff();
    if (!P.allFinite() || (P - P.transpose()).cwiseAbs().maxCoeff() > 1e-12 * scale)
        return false;
    return Eigen::LLT<Mat4>(P).info() == Eigen::Success && P.diagonal().minCoeff() > 0.0;
}

// The view the policy gets at the next step: the filters predicted to k, the receivers at k-1.
PolicyContext nextContext(const Simulation &sim)
{
    std::vector<Ekf> predicted = sim.filters();
    const Mat4 Q = sim.scenario().filter.processNoise.asDiagonal();
    for (Ekf &f : predicted)
        f.predict(transitionMatrix(sim.scenario().time.stepS), Q);
    return sim.makePolicyContext(predicted, sim.currentStep() + 1);
}

} // namespace

class TestSimulation : public QObject {
    Q_OBJECT

private slots:
    void aLostTrackIsOneNotWithinTheThreshold();
    void recordsHaveTheFormatsShape();
    void neesIsConsistentOnNearLinearGeometry();
    void covarianceStaysPositiveDefiniteInEveryScenario_data();
    void covarianceStaysPositiveDefiniteInEveryScenario();
    void policiesSeeTheSameTruthAndNoise();
    void addingAReceiverKeepsTheTruth();
    void policiesRespectTurnLimitAndStandoff_data();
    void policiesRespectTurnLimitAndStandoff();
    void fixedSensorsDoNotMove();
    void noiseFreeMeasurementsAreExact();
    void miaReachesTheMiiGridOnThePaperScenario();
    void paperQualitativeResultWithStandoff();
};

void TestSimulation::recordsHaveTheFormatsShape()
{
    Scenario s = test::paperScenario();
    s.time.durationS = 5.0;
    Simulation sim(s);
    QCOMPARE(sim.initialRecord().step, 0);
    QCOMPARE(sim.initialRecord().tracks.size(), std::size_t(1));
    QCOMPARE(sim.initialRecord().platforms.size(), std::size_t(3));
    QVERIFY(sim.initialRecord().measurements.empty());
    // Step 0 is the truth itself with the paper's initialisation.
    QVERIFY(sim.initialRecord().tracks[0].positionErrorM == 0.0);
    int steps = 0;
    while (!sim.finished()) {
        const StepRecord &r = sim.step();
        ++steps;
        QCOMPARE(r.step, steps);
        QCOMPARE(r.timeS, steps * s.time.stepS);
        QCOMPARE(r.measurements.size(), std::size_t(2));
        QCOMPARE(r.costKind, CostKind::LogDet);
    }
    QCOMPARE(steps, 5);
}

void TestSimulation::neesIsConsistentOnNearLinearGeometry()
{
    // Far-field geometry (tens of km) and a range-rate accuracy floor of 2 Hz (6 cm/s): the
    // measurement's curvature over the covariance is then small against its noise, the EKF is
    // nearly linear, and the NEES of a filter started from a draw of its own prior must be
    // chi-square with 4 dof. (Without the floor the paper's 6 mm/s range rate is so precise that
    // the second-order terms show: the mean NEES drifts to about 5 within 60 s with fixed sensors.)
    Scenario s = test::paperScenario();
    s.policy.name = "fixed";
    s.measurement.floorDopplerHz = 2.0;
    s.filter.initialEstimate.kind = InitialEstimateKind::Perturbed;
    s.time.durationS = 60.0;
    const int runs = 400;
    const std::vector<int> checkedSteps{10, 30, 60};
    std::vector<double> sum(checkedSteps.size(), 0.0);
    for (int run = 0; run < runs; ++run) {
        Simulation sim(s, static_cast<std::uint64_t>(run));
        while (!sim.finished()) {
            const StepRecord &r = sim.step();
            for (std::size_t c = 0; c < checkedSteps.size(); ++c)
                if (r.step == checkedSteps[c])
                    sum[c] += r.tracks[0].nees;
        }
    }
    // The mean of `runs` independent chi-square(4) values: runs * mean ~ chi-square(4 runs).
    const double dof = 4.0 * runs;
    const double low = test::chiSquareQuantile(dof, -test::kNormalQuantile975) / runs;
    const double high = test::chiSquareQuantile(dof, test::kNormalQuantile975) / runs;
    for (std::size_t c = 0; c < checkedSteps.size(); ++c) {
        const double mean = sum[c] / runs;
        QVERIFY2(mean > low && mean < high,
                 qPrintable(QStringLiteral("step %1: mean NEES %2 outside [%3, %4]")
                                .arg(checkedSteps[c]).arg(mean).arg(low).arg(high)));
    }
}

void TestSimulation::covarianceStaysPositiveDefiniteInEveryScenario_data()
{
    QTest::addColumn<QString>("path");
    for (const std::string &file : scenarioFiles())
        QTest::newRow(QFileInfo(QString::fromStdString(file)).fileName().toUtf8().constData())
            << QString::fromStdString(file);
}

void TestSimulation::covarianceStaysPositiveDefiniteInEveryScenario()
{
    QFETCH(QString, path);
    const ScenarioLoadResult loaded = loadScenarioFile(path.toStdString(), policyNames());
    QVERIFY2(loaded.ok(), loaded.errors.empty() ? "" : loaded.errors.front().message.c_str());
    Simulation sim(*loaded.scenario);
    while (!sim.finished()) {
        const StepRecord &r = sim.step();
        for (const TrackRecord &t : r.tracks) {
            QVERIFY2(symmetricPositiveDefinite(t.covariance), qPrintable(QStringLiteral("step %1").arg(r.step)));
            QVERIFY(t.estimate.allFinite());
            QVERIFY(std::isfinite(t.nees) && std::isfinite(t.pcrlbPositionM));
        }
    }
}

void TestSimulation::policiesSeeTheSameTruthAndNoise()
{
    Scenario s = test::paperScenario();
    s.time.durationS = 200.0;
    s.measurement.noise = true;
    std::vector<std::vector<Vec4>> truths;
    for (const std::string name : {"ecm", "mii", "mia", "random", "fixed"}) {
        Simulation sim(s, 3, name);
        std::vector<Vec4> truth;
        while (!sim.finished())
            truth.push_back(sim.step().tracks[0].truth);
        truths.push_back(truth);
    }
    for (std::size_t p = 1; p < truths.size(); ++p)
        QVERIFY(truths[p] == truths[0]);
    // A different run index is a different draw.
    Simulation other(s, 4, "fixed");
    QVERIFY(other.step().tracks[0].truth != truths[0][0]);
}

void TestSimulation::addingAReceiverKeepsTheTruth()
{
    Scenario s = test::paperScenario();
    s.time.durationS = 50.0;
    Scenario bigger = s;
    Receiver extra = s.receivers[0];
    extra.name = "UAV 3";
    extra.positionM = {-20000.0, 30000.0};
    bigger.receivers.push_back(extra);
    Simulation a(s, 0, "random");
    Simulation b(bigger, 0, "random");
    while (!a.finished()) {
        const Vec4 ta = a.step().tracks[0].truth;
        const StepRecord &rb = b.step();
        QCOMPARE(rb.tracks[0].truth, ta);
        // The first two receivers' random headings do not depend on the third either.
        QCOMPARE(b.receivers()[0].headingRad, a.receivers()[0].headingRad);
    }
}

void TestSimulation::policiesRespectTurnLimitAndStandoff_data()
{
    QTest::addColumn<QString>("policy");
    QTest::addColumn<int>("solver");
    QTest::addColumn<double>("standoffM");
    for (const char *p : {"ecm", "mii", "mia", "random"})
        for (double standoff : {0.0, 2000.0})
            QTest::newRow(qPrintable(QStringLiteral("%1 standoff %2").arg(p).arg(standoff)))
                << QString::fromLatin1(p) << int(SolverKind::Grid) << standoff;
    for (const char *p : {"ecm", "mii"})
        QTest::newRow(qPrintable(QStringLiteral("%1 quasi-newton standoff").arg(p)))
            << QString::fromLatin1(p) << int(SolverKind::QuasiNewton) << 2000.0;
}

void TestSimulation::policiesRespectTurnLimitAndStandoff()
{
    QFETCH(QString, policy);
    QFETCH(int, solver);
    QFETCH(double, standoffM);
    Scenario s = test::paperScenario();
    s.policy.name = policy.toStdString();
    s.policy.solver = static_cast<SolverKind>(solver);
    s.policy.standoffM = standoffM;
    s.time.durationS = 300.0;
    // Start the UAVs near the target, so that the standoff is active for part of the run.
    s.receivers[0].positionM = {2000.0, 46000.0};
    s.receivers[1].positionM = {-3000.0, 52000.0};
    Simulation sim(s, 1);
    int constrainedSteps = 0;
    while (!sim.finished()) {
        const PolicyContext context = nextContext(sim);
        const std::vector<ReceiverKinematics> before = sim.receivers();
        sim.step();
        for (int i = 0; i < context.receiverCount(); ++i) {
            const double turn = wrapAngle(sim.receivers()[i].headingRad - before[i].headingRad);
            QVERIFY(std::abs(turn) <= before[i].maxTurnRad + 1e-9);
            if (standoffM > 0.0 && policy != QLatin1String("random") && !context.feasibleIntervals(i).empty()) {
                const double distance = (sim.receivers()[i].positionM - positionOf(context.targets[0].x)).norm();
                QVERIFY2(distance >= standoffM - 1e-6,
                         qPrintable(QStringLiteral("step %1 receiver %2: %3 m").arg(sim.currentStep()).arg(i).arg(distance)));
                if (distance < standoffM + 500.0)
                    ++constrainedSteps;
            }
        }
    }
    QCOMPARE(sim.counters().invalidHeadings, std::int64_t(0));
    if (standoffM > 0.0 && policy != QLatin1String("random"))
        QVERIFY2(constrainedSteps > 0, "the standoff never mattered: the test would prove nothing");
}

void TestSimulation::fixedSensorsDoNotMove()
{
    Scenario s = test::paperScenario();
    s.policy.name = "fixed";
    s.time.durationS = 20.0;
    Simulation sim(s);
    while (!sim.finished()) {
        const StepRecord &r = sim.step();
        for (int i = 0; i < 2; ++i) {
            QCOMPARE(r.platforms[1 + i].positionM, s.receivers[i].positionM);
            QCOMPARE(r.platforms[1 + i].velocityMps, Vec2(Vec2::Zero()));
            QCOMPARE(*r.platforms[1 + i].headingDeg, s.receivers[i].headingDeg);
        }
    }
}

void TestSimulation::noiseFreeMeasurementsAreExact()
{
    // Without noise the recorded measurement is h(x_true) itself: check against eq. (1) directly.
    Scenario s = test::paperScenario();
    s.measurement.noise = false;
    s.time.durationS = 10.0;
    Simulation sim(s, 0, "random");
    while (!sim.finished()) {
        const StepRecord &r = sim.step();
        const Vec2 p = positionOf(r.tracks[0].truth);
        for (int i = 0; i < 2; ++i) {
            const double expected = (p.norm() + (p - r.platforms[1 + i].positionM).norm()) / kSpeedOfLightMps;
            QVERIFY(std::abs(r.measurements[i].delayS - expected) <= 1e-15 * expected);
        }
    }
}

void TestSimulation::miaReachesTheMiiGridOnThePaperScenario()
{
    // MODEL.md 7.3: MIA's headings reach >= 0.98 of the brute-force MII grid's det Phi.
    Scenario s = test::paperScenario();
    Scenario gridScenario = s;
    gridScenario.policy.name = "mii";
    gridScenario.policy.solver = SolverKind::Grid;
    auto grid = makePolicy("mii", PolicySetup{gridScenario, 0});
    Simulation sim(s, 0, "mia");
    auto mia = makePolicy("mia", PolicySetup{s, 0});
    double worst = 1.0;
    int worstStep = 0;
    while (!sim.finished()) {
        const PolicyContext context = nextContext(sim);
        const std::vector<char> prior = miiPriorForms(context);
        const double miaLogDet = miiCost(context, mia->decide(context).headingsRad, prior);
        const double gridLogDet = miiCost(context, grid->decide(context).headingsRad, prior);
        const double ratio = std::exp(miaLogDet - gridLogDet);
        if (ratio < worst) {
            worst = ratio;
            worstStep = sim.currentStep() + 1;
        }
        sim.step();
    }
    QVERIFY2(worst >= 0.98, qPrintable(QStringLiteral("det Phi ratio %1 at step %2").arg(worst).arg(worstStep)));
}

void TestSimulation::paperQualitativeResultWithStandoff()
{
    // Paper Sec. IV-B on the 2 km standoff scenario, with paired seeds: ECM, MII and MIA beat
    // random headings on position RMSE, and fixed sensors are far worse than all of them.
    Scenario s = test::paperScenario();
    s.policy.standoffM = 2000.0;
    const int runs = 4;
    auto rmse = [&](const std::string &policy) {
        double sumSquares = 0.0;
        int count = 0;
        for (int run = 0; run < runs; ++run) {
            Simulation sim(s, static_cast<std::uint64_t>(run), policy);
            while (!sim.finished()) {
                const double e = sim.step().tracks[0].positionErrorM;
                sumSquares += e * e;
                ++count;
            }
        }
        return std::sqrt(sumSquares / count);
    };
    const double random = rmse("random");
    const double fixed = rmse("fixed");
    qInfo("position RMSE over %d paired runs: random %.1f m, fixed %.1f m", runs, random, fixed);
    double worstOptimising = 0.0;
    for (const std::string policy : {"ecm", "mii", "mia"}) {
        const double e = rmse(policy);
        qInfo("  %s %.1f m", policy.c_str(), e);
        QVERIFY2(e < random, qPrintable(QStringLiteral("%1: %2 m, random %3 m").arg(policy.c_str()).arg(e).arg(random)));
        worstOptimising = std::max(worstOptimising, e);
    }
    QVERIFY2(fixed > 2.0 * worstOptimising, qPrintable(QStringLiteral("fixed %1 m").arg(fixed)));
}

// The run summary and the simulation's counters use the same test (they once disagreed on NaN).
void TestSimulation::aLostTrackIsOneNotWithinTheThreshold()
{
    QVERIFY(!trackLost(4999.0, 5000.0));
    QVERIFY(!trackLost(5000.0, 5000.0)); // "exceeds": the threshold itself is still tracking
    QVERIFY(trackLost(5000.5, 5000.0));
    QVERIFY(trackLost(std::numeric_limits<double>::infinity(), 5000.0));
    QVERIFY(trackLost(std::numeric_limits<double>::quiet_NaN(), 5000.0));
}

QTEST_GUILESS_MAIN(TestSimulation)
#include "tst_simulation.moc"
