// Monte Carlo studies against FORMATS.md "Monte Carlo output" and "Determinism": the figures
// against runs simulated independently, the pairing of runs across policies, the files,
// byte-identical files whatever the thread count, cancellation, and the folder a study replaces.
// (The statistics: tst_montecarlostats; shards and merge: tst_montecarlomerge.)
#include "MonteCarloTestSupport.h"
#include "OutputFiles.h"
#include "TestSupport.h"
#include "output/MonteCarloWriter.h"
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioIo.h"
#include "sim/MonteCarlo.h"
#include "sim/MonteCarloStatistics.h"
#include "sim/Simulation.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

using namespace msts;

namespace {

using msts::test::lines;
using msts::test::readAll;
using msts::test::shortScenario;
using msts::test::study;
using msts::test::withoutColumn;
using msts::test::writeStudy;

// The per-step figures of runs simulated one by one, outside the study runner.
struct Independent {
    std::vector<std::vector<double>> positionSquared, velocitySquared, nees, pcrlbSquared; // [run][step - 1]
    std::vector<bool> diverged;
};

Independent simulateIndependently(const Scenario &s, const std::string &policy, int runs)
{
    Independent out;
    for (int r = 0; r < runs; ++r) {
        Simulation sim(s, static_cast<std::uint64_t>(r), policy);
        std::vector<double> p, v, n, c;
        while (!sim.finished()) {
            const TrackRecord &track = sim.step().tracks.front();
            p.push_back(track.positionErrorM * track.positionErrorM);
            v.push_back(track.velocityErrorMps * track.velocityErrorMps);
            n.push_back(track.nees);
            c.push_back(track.pcrlbPositionM * track.pcrlbPositionM);
        }
        out.positionSquared.push_back(p);
        out.velocitySquared.push_back(v);
        out.nees.push_back(n);
        out.pcrlbSquared.push_back(c);
        out.diverged.push_back(sim.counters().diverged.front() != 0);
    }
    return out;
}

} // namespace

class TestMonteCarlo : public QObject {
    Q_OBJECT

private slots:
    void runsArePairedAcrossPolicies();
    void figuresMatchIndependentRuns();
    void pcrlbAverageOverBlocks();
    void neesStepsInBandIsBarShalomsTest();
    void floorsMakeTheFilterConsistent();
    void filesFollowFormats();
    void singleRunHasNoInterval();
    void threadCountDoesNotChangeTheBytes();
    void cancelStopsPromptly();
    void refusesToReplaceAnUnrelatedFolder();
};

void TestMonteCarlo::runsArePairedAcrossPolicies()
{
    const Scenario s = shortScenario(20.0);
    std::mutex mutex;
    std::map<std::pair<int, std::int64_t>, std::vector<Vec4>> truth; // (policy, run) -> truth per step
    MonteCarloOptions options;
    options.runs = 4;
    options.policies = {"mia", "random", "fixed"};
    options.threads = 3;
    options.onStep = [&](int policy, std::int64_t run, const StepRecord &record) {
        const std::lock_guard<std::mutex> lock(mutex);
        truth[{policy, run}].push_back(record.tracks.front().truth);
    };
    const MonteCarloOutcome outcome = runMonteCarlo(s, options);
    QVERIFY(outcome.ok);
    QCOMPARE(truth.size(), std::size_t(12));
    const auto of = [&truth](int policy, std::int64_t run) -> const std::vector<Vec4> & {
        return truth[std::make_pair(policy, run)];
    };
    for (std::int64_t r = 0; r < 4; ++r) {
        QCOMPARE(of(0, r).size(), std::size_t(20));
        // Run r of every policy: the same truth, step by step, to the bit.
        QVERIFY(of(0, r) == of(1, r));
        QVERIFY(of(0, r) == of(2, r));
        // ... and the truth of Simulation(scenario, r, policy).
        Simulation sim(s, static_cast<std::uint64_t>(r), "fixed");
        for (int k = 0; k < 20; ++k)
            QVERIFY(sim.step().tracks.front().truth == of(2, r)[k]);
        for (std::int64_t other = 0; other < r; ++other)
            QVERIFY(of(0, r).back() != of(0, other).back());
    }
    // The policies differ in what they make of it: MIA's errors are not the fixed sensors'.
    QVERIFY(outcome.data.runValues[outcome.data.runIndex(0, 0, 0)].positionMeanSquare
            != outcome.data.runValues[outcome.data.runIndex(2, 0, 0)].positionMeanSquare);
}

void TestMonteCarlo::figuresMatchIndependentRuns()
{
    const Scenario s = shortScenario(30.0);
    const int runs = 5;
    const int K = 30;
    const MonteCarloOutcome outcome = study(s, runs, {"mia", "fixed"}, 2);
    QVERIFY(outcome.ok);
    const MonteCarloSummary summary = summarizeMonteCarlo(outcome.data);
    QCOMPARE(summary.rows.size(), std::size_t(2));
    std::vector<std::vector<double>> perRunRmse(2); // per policy, per run: sqrt(MSE_r)
    for (int p = 0; p < 2; ++p) {
        const std::string policy = p == 0 ? "mia" : "fixed";
        const Independent ind = simulateIndependently(s, policy, runs);
        // Per run: mean squared errors over the steps; over all: their mean.
        std::vector<double> positionMs, velocityMs, positionRmse;
        double neesSum = 0.0;
        int diverged = 0;
        for (int r = 0; r < runs; ++r) {
            double sp = 0.0, sv = 0.0, sn = 0.0;
            for (int k = 0; k < K; ++k) {
                sp += ind.positionSquared[r][k];
                sv += ind.velocitySquared[r][k];
                sn += ind.nees[r][k];
            }
            positionMs.push_back(sp / K);
            velocityMs.push_back(sv / K);
            positionRmse.push_back(std::sqrt(sp / K));
            perRunRmse[p].push_back(std::sqrt(sp / K));
            neesSum += sn;
            diverged += ind.diverged[r] ? 1 : 0;
        }
        double meanMs = 0.0, meanVs = 0.0;
        for (int r = 0; r < runs; ++r) {
            meanMs += positionMs[r] / runs;
            meanVs += velocityMs[r] / runs;
        }
        double ss = 0.0;
        for (double m : positionMs)
            ss += (m - meanMs) * (m - meanMs);
        const double half = 2.7764451051977987 * std::sqrt(ss / (runs - 1)) / std::sqrt(double(runs)); // t(0.975, 4)
        std::sort(positionRmse.begin(), positionRmse.end());
        // 5 values: median x_(2); p95 at h = 4 * 0.95 = 3.8.
        const double p95 = positionRmse[3] + 0.8 * (positionRmse[4] - positionRmse[3]);

        const MonteCarloSummaryRow &row = summary.rows[p];
        QCOMPARE(row.policy, policy);
        QCOMPARE(row.target, std::string("Target"));
        QCOMPARE(row.runs, std::int64_t(runs));
        VERIFY_CLOSE(row.positionRmseM, std::sqrt(meanMs), 1e-12);
        VERIFY_CLOSE(row.velocityRmseMps, std::sqrt(meanVs), 1e-12);
        VERIFY_CLOSE(row.positionRmseLowM, std::sqrt(std::max(0.0, meanMs - half)), 1e-9);
        VERIFY_CLOSE(row.positionRmseHighM, std::sqrt(meanMs + half), 1e-9);
        VERIFY_CLOSE(row.positionMedianM, positionRmse[2], 1e-12);
        VERIFY_CLOSE(row.positionP95M, p95, 1e-12);
        VERIFY_CLOSE(row.meanNees, neesSum / (runs * K), 1e-12);
        QCOMPARE(row.diverged, std::int64_t(diverged));
        const NeesBand band = neesBand95(runs * K);
        QCOMPARE(row.neesBandLow, band.low);
        QCOMPARE(row.neesBandHigh, band.high);
        QVERIFY(row.meanComputeUs >= 0.0);
        // Per step: RMSE over the runs.
        for (int k = 1; k <= K; ++k) {
            double sp = 0.0, sv = 0.0, sn = 0.0;
            for (int r = 0; r < runs; ++r) {
                sp += ind.positionSquared[r][k - 1];
                sv += ind.velocitySquared[r][k - 1];
                sn += ind.nees[r][k - 1];
            }
            const MonteCarloStepRow &step = summary.steps[outcome.data.sumIndex(p, 0, k)];
            VERIFY_CLOSE(step.positionRmseM, std::sqrt(sp / runs), 1e-12);
            VERIFY_CLOSE(step.velocityRmseMps, std::sqrt(sv / runs), 1e-12);
            VERIFY_CLOSE(step.meanNees, sn / runs, 1e-12);
        }
    }
    // paired.csv: fixed against mia, run by run.
    QCOMPARE(summary.paired.size(), std::size_t(1));
    const MonteCarloPairedRow &paired = summary.paired.front();
    QCOMPARE(paired.policy, std::string("fixed"));
    QCOMPARE(paired.reference, std::string("mia"));
    QCOMPARE(paired.runs, std::int64_t(runs));
    double meanDifference = 0.0;
    std::int64_t better = 0;
    for (int r = 0; r < runs; ++r) {
        meanDifference += (perRunRmse[1][r] - perRunRmse[0][r]) / runs;
        better += perRunRmse[1][r] < perRunRmse[0][r];
    }
    double ss = 0.0;
    for (int r = 0; r < runs; ++r)
        ss += std::pow(perRunRmse[1][r] - perRunRmse[0][r] - meanDifference, 2);
    const double half = 2.7764451051977987 * std::sqrt(ss / (runs - 1)) / std::sqrt(double(runs)); // t(0.975, 4)
    VERIFY_CLOSE(paired.positionRmseDifferenceM.mean, meanDifference, 1e-12);
    VERIFY_CLOSE(paired.positionRmseDifferenceM.low, meanDifference - half, 1e-9);
    VERIFY_CLOSE(paired.positionRmseDifferenceM.high, meanDifference + half, 1e-9);
    QCOMPARE(paired.runsBetter, better);
    VERIFY_CLOSE(paired.positionRmseRatio, summary.rows[1].positionRmseM / summary.rows[0].positionRmseM, 1e-15);
}

void TestMonteCarlo::pcrlbAverageOverBlocks()
{
    // 70 runs: blocks [0, 64) and [64, 70). per_step's pcrlb_pos_m = sqrt of the mean over runs
    // of pcrlbPositionM^2, summed block by block: exactly, as formed here from the runs.
    const Scenario s = shortScenario(15.0);
    const int runs = 70;
    const MonteCarloOutcome outcome = study(s, runs, {"random"}, 2);
    QVERIFY(outcome.ok);
    const MonteCarloSummary summary = summarizeMonteCarlo(outcome.data);
    const Independent ind = simulateIndependently(s, "random", runs);
    for (int k = 1; k <= 15; ++k) {
        double block0 = 0.0, block1 = 0.0;
        for (int r = 0; r < 64; ++r)
            block0 += ind.pcrlbSquared[r][k - 1];
        for (int r = 64; r < runs; ++r)
            block1 += ind.pcrlbSquared[r][k - 1];
        const double expected = std::sqrt((0.0 + block0 + block1) / runs);
        QCOMPARE(summary.steps[outcome.data.sumIndex(0, 0, k)].pcrlbPositionM, expected);
        // The bound varies from run to run (the random headings), so it is a real average.
        QVERIFY(ind.pcrlbSquared[0][k - 1] != ind.pcrlbSquared[1][k - 1] || k == 1);
    }
}

void TestMonteCarlo::neesStepsInBandIsBarShalomsTest()
{
    // 5 runs, so each step's mean NEES is chi-square with 20 degrees of freedom over 5 for a
    // consistent filter: the band is [9.59078, 34.1696] / 5 (chi-square tables, 0.025 and 0.975).
    MonteCarloData data;
    data.reset(5, 6, {"ecm"}, {"A", "B"});
    const double low = 9.59078 / 5.0, high = 34.1696 / 5.0;
    const double meansA[] = {low - 1e-3, low + 1e-3, 4.0, high - 1e-3, high + 1e-3, std::nan("")};
    const double meansB[] = {4.0, 4.0, 4.0, 4.0, 4.0, 4.0};
    for (int k = 1; k <= 6; ++k) {
        data.totals[data.sumIndex(0, 0, k)].nees = 5.0 * meansA[k - 1];
        data.totals[data.sumIndex(0, 1, k)].nees = 5.0 * meansB[k - 1];
    }
    const MonteCarloSummary summary = summarizeMonteCarlo(data);
    QCOMPARE(summary.rows[0].neesStepsInBand, 3.0 / 6.0); // the NaN step is outside
    QCOMPARE(summary.rows[1].neesStepsInBand, 1.0);
    for (const MonteCarloStepRow &step : summary.steps) {
        VERIFY_CLOSE(step.neesBandLow, low, 1e-5);
        VERIFY_CLOSE(step.neesBandHigh, high, 1e-5);
    }
    // The old band, for the 30 NEES values of a target taken as independent, is much narrower.
    QVERIFY(summary.rows[0].neesBandHigh - summary.rows[0].neesBandLow < 0.5 * (high - low));
}

// README's claim for scenarios/paper-2010-floors: modest accuracy floors bring MIA's mean NEES
// from the overconfident standoff scenario's (150 and more) to near 4 and pass Bar-Shalom's test on
// most steps, at the same position RMSE.
void TestMonteCarlo::floorsMakeTheFilterConsistent()
{
    const auto load = [](const char *name) {
        const ScenarioLoadResult r = loadScenarioFile(std::string(MSTS_SOURCE_DIR "/scenarios/") + name, policyNames());
        return r.ok() ? *r.scenario : Scenario{};
    };
    const Scenario standoff = load("paper-2010-standoff.msts.json");
    const Scenario floors = load("paper-2010-floors.msts.json");
    QVERIFY(floors.measurement.floorDelayS > 0.0 && standoff.receivers.size() == 2);
    const MonteCarloOutcome withoutFloors = study(standoff, 16, {"mia"}, 2);
    const MonteCarloOutcome withFloors = study(floors, 16, {"mia"}, 2);
    QVERIFY(withoutFloors.ok && withFloors.ok);
    const MonteCarloSummaryRow before = summarizeMonteCarlo(withoutFloors.data).rows.front();
    const MonteCarloSummaryRow after = summarizeMonteCarlo(withFloors.data).rows.front();
    QVERIFY2(before.meanNees > 20.0, qPrintable(QString::number(before.meanNees)));
    QVERIFY2(after.meanNees > 3.0 && after.meanNees < 6.0, qPrintable(QString::number(after.meanNees)));
    QVERIFY2(after.neesStepsInBand > 0.6 && after.neesStepsInBand > before.neesStepsInBand + 0.2,
             qPrintable(QStringLiteral("%1 against %2").arg(after.neesStepsInBand).arg(before.neesStepsInBand)));
    QVERIFY2(std::abs(after.positionRmseM - before.positionRmseM) < 0.1 * before.positionRmseM,
             qPrintable(QStringLiteral("%1 m against %2 m").arg(after.positionRmseM).arg(before.positionRmseM)));
}

void TestMonteCarlo::filesFollowFormats()
{
    Scenario s = shortScenario(12.0);
    s.targets.front().name = "Target, \"A\""; // needs quoting
    const MonteCarloOutcome outcome = study(s, 3, {"mia", "random"}, 2);
    QVERIFY(outcome.ok);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("study"));
    QVERIFY(writeStudy(s, outcome, dir));
    QCOMPARE(QDir(parent.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
             QStringList{QStringLiteral("study")}); // no temporary folder left
    const QList<QByteArray> summary = lines(readAll(dir + "/summary.csv"));
    QCOMPARE(summary.size(), 3);
    QCOMPARE(summary[0],
             QByteArray("policy,target,runs,pos_rmse_m,pos_rmse_ci_low_m,pos_rmse_ci_high_m,vel_rmse_mps,"
                        "vel_rmse_ci_low_mps,vel_rmse_ci_high_mps,pos_median_m,pos_p95_m,diverged,mean_nees,"
                        "nees_band_low,nees_band_high,mean_compute_us,nees_steps_in_band"));
    QVERIFY(summary[1].startsWith("mia,\"Target, \"\"A\"\"\",3,"));
    QVERIFY(summary[2].startsWith("random,\"Target, \"\"A\"\"\",3,"));
    const QList<QByteArray> perStep = lines(readAll(dir + "/per_step.csv"));
    QCOMPARE(perStep.size(), 1 + 2 * 12);
    QCOMPARE(perStep[0],
             QByteArray("policy,target,step,time_s,pos_rmse_m,vel_rmse_mps,mean_nees,pcrlb_pos_m,nees_band_low,"
                        "nees_band_high"));
    QVERIFY(perStep[1].startsWith("mia,\"Target, \"\"A\"\"\",1,1,"));
    QVERIFY(perStep[12].startsWith("mia,\"Target, \"\"A\"\"\",12,12,"));
    QVERIFY(perStep[13].startsWith("random,\"Target, \"\"A\"\"\",1,1,"));
    QVERIFY(!readAll(dir + "/per_step.csv").contains('\r'));
    // Numbers in shortest round-trip form: the first RMSE reads back to the computed double.
    const MonteCarloSummary figures = summarizeMonteCarlo(outcome.data);
    const QList<QByteArray> cells = summary[1].split(',');
    QCOMPARE(cells[4].toDouble(), figures.rows[0].positionRmseM); // cells[1..2]: the quoted name
    QCOMPARE(cells[4], QByteArray::number(figures.rows[0].positionRmseM, 'g', QLocale::FloatingPointShortest));

    QFile runFile(dir + "/run.json");
    QVERIFY(runFile.open(QIODevice::ReadOnly));
    const QJsonObject run = QJsonDocument::fromJson(runFile.readAll()).object();
    QCOMPARE(run.value("format").toString(), QStringLiteral("msts-montecarlo"));
    QCOMPARE(run.value("runs").toInt(), 3);
    QCOMPARE(run.value("seed").toInt(), 1);
    QCOMPARE(run.value("program_version").toString(), QStringLiteral(MSTS_VERSION));
    QCOMPARE(run.value("policies").toArray().size(), 2);
    QCOMPARE(run.value("diverged").toArray().size(), 2);
    QVERIFY(run.value("diverged").toArray()[0].toObject().contains("diverged_runs"));
    QVERIFY(run.contains("wall_time_s"));
    QVERIFY(run.contains("threads"));
    QCOMPARE(run.value("scenario").toObject(), scenarioToJson(s));
}

void TestMonteCarlo::singleRunHasNoInterval()
{
    const Scenario s = shortScenario(5.0);
    const MonteCarloOutcome outcome = study(s, 1, {"fixed"}, 1);
    QVERIFY(outcome.ok);
    const std::string csv = monteCarloSummaryCsv(summarizeMonteCarlo(outcome.data));
    const QList<QByteArray> rows = lines(QByteArray::fromStdString(csv));
    QCOMPARE(rows.size(), 2);
    const QList<QByteArray> cells = rows[1].split(',');
    QCOMPARE(cells.size(), 17);
    QVERIFY(!cells[3].isEmpty());
    QVERIFY(cells[4].isEmpty() && cells[5].isEmpty()); // no interval from one run
    QVERIFY(cells[7].isEmpty() && cells[8].isEmpty());
    QCOMPARE(cells[9], cells[3]); // the median of one run's RMSE is that RMSE
    QCOMPARE(cells[10], cells[3]);
}

void TestMonteCarlo::threadCountDoesNotChangeTheBytes()
{
    // 130 runs: three blocks, the last of 2 runs.
    const Scenario s = shortScenario(25.0);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    QByteArray summary1, perStep1;
    MonteCarloData data1;
    for (int threads : {1, 2, 3}) {
        const MonteCarloOutcome outcome = study(s, 130, {"mia", "random"}, threads);
        QVERIFY(outcome.ok);
        QCOMPARE(outcome.threads, threads);
        const QString dir = parent.filePath(QStringLiteral("threads-%1").arg(threads));
        QVERIFY(writeStudy(s, outcome, dir));
        const QByteArray summary = withoutColumn(readAll(dir + "/summary.csv"), "mean_compute_us");
        const QByteArray perStep = readAll(dir + "/per_step.csv");
        QVERIFY(perStep.size() > 1000);
        if (threads == 1) {
            summary1 = summary;
            perStep1 = perStep;
            data1 = outcome.data;
            continue;
        }
        QCOMPARE(summary, summary1);
        QCOMPARE(perStep, perStep1);
        // The raw sums too, to the bit.
        QCOMPARE(outcome.data.blocksAdded, 3);
        QCOMPARE(outcome.data.totals.size(), data1.totals.size());
        for (std::size_t i = 0; i < data1.totals.size(); ++i) {
            QCOMPARE(outcome.data.totals[i].positionSquared, data1.totals[i].positionSquared);
            QCOMPARE(outcome.data.totals[i].velocitySquared, data1.totals[i].velocitySquared);
            QCOMPARE(outcome.data.totals[i].nees, data1.totals[i].nees);
            QCOMPARE(outcome.data.totals[i].pcrlbSquared, data1.totals[i].pcrlbSquared);
        }
        QVERIFY(outcome.data.blockSums.empty()); // a whole study keeps no block sums
    }
}

void TestMonteCarlo::cancelStopsPromptly()
{
    const Scenario s = shortScenario(1500.0);
    std::atomic<bool> cancel{false};
    MonteCarloOptions options;
    options.runs = 100000;
    options.policies = {"mia"};
    options.threads = 2;
    options.cancel = &cancel;
    std::chrono::steady_clock::time_point cancelledAt;
    std::thread stopper([&cancel, &cancelledAt] {
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        cancelledAt = std::chrono::steady_clock::now();
        cancel = true;
    });
    const MonteCarloOutcome outcome = runMonteCarlo(s, options);
    const auto returned = std::chrono::steady_clock::now();
    stopper.join();
    const double stopS = std::chrono::duration<double>(returned - cancelledAt).count();
    QVERIFY(!outcome.ok);
    QVERIFY(outcome.cancelled);
    QVERIFY2(stopS < 1.0, qPrintable(QStringLiteral("returned %1 s after the cancel").arg(stopS)));
}

void TestMonteCarlo::refusesToReplaceAnUnrelatedFolder()
{
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = parent.filePath(QStringLiteral("precious"));
    QVERIFY(QDir().mkpath(dir));
    QFile keep(dir + "/thesis.tex");
    QVERIFY(keep.open(QIODevice::WriteOnly));
    keep.write("keep me");
    keep.close();
    std::string error;
    QVERIFY(!checkMonteCarloTarget(dir.toStdString(), error));
    QVERIFY(QString::fromStdString(error).contains(dir));
    const Scenario s = shortScenario(3.0);
    const MonteCarloOutcome outcome = study(s, 2, {"fixed"}, 1);
    QTest::ignoreMessage(QtWarningMsg, QRegularExpression(QStringLiteral("not replacing it")));
    QVERIFY(!writeStudy(s, outcome, dir));
    QCOMPARE(readAll(dir + "/thesis.tex"), QByteArray("keep me"));
    // An earlier study's folder is replaced.
    const QString studyDir = parent.filePath(QStringLiteral("study"));
    QVERIFY(writeStudy(s, outcome, studyDir));
    QVERIFY(checkMonteCarloTarget(studyDir.toStdString(), error));
    QVERIFY(writeStudy(s, outcome, studyDir));
    QCOMPARE(QDir(parent.path()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden),
             (QStringList{QStringLiteral("precious"), QStringLiteral("study")}));
}

QTEST_GUILESS_MAIN(TestMonteCarlo)
#include "tst_montecarlo.moc"
