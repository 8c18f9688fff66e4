// Monte Carlo statistics (core/sim/MonteCarloStatistics) against FORMATS.md "Monte Carlo output"
// and "Reduction order": the quantiles against tables, the interval, the NEES band and the
// percentiles against hand computations, the block-ordered sum and the blocks of a shard.
#include "sim/MonteCarlo.h"
#include "sim/MonteCarloStatistics.h"
#include "MonteCarloTestSupport.h"
#include "TestSupport.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

using namespace msts;

class TestMonteCarloStats : public QObject {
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
};

void TestMonteCarloStats::studentTQuantileAgainstTables_data()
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

void TestMonteCarloStats::studentTQuantileAgainstTables()
{
    QFETCH(double, p);
    QFETCH(double, dof);
    QFETCH(double, expected);
    const double q = studentTQuantile(p, dof);
    VERIFY_CLOSE(q, expected, 1e-9);
    if (p != 0.5)
        VERIFY_CLOSE(studentTCdf(q, dof), p, 1e-12);
}

void TestMonteCarloStats::chiSquareQuantileAgainstTables_data()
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

void TestMonteCarloStats::chiSquareQuantileAgainstTables()
{
    QFETCH(double, p);
    QFETCH(double, dof);
    QFETCH(double, expected);
    const double q = chiSquareQuantile(p, dof);
    QVERIFY2(std::abs(q - expected) <= 1e-9 * expected + 1e-14,
             qPrintable(QStringLiteral("%1 != %2").arg(q, 0, 'g', 17).arg(expected, 0, 'g', 17)));
    VERIFY_CLOSE(chiSquareCdf(q, dof), p, 1e-12);
}

void TestMonteCarloStats::chiSquareQuantileForManyDegrees()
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

void TestMonteCarloStats::incompleteFunctionsClosedForms()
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

void TestMonteCarloStats::neesBand()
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

void TestMonteCarloStats::percentilesInterpolateLinearly()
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

void TestMonteCarloStats::intervalHandComputed()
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

void TestMonteCarloStats::intervalLowerEndClamped()
{
    // {1, 100, 1}: mean 34, s = 57.1577, half width 4.302653 * 57.1577 / sqrt(3) = 141.9875:
    // the mean's interval [-107.99, 175.99] -> the RMSE's [0, 13.2660].
    const RmseInterval rmse = rmseInterval95({1.0, 100.0, 1.0});
    QCOMPARE(rmse.low, 0.0);
    VERIFY_CLOSE(rmse.high, 13.2660295522712, 1e-10);
    VERIFY_CLOSE(rmse.rmse, std::sqrt(34.0), 1e-15);
}

void TestMonteCarloStats::blockOrderedSumFollowsTheBlocks()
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

void TestMonteCarloStats::shardBlocks()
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

QTEST_GUILESS_MAIN(TestMonteCarloStats)
#include "tst_montecarlostats.moc"
