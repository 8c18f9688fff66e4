// HeadingGrid (MODEL.md 7.1, 7.2, 7.6, 8): the packed kernels against Eigen, the candidates, and
// the ECM and MII grid searches against a brute-force loop over every combination scored with
// ecmCost/miiCost.
#include "policy/HeadingGrid.h"
#include "EcmMiiTestSupport.h"

#include <Eigen/LU>
#include <QtTest>

#include <cmath>
#include <random>

using namespace msts;
using namespace msts::test;

namespace {

SymmetricPacked4 packed(const Mat4 &m)
{
    return packSymmetric(m);
}

} // namespace

class TestHeadingGrid : public QObject {
    Q_OBJECT

private slots:
    void packedKernelsMatchEigen();
    void turnBoxCandidates();
    void coarseGridSize();
    void gridMatchesBruteForce_data();
    void gridMatchesBruteForce();
    void exactTiesGoToTheFirstCandidate();
};

void TestHeadingGrid::packedKernelsMatchEigen()
{
    std::mt19937_64 rng(3);
    for (int n = 0; n < 200; ++n) {
        // Badly scaled like Phi: rows scaled from 1e-2 to 1e4.
        Mat4 R = Mat4::Random();
        const Vec4 scale(std::pow(10.0, uniform(rng, -2, 4)), std::pow(10.0, uniform(rng, -2, 4)),
                         std::pow(10.0, uniform(rng, -2, 4)), std::pow(10.0, uniform(rng, -2, 4)));
        const Mat4 B = scale.asDiagonal() * (R * R.transpose() + 0.1 * Mat4::Identity()) * scale.asDiagonal();
        const Mat4 S = Mat4::Random();
        const Mat4 C = S * S.transpose();
        const double det = Eigen::FullPivLU<Mat4>(B).determinant();
        QVERIFY(std::abs(positiveDefiniteDeterminant(packed(B)) - det) <= 1e-9 * det);
        const double trace = (C * B.llt().solve(Mat4::Identity())).trace();
        QVERIFY2(std::abs(traceTimesInverse(packed(C), packed(B)) - trace) <= 1e-6 * std::abs(trace),
                 qPrintable(QStringLiteral("%1 vs %2").arg(traceTimesInverse(packed(C), packed(B))).arg(trace)));
    }
    // Not positive definite: no determinant (the -inf of ln det).
    const Mat4 indefinite = Vec4(1.0, -1.0, 1.0, -1.0).asDiagonal();
    QCOMPARE(positiveDefiniteDeterminant(packed(indefinite)), 0.0);
    QCOMPARE(positiveDefiniteDeterminant(packed(Mat4::Zero())), 0.0);
    Mat4 singular = Mat4::Identity();
    singular(3, 3) = 0.0;
    QCOMPARE(positiveDefiniteDeterminant(packed(singular)), 0.0);
}

void TestHeadingGrid::turnBoxCandidates()
{
    PolicyContext c;
    ReceiverKinematics r;
    r.headingRad = 0.3;
    r.maxTurnRad = degToRad(20.0);
    r.speedMps = 100.0;
    c.receivers = {r};
    const std::vector<double> five = turnBoxHeadings(c, 0, 5);
    QCOMPARE(five.size(), std::size_t(5));
    const double expected[] = {-20.0, -10.0, 0.0, 10.0, 20.0};
    for (int k = 0; k < 5; ++k)
        QVERIFY(std::abs(five[k] - (0.3 + degToRad(expected[k]))) <= 1e-15);
    QCOMPARE(five.front(), 0.3 - r.maxTurnRad); // the box ends exactly
    QCOMPARE(five.back(), 0.3 + r.maxTurnRad);

    // 180 deg: -180 and +180 are one heading, so G = 9 gives 8 headings 45 deg apart.
    c.receivers[0].maxTurnRad = kPi;
    const std::vector<double> circle = turnBoxHeadings(c, 0, 9);
    QCOMPARE(circle.size(), std::size_t(8));
    for (int k = 0; k < 8; ++k)
        QVERIFY(std::abs(circle[k] - (0.3 - kPi + k * kPi / 4.0)) <= 1e-14);

    // A single candidate without a turn, for G = 1, and for a receiver that does not move.
    c.receivers[0].maxTurnRad = 0.0;
    QCOMPARE(turnBoxHeadings(c, 0, 41), std::vector<double>{0.3});
    c.receivers[0].maxTurnRad = 0.2;
    QCOMPARE(turnBoxHeadings(c, 0, 1), std::vector<double>{0.3});
    c.receivers[0].mobile = false;
    QCOMPARE(turnBoxHeadings(c, 0, 41), std::vector<double>{0.3});
}

void TestHeadingGrid::coarseGridSize()
{
    QCOMPARE(coarseGridPoints(1, 41), 41);
    QCOMPARE(coarseGridPoints(2, 41), 41);
    QCOMPARE(coarseGridPoints(2, 100), 64); // 64^2 = 4096
    QCOMPARE(coarseGridPoints(3, 41), 16);  // 16^3 = 4096
    QCOMPARE(coarseGridPoints(4, 41), 8);
    QCOMPARE(coarseGridPoints(5, 41), 5);
    QCOMPARE(coarseGridPoints(7, 41), 3);
    QCOMPARE(coarseGridPoints(8, 41), 0); // 3^8 > 4096: coordinate-wise pass instead
    QCOMPARE(coarseGridPoints(3, 2), 3);  // never fewer than 3
}

void TestHeadingGrid::gridMatchesBruteForce_data()
{
    QTest::addColumn<QString>("policy");
    QTest::addColumn<int>("receivers");
    QTest::addColumn<int>("fixedReceivers");
    QTest::addColumn<int>("transmitters");
    QTest::addColumn<int>("targets");
    QTest::addColumn<int>("gridPoints");
    QTest::addColumn<double>("turnDeg");
    QTest::addColumn<bool>("standoff");
    struct Row {
        const char *name;
        int receivers, fixed, transmitters, targets, G;
        double turnDeg;
        bool standoff;
    };
    const Row rows[] = {
        {"2 mobile G7", 2, 0, 1, 1, 7, 20.0, false},
        {"1 mobile 1 fixed G9", 2, 1, 1, 1, 9, 20.0, false},
        {"1 mobile G11", 1, 0, 1, 1, 11, 20.0, false},
        {"3 mobile G5", 3, 0, 1, 1, 5, 20.0, false},
        {"2 mobile 2 tx 2 targets G6", 2, 0, 2, 2, 6, 20.0, false},
        {"3 mobile 2 targets G4", 3, 0, 1, 2, 4, 45.0, false},
        {"2 mobile full circle G8", 2, 0, 1, 1, 8, 180.0, false},
        {"2 mobile 90 deg G13", 2, 0, 1, 1, 13, 90.0, false},
        {"3 mobile standoff G9", 3, 0, 1, 1, 9, 20.0, true},
    };
    for (const char *policy : {"ecm", "mii"})
        for (const Row &r : rows)
            QTest::addRow("%s %s", policy, r.name) << QString::fromLatin1(policy) << r.receivers << r.fixed
                                                    << r.transmitters << r.targets << r.G << r.turnDeg << r.standoff;
}

void TestHeadingGrid::gridMatchesBruteForce()
{
    QFETCH(QString, policy);
    QFETCH(int, receivers);
    QFETCH(int, fixedReceivers);
    QFETCH(int, transmitters);
    QFETCH(int, targets);
    QFETCH(int, gridPoints);
    QFETCH(double, turnDeg);
    QFETCH(bool, standoff);
    const bool ecm = policy == QLatin1String("ecm");
    std::mt19937_64 rng(receivers * 1000 + fixedReceivers * 100 + transmitters * 10 + targets + gridPoints);
    int exactHeadings = 0;
    for (int n = 0; n < 8; ++n) {
        CaseShape shape;
        shape.receivers = receivers;
        shape.fixedReceivers = fixedReceivers;
        shape.transmitters = transmitters;
        shape.targets = targets;
        shape.gridPoints = gridPoints;
        shape.turnDeg = turnDeg;
        Case c = standoff ? standoffCase(rng, receivers) : paperLikeCase(rng, shape);
        c.scenario.policy.gridPoints = gridPoints;
        const PolicyContext context = c.context();
        const BruteForce expected = bruteForce(context, gridPoints, ecm);
        const HeadingDecision d = makeEcmOrMii(policy, c.scenario, SolverKind::Grid)->decide(context);

        QString why;
        QVERIFY2(insideTurnBoxes(context, d.headingsRad, &why), qPrintable(why));
        QVERIFY2(std::abs(d.cost - expected.best) <= expected.tolerance,
                 qPrintable(QStringLiteral("case %1: grid cost %2, brute force %3")
                                .arg(n)
                                .arg(d.cost, 0, 'g', 15)
                                .arg(expected.best, 0, 'g', 15)));
        // Another combination within the rounding of log det: the headings may differ.
        const bool roundingTie = std::abs(d.cost - expected.best) > kSameCost * std::max(1.0, std::abs(expected.best));
        if (!expected.nearTie && !roundingTie) {
            for (int i = 0; i < context.receiverCount(); ++i)
                QVERIFY2(std::abs(d.headingsRad[i] - expected.headings[i]) <= 1e-12,
                         qPrintable(QStringLiteral("case %1 receiver %2: %3 deg, brute force %4 deg")
                                        .arg(n)
                                        .arg(i)
                                        .arg(radToDeg(d.headingsRad[i]))
                                        .arg(radToDeg(expected.headings[i]))));
            ++exactHeadings;
        }
        if (ecm) {
            QCOMPARE(d.costKind, CostKind::Trace);
            QCOMPARE(d.priorFallbacks, 0);
        } else {
            const int prior = static_cast<int>(std::count(expected.forms.begin(), expected.forms.end(), 1));
            QCOMPARE(d.priorFallbacks, prior);
            QCOMPARE(d.costKind, prior > 0 ? CostKind::LogDetPrior : CostKind::LogDet);
        }
    }
    // Near ties are real where a far receiver adds next to nothing (the standoff rows put two
    // receivers at 2 km from the target and one at 20 km); most cases compare headings.
    qDebug("%d of 8 cases without a near tie, headings compared", exactHeadings);
    QVERIFY(exactHeadings >= 4);
}

void TestHeadingGrid::exactTiesGoToTheFirstCandidate()
{
    // Receiver 2's channels carry no information (zero received energy: Phi_2 = 0 exactly), so
    // every heading of receiver 2 ties exactly: the first candidate, the lower end of its box.
    std::mt19937_64 rng(21);
    for (int n = 0; n < 4; ++n) {
        CaseShape shape;
        shape.receivers = 3;
        shape.gridPoints = 9;
        const Case c = paperLikeCase(rng, shape);
        PolicyContext context = c.context();
        for (int t = 0; t < context.targetCount(); ++t)
            for (int j = 0; j < context.transmitterCount(); ++j)
                context.radar[(t * context.transmitterCount() + j) * context.receiverCount() + 2].energyConstant = 0.0;
        for (const QString &policy : {QStringLiteral("ecm"), QStringLiteral("mii")}) {
            const HeadingDecision d = makeEcmOrMii(policy, c.scenario, SolverKind::Grid)->decide(context);
            QCOMPARE(d.headingsRad[2], context.receivers[2].headingRad - context.receivers[2].maxTurnRad);
            // and the other two are the optimum over their own candidates
            const BruteForce expected = bruteForce(context, shape.gridPoints, policy == QLatin1String("ecm"));
            QVERIFY(std::abs(d.cost - expected.best) <= kSameCost * std::max(1.0, std::abs(expected.best)));
            // (its ties are exact in the brute force too, so it also keeps the first candidate)
            for (int i = 0; i < context.receiverCount(); ++i)
                QVERIFY(std::abs(d.headingsRad[i] - expected.headings[i]) <= 1e-12);
        }
    }
}

QTEST_GUILESS_MAIN(TestHeadingGrid)
#include "tst_headinggrid.moc"
