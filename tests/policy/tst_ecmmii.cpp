// ECM and MII (MODEL.md 7.1, 7.2, 7.6, 8) against independent derivations: quasi-Newton against
// the fine grid, the turn limit and the standoff, the prior-form fallback, and no NaN ever. (The
// grid against a brute force: tst_headinggrid.)
#include "EcmMiiTestSupport.h"

#include <QtTest>

#include <cmath>
#include <random>

using namespace msts;
using namespace msts::test;

namespace {

// The variable part of ECM: the cost without sum_t w_t tr(W Q), so that 1% means something.
double ecmVariablePart(const PolicyContext &c, double cost)
{
    double constant = 0.0;
    for (const PredictedTarget &t : c.targets)
        constant += t.weight * (c.ecmWeights.asDiagonal() * c.Q).trace();
    return cost - constant;
}

} // namespace

class TestEcmMii : public QObject {
    Q_OBJECT

private slots:
    void quasiNewtonReachesTheGrid_data();
    void quasiNewtonReachesTheGrid();
    void quasiNewtonCoordinatePassForManyReceivers();
    void turnLimitRespected_data();
    void turnLimitRespected();
    void standoffRespected_data();
    void standoffRespected();
    void priorFormFallback_data();
    void priorFormFallback();
    void priorFormForEveryTargetWhenPhiIsSingularEverywhere_data();
    void priorFormForEveryTargetWhenPhiIsSingularEverywhere();
    void neverNaN_data();
    void neverNaN();
    void solverAutoAndRegistry();
};

void TestEcmMii::quasiNewtonReachesTheGrid_data()
{
    QTest::addColumn<QString>("policy");
    QTest::addColumn<int>("receivers");
    QTest::addColumn<int>("gridPoints");
    for (const char *policy : {"ecm", "mii"}) {
        QTest::addRow("%s 2 receivers G41", policy) << QString::fromLatin1(policy) << 2 << 41;
        QTest::addRow("%s 3 receivers G15", policy) << QString::fromLatin1(policy) << 3 << 15;
    }
}

void TestEcmMii::quasiNewtonReachesTheGrid()
{
    QFETCH(QString, policy);
    QFETCH(int, receivers);
    QFETCH(int, gridPoints);
    const bool ecm = policy == QLatin1String("ecm");
    std::mt19937_64 rng(receivers * 31 + (ecm ? 1 : 2));
    const int cases = 40;
    int within = 0;
    int better = 0;
    int stationary = 0;
    for (int n = 0; n < cases; ++n) {
        CaseShape shape;
        shape.receivers = receivers;
        shape.gridPoints = gridPoints;
        const Case c = paperLikeCase(rng, shape);
        const PolicyContext context = c.context();
        const HeadingDecision grid = makeEcmOrMii(policy, c.scenario, SolverKind::Grid)->decide(context);
        const HeadingDecision qn = makeEcmOrMii(policy, c.scenario, SolverKind::QuasiNewton)->decide(context);
        QString why;
        QVERIFY2(insideTurnBoxes(context, qn.headingsRad, &why), qPrintable(why));
        QVERIFY(std::isfinite(qn.cost) && std::isfinite(grid.cost));
        QCOMPARE(qn.costKind, grid.costKind);
        // Within 1%: of ECM's variable part tr(W A B^-1 A^T), of MII's det (0.01 in ln det).
        const bool ok = ecm ? ecmVariablePart(context, qn.cost) <= 1.01 * ecmVariablePart(context, grid.cost)
                            : qn.cost >= grid.cost - 0.01;
        within += ok ? 1 : 0;
        better += (ecm ? qn.cost <= grid.cost : qn.cost >= grid.cost) ? 1 : 0;

        // First-order optimality (KKT) on the box: zero gradient inside, pointing out at a bound.
        const std::vector<char> forms = miiPriorForms(context);
        std::vector<double> gradient;
        std::vector<double> atStart;
        if (ecm) {
            ecmCost(context, qn.headingsRad, &gradient);
            ecmCost(context, context.previousHeadings(), &atStart);
        } else {
            miiCost(context, qn.headingsRad, forms, &gradient);
            miiCost(context, context.previousHeadings(), forms, &atStart);
            for (double &g : gradient)
                g = -g; // the minimised cost is -MII
        }
        double scale = 1e-12;
        for (double g : atStart)
            scale = std::max(scale, std::abs(g));
        bool kkt = true;
        for (int i = 0; i < context.receiverCount(); ++i) {
            const HeadingInterval box = context.turnBox(i);
            const double h = qn.headingsRad[i];
            const double tolerance = 1e-3 * scale;
            if (h - box.loRad <= 1e-7)
                kkt = kkt && gradient[i] >= -tolerance;
            else if (box.hiRad - h <= 1e-7)
                kkt = kkt && gradient[i] <= tolerance;
            else
                kkt = kkt && std::abs(gradient[i]) <= tolerance;
        }
        stationary += kkt ? 1 : 0;
    }
    qDebug("%d of %d within 1%% of the grid, %d at least as good, %d first-order optimal", within, cases, better,
           stationary);
    QVERIFY(within >= cases * 9 / 10);
    QVERIFY(better >= cases / 2); // continuous optimisation should usually beat a 1-deg grid
    QVERIFY(stationary >= cases * 9 / 10);
}

void TestEcmMii::quasiNewtonCoordinatePassForManyReceivers()
{
    // Nine mobile receivers: 3^9 > 4096, so the coarse start is the coordinate-wise pass.
    std::mt19937_64 rng(99);
    CaseShape shape;
    shape.receivers = 9;
    for (int n = 0; n < 3; ++n) {
        const Case c = paperLikeCase(rng, shape);
        const PolicyContext context = c.context();
        for (const QString &policy : {QStringLiteral("ecm"), QStringLiteral("mii")}) {
            const bool ecm = policy == QLatin1String("ecm");
            const HeadingDecision d = makeEcmOrMii(policy, c.scenario, SolverKind::QuasiNewton)->decide(context);
            QString why;
            QVERIFY2(insideTurnBoxes(context, d.headingsRad, &why), qPrintable(why));
            // Never worse than flying straight on (the first start) nor than the coordinate pass.
            const std::vector<char> forms = miiPriorForms(context);
            const std::vector<double> straight = context.previousHeadings();
            const HeadingProblem problem = makeHeadingProblem(context);
            const HeadingCost cost = [&](const std::vector<double> &h, std::vector<double> *) {
                return ecm ? ecmCost(context, h) : -miiCost(context, h, forms);
            };
            const InformationCost informationCost = [&](std::span<const Mat4> phi) {
                return ecm ? ecmInformationCost(context, phi) : -miiInformationCost(context, phi, forms);
            };
            const std::vector<double> pass = coordinateCoarsePass(context, problem, informationCost, straight, 41);
            const double chosen = ecm ? d.cost : -d.cost;
            QVERIFY(chosen <= cost(straight, nullptr));
            QVERIFY(chosen <= cost(pass, nullptr));
            QVERIFY(cost(pass, nullptr) <= cost(straight, nullptr));
            // The pass's incremental sums against the plain one: every candidate scored by the
            // full cost of the whole heading vector.
            const HeadingGrid grid = makeCoarseGrid(context, problem, 41);
            std::vector<double> plain = straight;
            for (std::size_t l = 0; l < grid.receivers.size(); ++l)
                plain[grid.receivers[l]] = grid.candidates[l].front();
            for (int sweep = 0; sweep < 2; ++sweep)
                for (std::size_t l = 0; l < grid.receivers.size(); ++l) {
                    double best = std::numeric_limits<double>::infinity();
                    double bestHeading = grid.candidates[l].front();
                    for (double h : grid.candidates[l]) {
                        plain[grid.receivers[l]] = h;
                        const double value = cost(plain, nullptr);
                        if (value < best) {
                            best = value;
                            bestHeading = h;
                        }
                    }
                    plain[grid.receivers[l]] = bestHeading;
                }
            const double passCost = cost(pass, nullptr);
            const double plainCost = cost(plain, nullptr);
            QVERIFY2(std::abs(passCost - plainCost) <= 1e-9 * std::abs(plainCost),
                     qPrintable(QString::asprintf("incremental pass %.15g, plain pass %.15g", passCost, plainCost)));
        }
    }
}

void TestEcmMii::turnLimitRespected_data()
{
    QTest::addColumn<QString>("policy");
    QTest::addColumn<int>("solver");
    QTest::addColumn<double>("turnDeg");
    for (const char *policy : {"ecm", "mii"})
        for (int solver : {int(SolverKind::Grid), int(SolverKind::QuasiNewton)})
            for (double turn : {0.0, 5.0, 20.0, 90.0, 180.0})
                QTest::addRow("%s %s %g deg", policy, solver == int(SolverKind::Grid) ? "grid" : "qn", turn)
                    << QString::fromLatin1(policy) << solver << turn;
}

void TestEcmMii::turnLimitRespected()
{
    QFETCH(QString, policy);
    QFETCH(int, solver);
    QFETCH(double, turnDeg);
    std::mt19937_64 rng(static_cast<std::uint64_t>(turnDeg * 10) + solver);
    for (int n = 0; n < 10; ++n) {
        CaseShape shape;
        shape.receivers = 3;
        shape.fixedReceivers = 1;
        shape.turnDeg = turnDeg;
        shape.gridPoints = 21;
        const Case c = paperLikeCase(rng, shape);
        const PolicyContext context = c.context();
        const HeadingDecision d = makeEcmOrMii(policy, c.scenario, SolverKind(solver))->decide(context);
        QString why;
        QVERIFY2(insideTurnBoxes(context, d.headingsRad, &why), qPrintable(QStringLiteral("case %1: ").arg(n) + why));
        QVERIFY(std::isfinite(d.cost));
        if (turnDeg == 0.0)
            QVERIFY(d.headingsRad == context.previousHeadings());
    }
}

void TestEcmMii::standoffRespected_data()
{
    QTest::addColumn<QString>("policy");
    QTest::addColumn<int>("solver");
    for (const char *policy : {"ecm", "mii"})
        for (int solver : {int(SolverKind::Grid), int(SolverKind::QuasiNewton)})
            QTest::addRow("%s %s", policy, solver == int(SolverKind::Grid) ? "grid" : "qn")
                << QString::fromLatin1(policy) << solver;
}

void TestEcmMii::standoffRespected()
{
    QFETCH(QString, policy);
    QFETCH(int, solver);
    std::mt19937_64 rng(1234 + solver);
    int violatedWithout = 0;
    const int cases = 12;
    for (int n = 0; n < cases; ++n) {
        const Case c = standoffCase(rng, 3);
        const PolicyContext context = c.context();
        const HeadingDecision d = makeEcmOrMii(policy, c.scenario, SolverKind(solver))->decide(context);
        QString why;
        QVERIFY2(insideTurnBoxes(context, d.headingsRad, &why), qPrintable(why));
        QVERIFY(std::isfinite(d.cost));
        QVERIFY(context.feasibleIntervals(1).empty()); // receiver 1 cannot keep 2 km
        for (int i = 0; i < context.receiverCount(); ++i) {
            const double h = d.headingsRad[i];
            if (!context.feasibleIntervals(i).empty()) {
                QVERIFY2(context.keepsStandoff(i, h),
                         qPrintable(QStringLiteral("case %1 receiver %2: margin %3 m")
                                        .arg(n)
                                        .arg(i)
                                        .arg(context.standoffMargin(i, h))));
                continue;
            }
            // No heading keeps it: the farthest heading, which an independent scan cannot beat.
            QVERIFY(std::abs(h - context.farthestHeading(i)) <= 1e-12);
            const HeadingInterval box = context.turnBox(i);
            for (int s = 0; s <= 400; ++s) {
                const double other = box.loRad + (box.hiRad - box.loRad) * s / 400.0;
                QVERIFY(context.standoffMargin(i, h) >= context.standoffMargin(i, other) - 1e-6);
            }
        }
        // The same step without the standoff: the policy would have flown receiver 0 too close.
        Scenario unconstrained = c.scenario;
        unconstrained.policy.standoffM = 0.0;
        PolicyContext free = context;
        free.standoffM = 0.0;
        const HeadingDecision f = makeEcmOrMii(policy, unconstrained, SolverKind(solver))->decide(free);
        violatedWithout += context.standoffMargin(0, f.headingsRad[0]) < 0.0 ? 1 : 0;
    }
    qDebug("without the standoff, receiver 0 broke it in %d of %d cases", violatedWithout, cases);
    QVERIFY(violatedWithout >= 1); // the constraint was active
}

void TestEcmMii::priorFormFallback_data()
{
    QTest::addColumn<int>("solver");
    QTest::newRow("grid") << int(SolverKind::Grid);
    QTest::newRow("qn") << int(SolverKind::QuasiNewton);
}

void TestEcmMii::priorFormFallback()
{
    QFETCH(int, solver);
    std::mt19937_64 rng(42 + solver);
    for (int n = 0; n < 5; ++n) {
        // One receiver, one transmitter: one channel, Phi has rank 2 for every heading.
        CaseShape one;
        one.receivers = 1;
        const Case single = paperLikeCase(rng, one);
        const PolicyContext context = single.context();
        const HeadingDecision d = makeEcmOrMii(QStringLiteral("mii"), single.scenario, SolverKind(solver))->decide(context);
        QCOMPARE(d.priorFallbacks, 1);
        QCOMPARE(d.costKind, CostKind::LogDetPrior);
        QVERIFY(std::isfinite(d.cost));
        QCOMPARE(d.cost, miiCost(context, d.headingsRad, {1}));
        if (SolverKind(solver) == SolverKind::Grid) {
            const BruteForce expected = bruteForce(context, single.scenario.policy.gridPoints, false);
            QVERIFY(expected.forms == std::vector<char>{1});
            QVERIFY(std::abs(d.cost - expected.best) <= kSameCost * std::max(1.0, std::abs(expected.best)));
        }

        // Two receivers: two channels, the plain form.
        const Case pair = paperLikeCase(rng, CaseShape{});
        const HeadingDecision p = makeEcmOrMii(QStringLiteral("mii"), pair.scenario, SolverKind(solver))->decide(pair.context());
        QCOMPARE(p.priorFallbacks, 0);
        QCOMPARE(p.costKind, CostKind::LogDet);

        // Two targets, the second where receiver 0 flies to on its previous heading: that channel
        // is left out (d_r < 1 m), so only the second target takes the prior form.
        CaseShape twoTargets;
        twoTargets.targets = 2;
        const Case both = paperLikeCase(rng, twoTargets);
        PolicyContext mixed = both.context();
        mixed.targets[1].x.head<2>() = mixed.receiverAt(0, mixed.receivers[0].headingRad).positionM;
        const HeadingDecision m = makeEcmOrMii(QStringLiteral("mii"), both.scenario, SolverKind(solver))->decide(mixed);
        QCOMPARE(m.priorFallbacks, 1);
        QCOMPARE(m.costKind, CostKind::LogDetPrior);
        QCOMPARE(m.cost, miiCost(mixed, m.headingsRad, {0, 1}));
        QString why;
        QVERIFY2(insideTurnBoxes(mixed, m.headingsRad, &why), qPrintable(why));

        // ECM has no such case.
        const HeadingDecision e = makeEcmOrMii(QStringLiteral("ecm"), single.scenario, SolverKind(solver))->decide(context);
        QCOMPARE(e.costKind, CostKind::Trace);
        QCOMPARE(e.priorFallbacks, 0);
        QCOMPARE(e.cost, ecmCost(context, e.headingsRad));
    }
}

void TestEcmMii::priorFormForEveryTargetWhenPhiIsSingularEverywhere_data()
{
    priorFormFallback_data();
}

void TestEcmMii::priorFormForEveryTargetWhenPhiIsSingularEverywhere()
{
    // Channels that are usable but carry no information (zero received energy: R is infinite,
    // Phi = 0 exactly): the step starts in the plain form, every candidate gives -inf, and the
    // policy redoes the step in the prior form for every target.
    QFETCH(int, solver);
    std::mt19937_64 rng(8);
    CaseShape shape;
    shape.targets = 2;
    const Case c = paperLikeCase(rng, shape);
    PolicyContext context = c.context();
    for (ChannelRadar &r : context.radar)
        r.energyConstant = 0.0;
    QVERIFY(miiPriorForms(context) == (std::vector<char>{0, 0}));
    const HeadingDecision d = makeEcmOrMii(QStringLiteral("mii"), c.scenario, SolverKind(solver))->decide(context);
    QCOMPARE(d.priorFallbacks, 2);
    QCOMPARE(d.costKind, CostKind::LogDetPrior);
    QVERIFY(std::isfinite(d.cost));
    QString why;
    QVERIFY2(insideTurnBoxes(context, d.headingsRad, &why), qPrintable(why));
    if (SolverKind(solver) == SolverKind::Grid) {
        // Every combination ties in the prior form: the first one wins, the box's lower ends.
        for (int i = 0; i < context.receiverCount(); ++i)
            QCOMPARE(d.headingsRad[i], context.receivers[i].headingRad - context.receivers[i].maxTurnRad);
        const BruteForce expected = bruteForce(context, c.scenario.policy.gridPoints, false);
        QVERIFY(expected.forms == (std::vector<char>{1, 1}));
        QVERIFY(d.headingsRad == expected.headings);
    }
}

void TestEcmMii::neverNaN_data()
{
    QTest::addColumn<QString>("policy");
    QTest::addColumn<int>("solver");
    QTest::addColumn<int>("damage");
    for (const char *policy : {"ecm", "mii"})
        for (int solver : {int(SolverKind::Grid), int(SolverKind::QuasiNewton)})
            for (int damage : {0, 1, 2, 3}) {
                const char *what[] = {"NaN state", "NaN covariance", "target on a receiver", "infinite state"};
                QTest::addRow("%s %s %s", policy, solver == int(SolverKind::Grid) ? "grid" : "qn", what[damage])
                    << QString::fromLatin1(policy) << solver << damage;
            }
}

void TestEcmMii::neverNaN()
{
    QFETCH(QString, policy);
    QFETCH(int, solver);
    QFETCH(int, damage);
    std::mt19937_64 rng(5 + damage);
    for (bool standoff : {false, true}) {
        CaseShape shape;
        shape.receivers = 3;
        shape.standoffM = standoff ? 2000.0 : 0.0;
        const Case c = paperLikeCase(rng, shape);
        PolicyContext context = c.context();
        PredictedTarget &t = context.targets[0];
        switch (damage) {
        case 0:
            t.x(state::X) = std::numeric_limits<double>::quiet_NaN();
            break;
        case 1:
            t.P(0, 0) = std::numeric_limits<double>::quiet_NaN();
            t.information(0, 0) = std::numeric_limits<double>::quiet_NaN();
            break;
        case 2:
            t.x.head<2>() = context.receiverAt(0, context.receivers[0].headingRad).positionM;
            break;
        default:
            t.x(state::Vy) = kInfinity;
            break;
        }
        const HeadingDecision d = makeEcmOrMii(policy, c.scenario, SolverKind(solver))->decide(context);
        QString why;
        QVERIFY2(insideTurnBoxes(context, d.headingsRad, &why), qPrintable(why));
    }
}

void TestEcmMii::solverAutoAndRegistry()
{
    // auto: the grid up to two mobile receivers, quasi-Newton above; the registry builds the same.
    std::mt19937_64 rng(17);
    for (int receivers : {2, 3}) {
        CaseShape shape;
        shape.receivers = receivers;
        shape.gridPoints = 15;
        const Case c = paperLikeCase(rng, shape);
        const PolicyContext context = c.context();
        const SolverKind expected = receivers <= 2 ? SolverKind::Grid : SolverKind::QuasiNewton;
        for (const QString &policy : {QStringLiteral("ecm"), QStringLiteral("mii")}) {
            const HeadingDecision automatic = makeEcmOrMii(policy, c.scenario, SolverKind::Auto)->decide(context);
            const HeadingDecision explicitSolver = makeEcmOrMii(policy, c.scenario, expected)->decide(context);
            QVERIFY(automatic.headingsRad == explicitSolver.headingsRad);
            Scenario s = c.scenario;
            s.policy.solver = SolverKind::Auto;
            const std::unique_ptr<HeadingPolicy> registered = makePolicy(policy.toStdString(), PolicySetup{s, 0});
            QVERIFY(registered);
            QVERIFY(registered->decide(context).headingsRad == automatic.headingsRad);
        }
    }
}

QTEST_GUILESS_MAIN(TestEcmMii)
#include "tst_ecmmii.moc"
