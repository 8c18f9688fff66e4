// ArcMaximiser (MODEL.md 7.3, 8): the stationary headings against the derivative's zeros, the
// Aberth root finder against the companion matrix, the arc and log-sum maximisers against dense
// searches, and a maximiser that is moved keeps working.
#include "policy/ArcMaximiser.h"
#include "MiaTestSupport.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <span>
#include <utility>
#include <vector>

using namespace msts;
using namespace msts::test;

namespace {

double seriesSlopeAt(const Eigen::VectorXd &c, double theta)
{
    double v = 0.0;
    for (int m = 1; 2 * m < c.size(); ++m)
        v += m * (c[2 * m] * std::cos(m * theta) - c[2 * m - 1] * std::sin(m * theta));
    return v;
}

ArcMaximiser::RootFinder rootFinder(bool companion)
{
    return companion ? ArcMaximiser::RootFinder::Companion : ArcMaximiser::RootFinder::Aberth;
}

} // namespace

class TestArcMaximiser : public QObject {
    Q_OBJECT

private slots:
    void stationaryHeadingsAreTheDerivativesZeros_data();
    void stationaryHeadingsAreTheDerivativesZeros();
    void multipleStationaryPointsAreFound();
    void stationaryPointsCloserThanTheScanAreFound();
    void narrowArcsAgreeWithTheCompanionRoots();
    void arcMaximiserMatchesDenseSearch_data();
    void arcMaximiserMatchesDenseSearch();
    void logSumMaximiserMatchesDenseSearch_data();
    void logSumMaximiserMatchesDenseSearch();
    void moveAssignedMaximisersMaximiseLikeFreshOnes_data();
    void moveAssignedMaximisersMaximiseLikeFreshOnes();
};

void TestArcMaximiser::stationaryHeadingsAreTheDerivativesZeros_data()
{
    QTest::addColumn<int>("harmonics");
    QTest::addColumn<double>("topScale");
    QTest::addColumn<bool>("companion"); // the companion matrix instead of the Aberth iteration
    QTest::newRow("2 harmonics") << 2 << 1.0 << false;
    QTest::newRow("4 harmonics") << 4 << 1.0 << false;
    QTest::newRow("2 harmonics, small top") << 2 << 1e-6 << false;
    QTest::newRow("6 harmonics") << 6 << 1.0 << false;
    QTest::newRow("2 harmonics, companion matrix") << 2 << 1.0 << true;
    QTest::newRow("4 harmonics, companion matrix") << 4 << 1.0 << true;
}

void TestArcMaximiser::stationaryHeadingsAreTheDerivativesZeros()
{
    QFETCH(int, harmonics);
    QFETCH(double, topScale);
    QFETCH(bool, companion);
    std::mt19937 rng(23 + harmonics);
    ArcMaximiser maximiser(harmonics, rootFinder(companion));
    constexpr int kScan = 20000;
    int found = 0;
    for (int trial = 0; trial < 60; ++trial) {
        const Eigen::VectorXd c = randomCoefficients(rng, harmonics, topScale);
        const std::span<const double> stationary = maximiser.stationaryHeadings(c);
        QVERIFY(static_cast<int>(stationary.size()) <= 2 * harmonics);
        // Every sign change of J' (written out here) on a fine scan, bisected, is a returned heading.
        auto slope = [&](double t) { return seriesSlopeAt(c, t); };
        for (int s = 0; s < kScan; ++s) {
            double lo = -kPi + 2.0 * kPi * s / kScan;
            double hi = -kPi + 2.0 * kPi * (s + 1) / kScan;
            if ((slope(lo) > 0.0) == (slope(hi) > 0.0))
                continue;
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (lo + hi);
                ((slope(mid) > 0.0) == (slope(lo) > 0.0) ? lo : hi) = mid;
            }
            const double root = 0.5 * (lo + hi);
            double nearest = kPi;
            for (double h : stationary)
                nearest = std::min(nearest, std::abs(wrapAngle(h - root)));
            ++found;
            QVERIFY2(nearest <= 1e-7, qPrintable(QString::asprintf("trial %d: J'(%.9f) = 0 but the nearest returned "
                                                                   "heading is %.3g rad away",
                                                                   trial, root, nearest)));
        }
    }
    QVERIFY(found >= 60); // the check did run
}

void TestArcMaximiser::multipleStationaryPointsAreFound()
{
    // J = -3/4 cos theta + 1/12 cos 3 theta has J' = sin^3 theta: triple stationary points at 0
    // (a flat minimum) and pi (a flat maximum, J = 2/3), where root finders converge slowly.
    Eigen::VectorXd c = Eigen::VectorXd::Zero(7);
    c[1] = -0.75;
    c[5] = 1.0 / 12.0;
    for (const auto finder : {ArcMaximiser::RootFinder::Aberth, ArcMaximiser::RootFinder::Companion}) {
        ArcMaximiser maximiser(3, finder);
        const std::span<const double> stationary = maximiser.stationaryHeadings(c);
        for (double expected : {0.0, kPi}) {
            double nearest = kPi;
            for (double h : stationary)
                nearest = std::min(nearest, std::abs(wrapAngle(h - expected)));
            QVERIFY2(nearest <= 1e-4,
                     qPrintable(QString::asprintf("no heading near %.3f (nearest %.3g away)", expected, nearest)));
        }
        for (double centre : {0.0, kPi, 5.0 * kPi, -3.0 * kPi}) {
            const std::vector<HeadingInterval> arcs{{centre - kPi, centre + kPi}};
            const ArcMaximum best = maximiser.maximise(c, arcs);
            QVERIFY(best.found);
            QVERIFY(insideArcs(best.headingRad, arcs));
            QVERIFY(seriesAt(c, best.headingRad) >= 2.0 / 3.0 - 1e-12);
            QVERIFY(std::abs(wrapAngle(best.headingRad - kPi)) <= 1e-3);
        }
    }
}

void TestArcMaximiser::stationaryPointsCloserThanTheScanAreFound()
{
    // J'(theta) = sin x (cos x - cos d), x = theta - alpha: zeros at alpha, alpha +- d and
    // alpha + pi. With d = 2 deg and alpha between two of the root finder's scan headings, three
    // zeros share one scan interval (one sign change); the quadratic left after deflating the two
    // bracketed roots must give the other two. J = -cos(2x)/4 + cos d cos x, in harmonics of theta.
    const double d = 2.0 * kPi / 180.0;
    for (double alpha : {0.5 * 2.0 * kPi / 16.0, 1.3, -2.9}) {
        Eigen::VectorXd c = Eigen::VectorXd::Zero(5);
        c[1] = std::cos(d) * std::cos(alpha);
        c[2] = std::cos(d) * std::sin(alpha);
        c[3] = -0.25 * std::cos(2.0 * alpha);
        c[4] = -0.25 * std::sin(2.0 * alpha);
        for (double t : {alpha, alpha - d, alpha + d, alpha + kPi})
            QVERIFY(std::abs(seriesSlopeAt(c, t)) <= 1e-14); // the construction is right
        for (const auto finder : {ArcMaximiser::RootFinder::Aberth, ArcMaximiser::RootFinder::Companion}) {
            ArcMaximiser maximiser(2, finder);
            const std::span<const double> stationary = maximiser.stationaryHeadings(c);
            for (double expected : {alpha, alpha - d, alpha + d, alpha + kPi}) {
                double nearest = kPi;
                for (double h : stationary)
                    nearest = std::min(nearest, std::abs(wrapAngle(h - expected)));
                QVERIFY2(nearest <= 1e-9, qPrintable(QString::asprintf("alpha %.3f: no heading near %.6f (nearest %.3g away)",
                                                                       alpha, expected, nearest)));
            }
        }
    }
}

void TestArcMaximiser::narrowArcsAgreeWithTheCompanionRoots()
{
    // The default maximiser takes arcs narrower than pi by a scan whose brackets bounds on J''
    // and J''' certify (else by the roots); the companion-matrix maximiser always takes every
    // root of the whole polynomial. Their maxima must agree, including fits with stationary
    // points clustered inside the arc, where the certificate fails.
    std::mt19937 rng(97);
    std::uniform_real_distribution<double> centre(-10.0, 10.0);
    std::uniform_real_distribution<double> halfWidth(0.01, 1.5);
    int compared = 0;
    for (int K : {2, 4}) {
        ArcMaximiser fast(K);
        ArcMaximiser reference(K, ArcMaximiser::RootFinder::Companion);
        for (int trial = 0; trial < 400; ++trial) {
            const Eigen::VectorXd c = randomCoefficients(rng, K, trial % 4 == 0 ? 1e-3 : 1.0);
            const double mid = centre(rng);
            const double half = halfWidth(rng);
            const std::vector<HeadingInterval> arcs{{mid - half, mid + half}};
            const ArcMaximum a = fast.maximise(c, arcs);
            const ArcMaximum b = reference.maximise(c, arcs);
            QVERIFY(a.found && b.found);
            QVERIFY(insideArcs(a.headingRad, arcs));
            const double scale = c.cwiseAbs().maxCoeff();
            QVERIFY2(std::abs(a.value - b.value) <= 1e-11 * scale,
                     qPrintable(QString::asprintf("K=%d trial %d: %.15g at %.9f, companion %.15g at %.9f", K, trial,
                                                  a.value, a.headingRad, b.value, b.headingRad)));
            ++compared;
        }
    }
    // The cluster of three stationary points within 4 deg (see the test above), in a turn box.
    const double d = 2.0 * kPi / 180.0;
    const double alpha = 0.3;
    Eigen::VectorXd c = Eigen::VectorXd::Zero(5);
    c[1] = std::cos(d) * std::cos(alpha);
    c[2] = std::cos(d) * std::sin(alpha);
    c[3] = -0.25 * std::cos(2.0 * alpha);
    c[4] = -0.25 * std::sin(2.0 * alpha);
    for (double shift : {-0.2, 0.0, 0.15}) {
        const std::vector<HeadingInterval> arcs{{alpha + shift - 0.35, alpha + shift + 0.35}};
        ArcMaximiser fast(2);
        ArcMaximiser reference(2, ArcMaximiser::RootFinder::Companion);
        QVERIFY(std::abs(fast.maximise(c, arcs).value - reference.maximise(c, arcs).value) <= 1e-12);
    }
    QCOMPARE(compared, 800);
}

void TestArcMaximiser::arcMaximiserMatchesDenseSearch_data()
{
    QTest::addColumn<int>("harmonics");
    QTest::addColumn<QString>("arcKind");
    QTest::addColumn<double>("topScale");
    QTest::addColumn<bool>("companion");
    for (int K : {2, 4}) {
        for (const char *kind : {"turn box", "full circle", "across the wrap", "wide", "sub-arcs"})
            QTest::newRow(qPrintable(QString::asprintf("K=%d, %s", K, kind))) << K << QString(kind) << 1.0 << false;
    }
    QTest::newRow("K=2, turn box, small top harmonic") << 2 << QString("turn box") << 1e-9 << false;
    QTest::newRow("K=2, full circle, small top harmonic") << 2 << QString("full circle") << 1e-9 << false;
    QTest::newRow("K=2, full circle, no top harmonic") << 2 << QString("full circle") << 0.0 << false;
    QTest::newRow("K=2, turn box, companion matrix") << 2 << QString("turn box") << 1.0 << true;
    QTest::newRow("K=4, full circle, companion matrix") << 4 << QString("full circle") << 1.0 << true;
}

void TestArcMaximiser::arcMaximiserMatchesDenseSearch()
{
    QFETCH(int, harmonics);
    QFETCH(QString, arcKind);
    QFETCH(double, topScale);
    QFETCH(bool, companion);
    std::mt19937 rng(101 + harmonics + static_cast<int>(qHash(arcKind) % 1000));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
    ArcMaximiser maximiser(harmonics, rootFinder(companion));
    constexpr int kDense = 100000;
    for (int trial = 0; trial < 40; ++trial) {
        const Eigen::VectorXd c = randomCoefficients(rng, harmonics, topScale);
        // Unwrapped frames: centres anywhere on several turns.
        const double centre = uniform(-4.0 * kPi, 4.0 * kPi);
        std::vector<HeadingInterval> arcs;
        if (arcKind == "turn box") {
            const double half = uniform(0.02, 0.6);
            arcs.push_back({centre - half, centre + half});
        } else if (arcKind == "full circle") {
            arcs.push_back({centre - kPi, centre + kPi});
        } else if (arcKind == "across the wrap") {
            const double wrapPoint = kPi * (trial % 2 ? 1.0 : -1.0) + 2.0 * kPi * static_cast<int>(uniform(-2.0, 2.0));
            const double half = uniform(0.05, 0.5);
            const double shift = uniform(-half, half);
            arcs.push_back({wrapPoint + shift - half, wrapPoint + shift + half});
        } else if (arcKind == "wide") {
            const double half = uniform(1.0, kPi);
            arcs.push_back({centre - half, centre + half});
        } else { // sub-arcs of a box, as the standoff leaves them
            const double half = uniform(0.3, kPi);
            const double a = uniform(-half, half), b = uniform(-half, half);
            const double cut1 = std::min(a, b), cut2 = std::max(a, b);
            arcs.push_back({centre - half, centre + cut1});
            arcs.push_back({centre + cut2, centre + half});
        }
        const ArcMaximum best = maximiser.maximise(c, arcs);
        QVERIFY(best.found);
        QVERIFY2(insideArcs(best.headingRad, arcs), "maximiser left the arcs");
        const double scale = c.cwiseAbs().sum();
        const double value = seriesAt(c, best.headingRad);
        QVERIFY(std::abs(value - best.value) <= 1e-12 * scale);
        const double dense = denseMaximum(arcs, kDense, [&](double t) { return seriesAt(c, t); });
        QVERIFY2(value >= dense - 1e-12 * scale && value <= dense + 1e-7 * scale,
                 qPrintable(QString::asprintf("trial %d: maximiser %.12g at %.6f, dense search %.12g", trial, value,
                                              best.headingRad, dense)));
    }
}

void TestArcMaximiser::logSumMaximiserMatchesDenseSearch_data()
{
    QTest::addColumn<int>("harmonics");
    QTest::addColumn<int>("targets");
    QTest::addColumn<double>("offset"); // a0 in units of the harmonics' size: small -> fits cross zero
    QTest::addColumn<bool>("fullCircle");
    QTest::newRow("K=2, 2 targets, positive fits, turn box") << 2 << 2 << 4.0 << false;
    QTest::newRow("K=2, 3 targets, positive fits, full circle") << 2 << 3 << 4.0 << true;
    QTest::newRow("K=2, 2 targets, fits crossing zero, full circle") << 2 << 2 << 0.8 << true;
    QTest::newRow("K=4, 2 targets, positive fits, turn box") << 4 << 2 << 5.0 << false;
    QTest::newRow("K=4, 3 targets, fits crossing zero, full circle") << 4 << 3 << 1.5 << true;
}

void TestArcMaximiser::logSumMaximiserMatchesDenseSearch()
{
    QFETCH(int, harmonics);
    QFETCH(int, targets);
    QFETCH(double, offset);
    QFETCH(bool, fullCircle);
    std::mt19937 rng(307 + harmonics * 10 + targets);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
    ArcMaximiser maximiser(harmonics);
    constexpr int kDense = 100000;
    int compared = 0;
    for (int trial = 0; trial < 30; ++trial) {
        Eigen::MatrixXd c(2 * harmonics + 1, targets);
        std::vector<double> weights(targets);
        for (int t = 0; t < targets; ++t) {
            const double scale = std::pow(10.0, uniform(-6.0, 12.0)); // det values of any size
            c.col(t) = scale * randomCoefficients(rng, harmonics);
            c(0, t) = scale * offset * (1.0 + unit(rng));
            weights[t] = uniform(0.2, 2.0);
        }
        const double centre = uniform(-3.0 * kPi, 3.0 * kPi);
        const double half = fullCircle ? kPi : uniform(0.05, 0.8);
        const std::vector<HeadingInterval> arcs{{centre - half, centre + half}};
        auto objective = [&](double theta) {
            double total = 0.0;
            for (int t = 0; t < targets; ++t) {
                const double f = seriesAt(c.col(t), theta);
                if (!(f > 0.0))
                    return kNegInf;
                total += weights[t] * std::log(f);
            }
            return total;
        };
        const double dense = denseMaximum(arcs, kDense, objective);
        const ArcMaximum best = maximiser.maximiseLogSum(c, weights, arcs);
        if (dense == kNegInf) {
            QVERIFY(!best.found || best.value == kNegInf);
            continue;
        }
        ++compared;
        QVERIFY(best.found);
        QVERIFY(insideArcs(best.headingRad, arcs));
        const double value = objective(best.headingRad);
        QVERIFY(std::abs(value - best.value) <= 1e-9 * (1.0 + std::abs(value)));
        QVERIFY2(value >= dense - 1e-9 * (1.0 + std::abs(dense)),
                 qPrintable(QString::asprintf("trial %d: log-sum maximiser %.12g at %.6f, dense search %.12g", trial,
                                              value, best.headingRad, dense)));
    }
    QVERIFY(compared >= 10);
}

void TestArcMaximiser::moveAssignedMaximisersMaximiseLikeFreshOnes_data()
{
    QTest::addColumn<bool>("companion");
    QTest::addColumn<bool>("used");
    QTest::newRow("unused, Aberth") << false << false;
    QTest::newRow("used, Aberth") << false << true;
    QTest::newRow("unused, companion") << true << false;
    QTest::newRow("used, companion") << true << true;
}

void TestArcMaximiser::moveAssignedMaximisersMaximiseLikeFreshOnes()
{
    // MiaPolicy::prepare move-assigns a new maximiser when a context brings another transmitter
    // count. A maximiser whose companion solver never ran (unused, or used on the Aberth path
    // only) once carried Eigen's uninitialised ComputationInfo, which the member-wise move read
    // (UBSan, ASan+UBSan build: "load of value 3200171710, which is not a valid value for type
    // 'ComputationInfo'"). Moved in by assignment and by construction, a maximiser must give what a
    // fresh one gives, bit for bit.
    QFETCH(bool, companion);
    QFETCH(bool, used);
    std::mt19937 rng(29);
    const std::vector<HeadingInterval> circle{{-kPi, kPi}}; // wide: the roots are always found
    ArcMaximiser target(2, rootFinder(companion));
    // On the heap: under ASan its never-written bytes are 0xbe, so an uninitialised enum in it is
    // certain to be an invalid value (on the stack it may happen to be a valid one).
    const auto source = std::make_unique<ArcMaximiser>(4, rootFinder(companion));
    if (used) {
        target.maximise(randomCoefficients(rng, 2), circle);
        source->maximise(randomCoefficients(rng, 4), circle);
    }
    target = std::move(*source);
    QCOMPARE(target.harmonics(), 4);
    QCOMPARE(target.rootFinder(), rootFinder(companion));
    ArcMaximiser moved(std::move(target));
    target = ArcMaximiser(4, rootFinder(companion)); // a moved-from maximiser can be assigned anew
    ArcMaximiser fresh(4, rootFinder(companion));
    for (int trial = 0; trial < 20; ++trial) {
        const Eigen::VectorXd c = randomCoefficients(rng, 4);
        const ArcMaximum expected = fresh.maximise(c, circle);
        for (ArcMaximiser *m : {&moved, &target}) {
            const ArcMaximum best = m->maximise(c, circle);
            QVERIFY(best.found);
            QCOMPARE(best.found, expected.found);
            QCOMPARE(best.headingRad, expected.headingRad);
            QCOMPARE(best.value, expected.value);
        }
        const std::span<const double> a = moved.stationaryHeadings(c);
        const std::vector<double> movedHeadings(a.begin(), a.end());
        const std::span<const double> b = fresh.stationaryHeadings(c);
        QVERIFY(movedHeadings == std::vector<double>(b.begin(), b.end()));
    }
}

QTEST_GUILESS_MAIN(TestArcMaximiser)
#include "tst_arcmaximiser.moc"
