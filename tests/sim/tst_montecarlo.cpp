// Monte Carlo studies against FORMATS.md "Monte Carlo output", "Reduction order" and
// "Determinism": the quantiles against tables, the interval and percentiles against hand
// computations, the figures against runs simulated independently, the pairing of runs across
// policies, byte-identical files whatever the thread count and the sharding, merge's checks, and
// cancellation.
#include "sim/MonteCarlo.h"
#include "output/MonteCarloMerge.h"
#include "sim/MonteCarloStatistics.h"
#include "output/MonteCarloWriter.h"
#include "OutputFiles.h"
#include "scenario/ScenarioIo.h"
#include "sim/Simulation.h"
#include "TestSupport.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>
#include <map>
#include <mutex>
#include <thread>

using namespace msts;

namespace {

using msts::test::readAll;
using msts::test::withoutLastColumn;

QList<QByteArray> lines(const QByteArray &csv)
{
    QList<QByteArray> out = csv.split('\n');
    if (!out.isEmpty() && out.back().isEmpty())
        out.pop_back();
    return out;
}

Scenario shortScenario(double durationS)
{
    Scenario s = test::paperScenario();
    s.time.durationS = durationS;
    return s;
}

// A whole study, or with a shard given, a shard (keeping its block sums).
MonteCarloOutcome study(const Scenario &s, std::int64_t runs, const std::vector<std::string> &policies, int threads,
                        std::optional<MonteCarloShard> shard = std::nullopt)
{
    MonteCarloOptions options;
    options.runs = runs;
    options.policies = policies;
    options.threads = threads;
    options.shard = shard.value_or(MonteCarloShard{});
    options.keepBlockSums = shard.has_value();
    return runMonteCarlo(s, options);
}

MonteCarloProvenance provenanceOf(const Scenario &s, const MonteCarloOutcome &outcome, MonteCarloShard shard = {})
{
    MonteCarloProvenance p;
    p.scenario = s;
    p.policies = outcome.data.policies;
    p.runs = outcome.data.runs;
    p.threads = outcome.threads;
    p.wallTimeS = outcome.wallTimeS;
    p.shard = shard;
    return p;
}

bool writeStudy(const Scenario &s, const MonteCarloOutcome &outcome, const QString &dir)
{
    std::string error;
    const bool ok = writeMonteCarloStudy(dir.toStdString(), outcome.data, summarizeMonteCarlo(outcome.data),
                                         provenanceOf(s, outcome), error);
    if (!ok)
        qWarning("%s", error.c_str());
    return ok;
}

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

bool close(double actual, double expected, double relative)
{
    return std::abs(actual - expected) <= relative * std::max(1.0, std::abs(expected));
}

#define VERIFY_CLOSE(actual, expected, relative)                                                                   \
    do {                                                                                                          \
        const double a_ = (actual), e_ = (expected);                                                              \
        QVERIFY2(close(a_, e_, relative), qPrintable(QStringLiteral("%1 != %2").arg(a_, 0, 'g', 17).arg(e_, 0, 'g', 17))); \
    } while (false)

} // namespace

class TestMonteCarlo : public QObject {
    Q_OBJECT

private slots:
    void studentTQuantileAgainstTables_data();
    void studentTQuantileAgainstTables();
    void chiSquareQuantileAgainstTables_data();
    void chiSquareQuantileAgainstTables();
    void chiSquareQuantileForManyDegrees();
    void incompleteFunctionsClosedForms();
    void neesBand();
    void percentilesInterpolateLinearly();
    void intervalHandComputed();
    void intervalLowerEndClamped();
    void blockOrderedSumFollowsTheBlocks();
    void shardBlocks();
    void runsArePairedAcrossPolicies();
    void figuresMatchIndependentRuns();
    void pcrlbAverageOverBlocks();
    void filesFollowFormats();
    void singleRunHasNoInterval();
    void threadCountDoesNotChangeTheBytes();
    void shardsMergeToTheSameBytes_data();
    void shardsMergeToTheSameBytes();
    void mergeRejectsShardsOfAnotherStudy();
    void mergeRejectsMissingAndRepeatedShards();
    void mergeRejectsImpossibleCounts_data();
    void mergeRejectsImpossibleCounts();
    void mergeRejectsImpossibleValues_data();
    void mergeRejectsImpossibleValues();
    void mergeAcceptsInfAndNanSums();
    void mergeOfAHugeShardCountStaysSmall();
    void cancelStopsPromptly();
    void refusesToReplaceAnUnrelatedFolder();
};

void TestMonteCarlo::studentTQuantileAgainstTables_data()
{
    QTest::addColumn<double>("p");
    QTest::addColumn<double>("dof");
    QTest::addColumn<double>("expected");
    // Student-t quantiles; printed tables give t(0.975, 1) = 12.706, t(0.975, 2) = 4.303,
    // t(0.975, 9) = 2.262, t(0.975, 99) = 1.984; the 15 digits here are mpmath 1.3's (30-digit
    // root of its regularized incomplete beta), which agree with those tables.
    QTest::newRow("t(0.975, 1)") << 0.975 << 1.0 << 12.7062047361747;
    QTest::newRow("t(0.975, 2)") << 0.975 << 2.0 << 4.30265272974946;
    QTest::newRow("t(0.975, 9)") << 0.975 << 9.0 << 2.26215716279820;
    QTest::newRow("t(0.975, 29)") << 0.975 << 29.0 << 2.04522964213270;
    QTest::newRow("t(0.975, 99)") << 0.975 << 99.0 << 1.98421695158642;
    QTest::newRow("t(0.95, 5)") << 0.95 << 5.0 << 2.01504837333302;
    QTest::newRow("t(0.995, 10)") << 0.995 << 10.0 << 3.16927267261695;
    QTest::newRow("t(0.025, 9)") << 0.025 << 9.0 << -2.26215716279820;
    QTest::newRow("t(0.5, 3)") << 0.5 << 3.0 << 0.0;
    QTest::newRow("t(0.975, 1e6) ~ z") << 0.975 << 1e6 << 1.95996635681411;
}

void TestMonteCarlo::studentTQuantileAgainstTables()
{
    QFETCH(double, p);
    QFETCH(double, dof);
    QFETCH(double, expected);
    const double q = studentTQuantile(p, dof);
    VERIFY_CLOSE(q, expected, 1e-9);
    if (p != 0.5)
        VERIFY_CLOSE(studentTCdf(q, dof), p, 1e-12);
}

void TestMonteCarlo::chiSquareQuantileAgainstTables_data()
{
    QTest::addColumn<double>("p");
    QTest::addColumn<double>("dof");
    QTest::addColumn<double>("expected");
    // Tables: chi2(0.95, 1) = 3.841, chi2(0.025, 4) = 0.484, chi2(0.975, 4) = 11.143,
    // chi2(0.99, 10) = 23.209, chi2(0.025, 100) = 74.222, chi2(0.975, 100) = 129.561; the digits
    // here are mpmath 1.3's (bisection on its 30-digit regularized incomplete gamma).
    QTest::newRow("chi2(0.95, 1)") << 0.95 << 1.0 << 3.84145882069412;
    QTest::newRow("chi2(0.025, 1)") << 0.025 << 1.0 << 0.000982069117175256;
    QTest::newRow("chi2(0.025, 4)") << 0.025 << 4.0 << 0.48441855708793;
    QTest::newRow("chi2(0.975, 4)") << 0.975 << 4.0 << 11.1432867818778;
    QTest::newRow("chi2(0.99, 10)") << 0.99 << 10.0 << 23.2092511589544;
    QTest::newRow("chi2(0.025, 100)") << 0.025 << 100.0 << 74.2219274749237;
    QTest::newRow("chi2(0.975, 100)") << 0.975 << 100.0 << 129.561197185837;
    QTest::newRow("chi2(0.025, 1000)") << 0.025 << 1000.0 << 914.257153799259;
    QTest::newRow("chi2(0.975, 1000)") << 0.975 << 1000.0 << 1089.53091277491;
}

void TestMonteCarlo::chiSquareQuantileAgainstTables()
{
    QFETCH(double, p);
    QFETCH(double, dof);
    QFETCH(double, expected);
    const double q = chiSquareQuantile(p, dof);
    QVERIFY2(std::abs(q - expected) <= 1e-9 * expected + 1e-14,
             qPrintable(QStringLiteral("%1 != %2").arg(q, 0, 'g', 17).arg(expected, 0, 'g', 17)));
    VERIFY_CLOSE(chiSquareCdf(q, dof), p, 1e-12);
}

void TestMonteCarlo::chiSquareQuantileForManyDegrees()
{
    // The NEES band of 1000 runs of 1500 steps: 4 * 1.5e6 degrees of freedom. For such dof the
    // Wilson-Hilferty cube is accurate to well below 1e-4 (its error is O(1/dof)); the exact
    // quantile must agree with it, and the CDF at it must be p.
    for (double dof : {6e3, 6e5, 6e6}) {
        for (double p : {0.025, 0.975}) {
            const double z = (p < 0.5 ? -1.0 : 1.0) * test::kNormalQuantile975;
            const double q = chiSquareQuantile(p, dof);
            QVERIFY2(std::abs(q - test::chiSquareQuantile(dof, z)) < 1e-3 * std::sqrt(dof),
                     qPrintable(QStringLiteral("dof %1 p %2: %3").arg(dof).arg(p).arg(q, 0, 'g', 17)));
            VERIFY_CLOSE(chiSquareCdf(q, dof), p, 1e-10);
        }
    }
}

void TestMonteCarlo::incompleteFunctionsClosedForms()
{
    // P(1, x) = 1 - e^-x; P(1/2, x) = erf(sqrt x); I_x(a, 1) = x^a; I_x(1, 1) = x;
    // I_0.3(2, 3) = sum_{j=2}^{4} C(4, j) 0.3^j 0.7^(4-j) = 0.2646 + 0.0756 + 0.0081 = 0.3483.
    for (double x : {0.01, 0.5, 2.0, 10.0, 40.0}) {
        VERIFY_CLOSE(regularizedGammaP(1.0, x), 1.0 - std::exp(-x), 1e-14);
        VERIFY_CLOSE(regularizedGammaP(0.5, x), std::erf(std::sqrt(x)), 1e-14);
    }
    for (double x : {0.0, 0.1, 0.5, 0.9, 1.0}) {
        VERIFY_CLOSE(regularizedIncompleteBeta(3.0, 1.0, x), x * x * x, 1e-14);
        VERIFY_CLOSE(regularizedIncompleteBeta(1.0, 1.0, x), x, 1e-14);
    }
    VERIFY_CLOSE(regularizedIncompleteBeta(2.0, 3.0, 0.3), 0.3483, 1e-14);
    // A large shape, where the prefactor goes through Stirling's series: P(a, a) -> 1/2 + 1/(3 sqrt(2 pi a)).
    const double a = 1e6;
    VERIFY_CLOSE(regularizedGammaP(a, a), 0.5 + 1.0 / (3.0 * std::sqrt(2.0 * std::numbers::pi * a)), 1e-9);
    QVERIFY(std::isnan(regularizedGammaP(-1.0, 1.0)));
    QVERIFY(std::isnan(studentTQuantile(1.0, 3.0)));
}

void TestMonteCarlo::neesBand()
{
    // One NEES value of 4 dof: the chi-square(4) quantiles themselves.
    const NeesBand one = neesBand95(1);
    VERIFY_CLOSE(one.low, 0.48441855708793, 1e-10);
    VERIFY_CLOSE(one.high, 11.1432867818778, 1e-10);
    // 25 values: chi2(0.025, 100) / 25 and chi2(0.975, 100) / 25 (tables: 74.2219, 129.5612).
    const NeesBand band = neesBand95(25);
    VERIFY_CLOSE(band.low, 74.2219274749237 / 25.0, 1e-10);
    VERIFY_CLOSE(band.high, 129.561197185837 / 25.0, 1e-10);
    // Many values: the band narrows around 4 as 4 +- 1.96 sqrt(8 / n).
    const std::int64_t n = 1000 * 1500;
    const NeesBand wide = neesBand95(n);
    QVERIFY(std::abs(wide.low - (4.0 - test::kNormalQuantile975 * std::sqrt(8.0 / n))) < 1e-4);
    QVERIFY(std::abs(wide.high - (4.0 + test::kNormalQuantile975 * std::sqrt(8.0 / n))) < 1e-4);
}

void TestMonteCarlo::percentilesInterpolateLinearly()
{
    // {1, 2, 3, 4}: median at h = 3 * 0.5 = 1.5 -> 2 + 0.5 (3 - 2) = 2.5;
    // p95 at h = 3 * 0.95 = 2.85 -> 3 + 0.85 (4 - 3) = 3.85.
    QCOMPARE(percentile({4.0, 1.0, 3.0, 2.0}, 0.5), 2.5);
    VERIFY_CLOSE(percentile({4.0, 1.0, 3.0, 2.0}, 0.95), 3.85, 1e-15);
    // {15, 20, 35, 40, 50}: median is x_(2) = 35; p95 at h = 4 * 0.95 = 3.8 -> 40 + 0.8 * 10 = 48.
    QCOMPARE(percentile({50.0, 15.0, 40.0, 20.0, 35.0}, 0.5), 35.0);
    VERIFY_CLOSE(percentile({50.0, 15.0, 40.0, 20.0, 35.0}, 0.95), 48.0, 1e-15);
    QCOMPARE(percentile({7.0}, 0.95), 7.0);
    QCOMPARE(percentile({1.0, 9.0}, 1.0), 9.0);
    QCOMPARE(percentile({1.0, 9.0}, 0.0), 1.0);
    QVERIFY(std::isnan(percentile({}, 0.5)));
}

void TestMonteCarlo::intervalHandComputed()
{
    // Three runs with per-run mean squared errors 100, 144, 196 (m^2):
    //   mean = 440 / 3 = 146.6667; deviations -46.667, -2.667, 49.333;
    //   s^2 = (2177.78 + 7.11 + 2433.78) / 2 = 2309.33, s = 48.0555; s / sqrt(3) = 27.7449;
    //   t(0.975, 2) = 4.302653, half width 119.3765;
    //   interval of the mean [27.2901, 266.0432]; square-rooted: RMSE 12.1106 in [5.2240, 16.3108].
    const MeanInterval mean = meanInterval95({100.0, 144.0, 196.0});
    QVERIFY(mean.hasInterval);
    VERIFY_CLOSE(mean.mean, 146.666666666667, 1e-12);
    VERIFY_CLOSE(mean.standardDeviation, 48.0555234425069, 1e-12);
    VERIFY_CLOSE(mean.low, 27.2901286252331, 1e-10);
    VERIFY_CLOSE(mean.high, 266.043204708100, 1e-10);
    const RmseInterval rmse = rmseInterval95({100.0, 144.0, 196.0});
    VERIFY_CLOSE(rmse.rmse, 12.1106014163900, 1e-12);
    VERIFY_CLOSE(rmse.low, 5.22399546565970, 1e-10);
    VERIFY_CLOSE(rmse.high, 16.3108309018302, 1e-10);
}

void TestMonteCarlo::intervalLowerEndClamped()
{
    // {1, 100, 1}: mean 34, s = 57.1577, half width 4.302653 * 57.1577 / sqrt(3) = 141.9875:
    // the mean's interval [-107.99, 175.99] -> the RMSE's [0, 13.2660].
    const RmseInterval rmse = rmseInterval95({1.0, 100.0, 1.0});
    QCOMPARE(rmse.low, 0.0);
    VERIFY_CLOSE(rmse.high, 13.2660295522712, 1e-10);
    VERIFY_CLOSE(rmse.rmse, std::sqrt(34.0), 1e-15);
}

void TestMonteCarlo::blockOrderedSumFollowsTheBlocks()
{
    // Values whose sum depends on the order: 1e16 and 63 zeros, then 66 ones. In sequence every
    // one is lost to rounding (1e16 + 1 rounds back to 1e16); summed per block of 64, the ones
    // make 64 and 2 first, which survive: 1e16 + 64 + 2. The expected value is formed here block
    // by block, explicitly.
    std::vector<double> values(130, 1.0);
    for (int r = 0; r < 64; ++r)
        values[r] = r == 0 ? 1e16 : 0.0;
    double expected = 0.0;
    for (std::size_t begin : {0u, 64u, 128u}) {
        double block = 0.0;
        for (std::size_t r = begin; r < std::min<std::size_t>(begin + 64, values.size()); ++r)
            block += values[r];
        expected += block;
    }
    double sequential = 0.0;
    for (double v : values)
        sequential += v;
    QVERIFY(expected != sequential); // the test can tell the orders apart
    QCOMPARE(sequential, 1e16);
    QCOMPARE(expected, 1e16 + 66.0);
    QCOMPARE(blockOrderedSum(values), expected);
    QCOMPARE(blockOrderedSum({}), 0.0);
    QCOMPARE(blockOrderedSum({2.5}), 2.5);
}

void TestMonteCarlo::shardBlocks()
{
    // 130 runs: blocks [0, 64), [64, 128), [128, 130).
    QCOMPARE(monteCarloBlockCount(130), 3);
    QCOMPARE(monteCarloBlockCount(128), 2);
    QCOMPARE(monteCarloBlockEnd(2, 130), std::int64_t(130));
    QCOMPARE(monteCarloShardBlocks(130, {0, 1}), (std::vector<int>{0, 1, 2}));
    QCOMPARE(monteCarloShardBlocks(130, {0, 2}), (std::vector<int>{0, 2}));
    QCOMPARE(monteCarloShardBlocks(130, {1, 2}), (std::vector<int>{1}));
    QCOMPARE(monteCarloShardBlocks(130, {3, 4}), std::vector<int>{});
    QCOMPARE(monteCarloShardBlocks(130, {4, 4}), std::vector<int>{});
}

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
                        "nees_band_low,nees_band_high,mean_compute_us"));
    QVERIFY(summary[1].startsWith("mia,\"Target, \"\"A\"\"\",3,"));
    QVERIFY(summary[2].startsWith("random,\"Target, \"\"A\"\"\",3,"));
    const QList<QByteArray> perStep = lines(readAll(dir + "/per_step.csv"));
    QCOMPARE(perStep.size(), 1 + 2 * 12);
    QCOMPARE(perStep[0], QByteArray("policy,target,step,time_s,pos_rmse_m,vel_rmse_mps,mean_nees,pcrlb_pos_m"));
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
    QCOMPARE(cells.size(), 16);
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
        const QByteArray summary = withoutLastColumn(readAll(dir + "/summary.csv"));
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

void TestMonteCarlo::shardsMergeToTheSameBytes_data()
{
    QTest::addColumn<int>("shards");
    QTest::newRow("2 shards") << 2;
    QTest::newRow("3 shards") << 3;
    QTest::newRow("4 shards (one empty)") << 4;
}

void TestMonteCarlo::shardsMergeToTheSameBytes()
{
    QFETCH(int, shards);
    const Scenario s = shortScenario(25.0);
    const std::vector<std::string> policies{"mia", "random", "fixed"};
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const MonteCarloOutcome whole = study(s, 130, policies, 2);
    QVERIFY(whole.ok);
    const QString wholeDir = parent.filePath(QStringLiteral("whole"));
    QVERIFY(writeStudy(s, whole, wholeDir));

    MonteCarloMerger merger;
    for (int i = shards - 1; i >= 0; --i) { // in any order
        const MonteCarloShard shard{i, shards};
        const MonteCarloOutcome part = study(s, 130, policies, 2, shard);
        QVERIFY(part.ok);
        const QString dir = parent.filePath(QStringLiteral("shard-%1").arg(i));
        std::string error;
        QVERIFY2(writeMonteCarloShard(dir.toStdString(), part.data, provenanceOf(s, part, shard), error), error.c_str());
        QVERIFY(QFile::exists(dir + "/blocks.csv"));
        QVERIFY(QFile::exists(dir + "/runs.csv"));
        QVERIFY(!QFile::exists(dir + "/summary.csv"));
        QVERIFY2(merger.add(dir.toStdString()), merger.errorString().c_str());
    }
    QVERIFY2(merger.finish(), merger.errorString().c_str());
    const QString mergedDir = parent.filePath(QStringLiteral("merged"));
    std::string error;
    QVERIFY2(writeMonteCarloStudy(mergedDir.toStdString(), merger.data(), summarizeMonteCarlo(merger.data()),
                                  merger.provenance(), error),
             error.c_str());

    QCOMPARE(readAll(mergedDir + "/per_step.csv"), readAll(wholeDir + "/per_step.csv"));
    QCOMPARE(withoutLastColumn(readAll(mergedDir + "/summary.csv")), withoutLastColumn(readAll(wholeDir + "/summary.csv")));
    QCOMPARE(lines(readAll(mergedDir + "/summary.csv")).size(), 4);
    QFile runFile(mergedDir + "/run.json");
    QVERIFY(runFile.open(QIODevice::ReadOnly));
    const QJsonObject run = QJsonDocument::fromJson(runFile.readAll()).object();
    QCOMPARE(run.value("merged_from").toArray().size(), shards);
    QCOMPARE(run.value("scenario").toObject(), scenarioToJson(s));
}

void TestMonteCarlo::mergeRejectsShardsOfAnotherStudy()
{
    const Scenario s = shortScenario(10.0);
    Scenario other = s;
    other.seed = 2;
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString a = parent.filePath(QStringLiteral("a"));
    const QString b = parent.filePath(QStringLiteral("b"));
    const QString c = parent.filePath(QStringLiteral("c"));
    std::string error;
    const MonteCarloOutcome partA = study(s, 70, {"fixed"}, 1, MonteCarloShard{0, 2});
    const MonteCarloOutcome partB = study(other, 70, {"fixed"}, 1, MonteCarloShard{1, 2});
    const MonteCarloOutcome partC = study(s, 70, {"random"}, 1, MonteCarloShard{1, 2});
    QVERIFY(writeMonteCarloShard(a.toStdString(), partA.data, provenanceOf(s, partA, {0, 2}), error));
    QVERIFY(writeMonteCarloShard(b.toStdString(), partB.data, provenanceOf(other, partB, {1, 2}), error));
    QVERIFY(writeMonteCarloShard(c.toStdString(), partC.data, provenanceOf(s, partC, {1, 2}), error));
    {
        MonteCarloMerger merger;
        QVERIFY(merger.add(a.toStdString()));
        QVERIFY(!merger.add(b.toStdString()));
        QVERIFY2(QString::fromStdString(merger.errorString()).startsWith(b), merger.errorString().c_str());
    }
    {
        MonteCarloMerger merger;
        QVERIFY(merger.add(a.toStdString()));
        QVERIFY(!merger.add(c.toStdString()));
        QVERIFY2(QString::fromStdString(merger.errorString()).contains(c)
                     && QString::fromStdString(merger.errorString()).contains("policies"),
                 merger.errorString().c_str());
    }
    {
        // A study folder is not a shard; a damaged blocks.csv is named with its line.
        const MonteCarloOutcome whole = study(s, 3, {"fixed"}, 1);
        const QString d = parent.filePath(QStringLiteral("whole"));
        QVERIFY(writeStudy(s, whole, d));
        MonteCarloMerger merger;
        QVERIFY(!merger.add(d.toStdString()));
        QVERIFY(QString::fromStdString(merger.errorString()).contains(d));
    }
    {
        // A damaged blocks.csv is named with its line.
        const QString a1 = parent.filePath(QStringLiteral("a1"));
        const MonteCarloOutcome partA1 = study(s, 70, {"fixed"}, 1, MonteCarloShard{1, 2});
        QVERIFY(writeMonteCarloShard(a1.toStdString(), partA1.data, provenanceOf(s, partA1, {1, 2}), error));
        {
            MonteCarloMerger merger; // intact, the two shards merge
            QVERIFY(merger.add(a.toStdString()));
            QVERIFY(merger.add(a1.toStdString()));
            QVERIFY2(merger.finish(), merger.errorString().c_str());
        }
        QByteArray blocks = readAll(a + "/blocks.csv");
        QVERIFY(blocks.contains("\n0,fixed,Target,3,"));
        blocks.replace("\n0,fixed,Target,3,", "\n0,fixed,Target,4,");
        QFile f(a + "/blocks.csv");
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(blocks);
        f.close();
        MonteCarloMerger merger;
        QVERIFY(merger.add(a.toStdString()));
        QVERIFY(merger.add(a1.toStdString()));
        QVERIFY(!merger.finish());
        QVERIFY2(QString::fromStdString(merger.errorString()).contains("blocks.csv:4:"), merger.errorString().c_str());
    }
    {
        // A truncated runs.csv.
        QByteArray runs = readAll(a + "/runs.csv");
        QFile f(a + "/runs.csv");
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write(runs.left(runs.size() / 2));
        f.close();
        MonteCarloMerger merger;
        QVERIFY(!merger.add(a.toStdString()));
        QVERIFY2(QString::fromStdString(merger.errorString()).contains("runs.csv:"), merger.errorString().c_str());
    }
}

void TestMonteCarlo::mergeRejectsMissingAndRepeatedShards()
{
    const Scenario s = shortScenario(10.0);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    std::string error;
    const QString a = parent.filePath(QStringLiteral("a"));
    const QString a2 = parent.filePath(QStringLiteral("a2"));
    const MonteCarloOutcome part = study(s, 70, {"fixed"}, 1, MonteCarloShard{0, 3});
    QVERIFY(writeMonteCarloShard(a.toStdString(), part.data, provenanceOf(s, part, {0, 3}), error));
    QVERIFY(writeMonteCarloShard(a2.toStdString(), part.data, provenanceOf(s, part, {0, 3}), error));
    {
        MonteCarloMerger merger;
        QVERIFY(merger.add(a.toStdString()));
        QVERIFY(!merger.finish());
        QVERIFY2(QString::fromStdString(merger.errorString()).contains("1/3, 2/3"), merger.errorString().c_str());
    }
    {
        MonteCarloMerger merger;
        QVERIFY(merger.add(a.toStdString()));
        QVERIFY(!merger.add(a2.toStdString()));
        QVERIFY2(QString::fromStdString(merger.errorString()).contains(a2)
                     && QString::fromStdString(merger.errorString()).contains("already given"),
                 merger.errorString().c_str());
    }
}

namespace {

// A one-shard study of 70 runs (two blocks) of "fixed", written to parent/name.
QString writeOneShard(const QTemporaryDir &parent, const QString &name, MonteCarloShard shard = {0, 1})
{
    const Scenario s = shortScenario(5.0);
    const MonteCarloOutcome part = study(s, 70, {"fixed"}, 1, shard);
    const QString dir = parent.filePath(name);
    std::string error;
    if (!writeMonteCarloShard(dir.toStdString(), part.data, provenanceOf(s, part, shard), error))
        qWarning("%s", error.c_str());
    return dir;
}

void writeAll(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(f.write(bytes), bytes.size());
}

// The 1-based line of text that contains needle, 0 if none.
int lineOf(const QByteArray &text, const QByteArray &needle)
{
    const qsizetype at = text.indexOf(needle);
    return at < 0 ? 0 : static_cast<int>(text.left(at).count('\n')) + 1;
}

} // namespace

void TestMonteCarlo::mergeRejectsImpossibleCounts_data()
{
    // run.json as the writer indents it: "runs": 70, "steps": 5, "count": 1, "index": 0.
    QTest::addColumn<QByteArray>("key"); // the line named is this key's
    QTest::addColumn<QByteArray>("original");
    QTest::addColumn<QByteArray>("replacement");
    QTest::addColumn<QString>("expected"); // after "run.json:LINE: "
    QTest::newRow("runs 1e8") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": 100000000")
                              << "runs: must be an integer from 1 to 1000000 (got 100000000)";
    QTest::newRow("runs 1e9") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": 1e9")
                              << "runs: must be an integer from 1 to 1000000 (got 1000000000)";
    QTest::newRow("runs -5") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": -5")
                             << "runs: must be an integer from 1 to 1000000 (got -5)";
    QTest::newRow("runs 1.5") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": 1.5")
                              << "runs: must be an integer from 1 to 1000000 (got 1.5)";
    QTest::newRow("runs 1e400") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": 1e400") << "not valid JSON";
    QTest::newRow("runs a string") << QByteArray("\"runs\"") << QByteArray("\"runs\": 70") << QByteArray("\"runs\": \"70\"")
                                   << "runs: must be an integer from 1 to 1000000 (got \"70\")";
    QTest::newRow("steps 1e9") << QByteArray("\"steps\"") << QByteArray("\"steps\": 5") << QByteArray("\"steps\": 1000000000")
                               << "steps: must be an integer from 1 to 1000000 (got 1000000000)";
    QTest::newRow("shard count 1e9") << QByteArray("\"count\"") << QByteArray("\"count\": 1") << QByteArray("\"count\": 1000000000")
                                     << "shard.count: must be an integer from 1 to 1000000 (got 1000000000)";
    QTest::newRow("shard index -5") << QByteArray("\"index\"") << QByteArray("\"index\": 0") << QByteArray("\"index\": -5")
                                    << "shard.index: must be an integer from 0 to 0 (got -5)";
    QTest::newRow("policies repeated") << QByteArray("\"policies\"") << QByteArray("\"fixed\"\n") << QByteArray("\"fixed\", \"fixed\"\n")
                                       << "policies: must list 1 to ";
}

void TestMonteCarlo::mergeRejectsImpossibleCounts()
{
    QFETCH(QByteArray, key);
    QFETCH(QByteArray, original);
    QFETCH(QByteArray, replacement);
    QFETCH(QString, expected);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = writeOneShard(parent, "shard");
    QByteArray run = readAll(dir + "/run.json");
    QVERIFY2(run.contains(original), run.constData());
    const int line = lineOf(run, key);
    run.replace(original, replacement);
    writeAll(dir + "/run.json", run);

    MonteCarloMerger merger;
    QVERIFY(!merger.add(dir.toStdString()));
    const QString message = QString::fromStdString(merger.errorString());
    QVERIFY2(message.startsWith(dir + "/run.json:" + QString::number(line) + ": " + expected), qPrintable(message));
    QVERIFY(merger.invalidInput());
    QVERIFY(!merger.finish());
}

void TestMonteCarlo::mergeRejectsImpossibleValues_data()
{
    // Rows of blocks.csv: block,policy,target,step,sum_pos_err_sq_m2,sum_vel_err_sq_m2ps2,sum_nees,sum_pcrlb_pos_sq_m2
    // Rows of runs.csv: run,policy,target,pos_mse_m2,vel_mse_m2ps2,mean_nees,diverged,compute_us_sum
    QTest::addColumn<QString>("file");
    QTest::addColumn<int>("line");
    QTest::addColumn<int>("field");
    QTest::addColumn<QByteArray>("value");
    QTest::addColumn<QString>("expected"); // after "FILE:LINE: "
    QTest::newRow("negative position sum") << "blocks.csv" << 3 << 4 << QByteArray("-1")
                                           << "sum_pos_err_sq_m2: must be >= 0, inf or nan";
    QTest::newRow("-inf NEES sum") << "blocks.csv" << 7 << 6 << QByteArray("-inf") << "sum_nees: must be >= 0, inf or nan";
    QTest::newRow("negative pcrlb sum") << "blocks.csv" << 8 << 7 << QByteArray("-0.5")
                                        << "sum_pcrlb_pos_sq_m2: must be >= 0, inf or nan (a sum or mean of squares or of NEES values) (got -0.5)";
    QTest::newRow("sum not a number") << "blocks.csv" << 2 << 5 << QByteArray("1e") << "not a number where one is expected";
    QTest::newRow("negative mse") << "runs.csv" << 4 << 3 << QByteArray("-2") << "pos_mse_m2: must be >= 0, inf or nan";
    QTest::newRow("nan compute time") << "runs.csv" << 5 << 7 << QByteArray("nan")
                                      << "compute_us_sum: must be a finite number >= 0 (got nan)";
    QTest::newRow("inf compute time") << "runs.csv" << 2 << 7 << QByteArray("inf")
                                      << "compute_us_sum: must be a finite number >= 0 (got inf)";
    QTest::newRow("negative compute time") << "runs.csv" << 6 << 7 << QByteArray("-3")
                                           << "compute_us_sum: must be a finite number >= 0 (got -3)";
    QTest::newRow("mse not a number") << "runs.csv" << 3 << 4 << QByteArray("x") << "not a number where one is expected";
}

void TestMonteCarlo::mergeRejectsImpossibleValues()
{
    QFETCH(QString, file);
    QFETCH(int, line);
    QFETCH(int, field);
    QFETCH(QByteArray, value);
    QFETCH(QString, expected);
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = writeOneShard(parent, "shard");
    const QString path = dir + "/" + file;
    QList<QByteArray> rows = readAll(path).split('\n');
    QVERIFY(rows.size() > line);
    QList<QByteArray> fields = rows[line - 1].split(',');
    QCOMPARE(fields.size(), 8);
    fields[field] = value;
    rows[line - 1] = fields.join(',');
    writeAll(path, rows.join('\n'));

    MonteCarloMerger merger;
    const bool added = merger.add(dir.toStdString());
    QCOMPARE(added, file == "blocks.csv"); // runs.csv is read by add(), blocks.csv by finish()
    QVERIFY(!added || !merger.finish());
    const QString message = QString::fromStdString(merger.errorString());
    QVERIFY2(message.startsWith(path + ":" + QString::number(line) + ": " + expected), qPrintable(message));
    QVERIFY(merger.invalidInput());
}

void TestMonteCarlo::mergeAcceptsInfAndNanSums()
{
    // What a diverged run can write (MonteCarloWriter.h): inf and nan sums merge, and reach the figures.
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = writeOneShard(parent, "shard");
    QList<QByteArray> rows = readAll(dir + "/blocks.csv").split('\n');
    QList<QByteArray> fields = rows[1].split(','); // block 0, step 1
    fields[4] = "inf";
    fields[6] = "nan";
    rows[1] = fields.join(',');
    writeAll(dir + "/blocks.csv", rows.join('\n'));
    MonteCarloMerger merger;
    QVERIFY2(merger.add(dir.toStdString()), merger.errorString().c_str());
    QVERIFY2(merger.finish(), merger.errorString().c_str());
    const MonteCarloSummary summary = summarizeMonteCarlo(merger.data());
    QVERIFY(std::isinf(summary.steps[merger.data().sumIndex(0, 0, 1)].positionRmseM));
    QVERIFY(std::isnan(summary.steps[merger.data().sumIndex(0, 0, 1)].meanNees));
}

void TestMonteCarlo::mergeOfAHugeShardCountStaysSmall()
{
    // Shard 0 of 1000000 holds block 0 of 70 runs: a consistent folder, but merge needs the other
    // 999999; the list of missing ones is cut short (and nothing is allocated per shard).
    QTemporaryDir parent;
    QVERIFY(parent.isValid());
    const QString dir = writeOneShard(parent, "shard", MonteCarloShard{0, 1000000});
    MonteCarloMerger merger;
    QVERIFY2(merger.add(dir.toStdString()), merger.errorString().c_str());
    QVERIFY(!merger.finish());
    const QString message = QString::fromStdString(merger.errorString());
    QVERIFY2(message.startsWith("missing shard 1/1000000, 2/1000000, ") && message.contains("and 999979 more")
                 && message.size() < 600,
             qPrintable(message));
    QVERIFY(!merger.invalidInput());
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
