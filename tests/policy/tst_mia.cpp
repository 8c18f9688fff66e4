// MiaPolicy (MODEL.md 7.3, 7.6, 8) against independent derivations: its headings against a
// brute-force MII grid written out here, the turn limit, the standoff, several targets, the prior
// form, its cost, and no NaN ever. (The fit: tst_trigonometricfit; the maximiser: tst_arcmaximiser.)
#include "policy/MiaPolicy.h"
#include "policy/PolicyObjectives.h"
#include "policy/PolicyRegistry.h"
#include "MiaTestSupport.h"
#include "TestSupport.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace msts;
using namespace msts::test;

namespace {

// The paper scenario (MODEL.md 10) with L = 10 samples.
Scenario miaPaperScenario()
{
    Scenario s;
    s.name = "paper-2010";
    s.transmitters.push_back(Transmitter{});
    Receiver r1;
    r1.name = "uav1";
    r1.positionM = {10000.0, 20000.0};
    Receiver r2 = r1;
    r2.name = "uav2";
    r2.positionM = {10000.0, 10000.0};
    s.receivers = {r1, r2};
    Target t;
    t.positionM = {0.0, 50000.0};
    s.targets = {t};
    s.policy.miaSamples = 10;
    return s;
}

// Headings in the box theta_prev + linspace(-C, C, G) (MODEL.md 7.1), the end dropped at 180 deg.
std::vector<double> boxGrid(const ReceiverKinematics &r, int points)
{
    std::vector<double> grid;
    const bool fullCircle = r.maxTurnRad >= kPi - 1e-12;
    for (int g = 0; g < points; ++g) {
        if (fullCircle && g == points - 1)
            break;
        grid.push_back(r.headingRad - r.maxTurnRad + 2.0 * r.maxTurnRad * g / (points - 1));
    }
    return grid;
}

// Brute-force MII over both receivers' boxes (41 points each): the largest det Phi.
double bruteForceDetPhi(const PolicyContext &context, int points = 41)
{
    const std::vector<double> g0 = boxGrid(context.receivers[0], points);
    const std::vector<double> g1 = boxGrid(context.receivers[1], points);
    std::vector<Mat4> phi0, phi1;
    for (double h : g0)
        phi0.push_back(context.receiverInformation(0, 0, h));
    for (double h : g1)
        phi1.push_back(context.receiverInformation(0, 1, h));
    double best = kNegInf;
    for (const Mat4 &a : phi0)
        for (const Mat4 &b : phi1)
            best = std::max(best, accurateDeterminant(a + b));
    return best;
}

// Why MIA can fall short of the grid, measured independently: the exact Jacobi step (each
// receiver's best heading on a fine scan of its box, the other held at its previous heading) may
// itself be short of the joint optimum, or the two-harmonic fit may miss det Phi in a receiver's
// box (the far-field model failing). A shortfall with neither would be the solver's fault.
struct Shortfall {
    double jacobiRatio = 1.0; // det Phi(exact Jacobi step) / det Phi(grid)
    double fitError = 0.0;    // max |fit - det Phi| over a box / max det Phi over it, worst receiver
    bool explained() const { return jacobiRatio < 0.98 || fitError > 0.01; }
};

Shortfall explainShortfall(const PolicyContext &context)
{
    Shortfall why;
    const std::vector<double> previous = context.previousHeadings();
    std::vector<double> jacobi = previous;
    for (int i = 0; i < 2; ++i) {
        std::vector<double> headings = previous;
        Eigen::VectorXd samples(10);
        for (int l = 0; l < 10; ++l) {
            headings[i] = 2.0 * kPi * l / 10;
            samples[l] = detPhi(context, headings);
        }
        const Eigen::VectorXd fit = leastSquaresFit(samples, 2);
        double best = kNegInf, boxError = 0.0;
        for (double h : boxGrid(context.receivers[i], 2001)) {
            headings[i] = h;
            const double v = detPhi(context, headings);
            if (v > best) {
                best = v;
                jacobi[i] = h;
            }
            boxError = std::max(boxError, std::abs(seriesAt(fit, h) - v));
        }
        why.fitError = std::max(why.fitError, boxError / best);
    }
    why.jacobiRatio = detPhi(context, jacobi) / bruteForceDetPhi(context);
    return why;
}

// Everything the policy returns must be finite and feasible.
void checkDecisionShape(const PolicyContext &context, const HeadingDecision &d)
{
    QCOMPARE(static_cast<int>(d.headingsRad.size()), context.receiverCount());
    for (int i = 0; i < context.receiverCount(); ++i) {
        const ReceiverKinematics &r = context.receivers[i];
        QVERIFY2(std::isfinite(d.headingsRad[i]), "heading is not finite");
        if (!r.mobile) {
            QCOMPARE(d.headingsRad[i], r.headingRad);
            continue;
        }
        // Unwrapped in the box [theta_prev - C, theta_prev + C], hence within the turn limit.
        QVERIFY2(d.headingsRad[i] >= r.headingRad - r.maxTurnRad - 1e-12
                     && d.headingsRad[i] <= r.headingRad + r.maxTurnRad + 1e-12,
                 qPrintable(QString::asprintf("receiver %d: heading %.9f outside [%.9f, %.9f]", i, d.headingsRad[i],
                                              r.headingRad - r.maxTurnRad, r.headingRad + r.maxTurnRad)));
        QVERIFY(std::abs(wrapAngle(d.headingsRad[i] - r.headingRad)) <= r.maxTurnRad + 1e-12);
    }
    QVERIFY2(!std::isnan(d.cost), "cost is NaN");
}

} // namespace

class TestMia : public QObject {
    Q_OBJECT

private slots:
    void registryMakesMia();
    void reachesTheBruteForceMiiGrid_data();
    void reachesTheBruteForceMiiGrid();
    void reachesTheBruteForceMiiGridAlongAPaperRun_data();
    void reachesTheBruteForceMiiGridAlongAPaperRun();
    void respectsTheTurnLimit_data();
    void respectsTheTurnLimit();
    void respectsTheStandoff();
    void multiTargetScoresAtLeastADenseSearch_data();
    void multiTargetScoresAtLeastADenseSearch();
    void priorFallbackWithOneChannel();
    void costIsMiiAtTheAppliedHeadings();
    void neverNaN();
};

void TestMia::registryMakesMia()
{
    const Scenario s = miaPaperScenario();
    const std::unique_ptr<HeadingPolicy> policy = makePolicy("mia", PolicySetup{s, 0});
    QVERIFY(policy != nullptr);
    QVERIFY(dynamic_cast<MiaPolicy *>(policy.get()) != nullptr);
    QVERIFY(policy->movesReceivers());
}

void TestMia::reachesTheBruteForceMiiGrid_data()
{
    // Random paper-like geometries: one transmitter at the base, the target 20-80 km out with a
    // random course and speed, two receivers at random ranges and headings. MIA is a far-field
    // approximation with Jacobi decoupling (MODEL.md 7.3), so the bar is: nearly every geometry
    // reaches 0.98 of the grid, and every one that does not is explained by one of the two
    // approximations, measured here independently.
    QTest::addColumn<double>("minRangeM");
    QTest::addColumn<double>("maxRangeM");
    QTest::addColumn<double>("turnDeg");
    QTest::addColumn<double>("requiredFraction");
    QTest::newRow("3-10 km, paper turn limit") << 3000.0 << 10000.0 << 20.0 << 0.95;
    QTest::newRow("10-50 km, paper turn limit") << 10000.0 << 50000.0 << 20.0 << 0.98;
    QTest::newRow("3-50 km, 45 deg turns") << 3000.0 << 50000.0 << 45.0 << 0.95;
}

void TestMia::reachesTheBruteForceMiiGrid()
{
    QFETCH(double, minRangeM);
    QFETCH(double, maxRangeM);
    QFETCH(double, turnDeg);
    QFETCH(double, requiredFraction);
    std::mt19937 rng(static_cast<unsigned>(minRangeM + maxRangeM + turnDeg));
    constexpr int kTrials = 150;
    int reached = 0;
    std::vector<double> ratios;
    for (int trial = 0; trial < kTrials; ++trial) {
        Scenario s = randomScenario(rng, minRangeM, maxRangeM);
        for (Receiver &r : s.receivers)
            r.maxTurnDegPerStep = turnDeg;
        const PolicyContext context = policyContext(s, kPredictedCovariance);
        MiaPolicy mia(PolicySetup{s, 0});
        const HeadingDecision d = mia.decide(context);
        checkDecisionShape(context, d);
        const double grid = bruteForceDetPhi(context);
        const double ratio = detPhi(context, d.headingsRad) / grid;
        ratios.push_back(ratio);
        if (ratio >= 0.98) {
            ++reached;
            continue;
        }
        const Shortfall why = explainShortfall(context);
        qInfo("trial %d: det Phi(MIA) / grid = %.4f; exact Jacobi / grid = %.4f, box fit error %.1f%% of its max",
              trial, ratio, why.jacobiRatio, 100.0 * why.fitError);
        QVERIFY2(why.explained(),
                 qPrintable(QString::asprintf("trial %d: MIA reaches %.4f of the grid with an accurate fit and a "
                                              "good Jacobi step",
                                              trial, ratio)));
    }
    std::sort(ratios.begin(), ratios.end());
    qInfo("det Phi(MIA) / det Phi(41x41 grid): >= 0.98 in %d of %d; median %.4f, worst %.4f", reached, kTrials,
          ratios[ratios.size() / 2], ratios.front());
    QVERIFY(reached >= requiredFraction * kTrials);
    QVERIFY(ratios[ratios.size() / 2] >= 0.999);
}

void TestMia::reachesTheBruteForceMiiGridAlongAPaperRun_data()
{
    QTest::addColumn<double>("targetHeadingDeg");
    QTest::addColumn<double>("requiredFraction");
    QTest::newRow("85 deg (as printed)") << 85.0 << 1.0;
    QTest::newRow("30 deg") << 30.0 << 0.98;
    QTest::newRow("150 deg") << 150.0 << 0.98;
    QTest::newRow("-120 deg") << -120.0 << 0.98;
}

void TestMia::reachesTheBruteForceMiiGridAlongAPaperRun()
{
    // The paper scenario flown closed-loop with MIA's own headings, the target on a noise-free
    // straight line (the policy's view is what matters here, not the filter): every third step of
    // 600 in the far field is checked against the grid.
    QFETCH(double, targetHeadingDeg);
    QFETCH(double, requiredFraction);
    Scenario s = miaPaperScenario();
    s.targets[0].headingDeg = targetHeadingDeg;
    PolicyContext context = policyContext(s, kPredictedCovariance);
    MiaPolicy mia(PolicySetup{s, 0});
    double worst = 1.0;
    int checked = 0, reached = 0;
    for (int k = 1; k <= 600; ++k) {
        const HeadingDecision d = mia.decide(context);
        checkDecisionShape(context, d);
        // The far-field model's domain (MODEL.md 7.3): every receiver at least 20 V dt out. (With
        // the target at, e.g., -60 deg it flies over the UAVs, which then chase it within a few
        // hundred metres, where MIA's fit fails as documented.)
        bool farField = true;
        for (const ReceiverKinematics &r : context.receivers) {
            const double rangeM = (r.positionM - positionOf(context.targets[0].x)).norm();
            farField = farField && rangeM >= 20.0 * r.speedMps * s.time.stepS;
        }
        if (k % 3 == 1 && farField) {
            const double ratio = detPhi(context, d.headingsRad) / bruteForceDetPhi(context);
            worst = std::min(worst, ratio);
            ++checked;
            if (ratio >= 0.98) {
                ++reached;
            } else {
                const Shortfall why = explainShortfall(context);
                qInfo("step %d: det Phi(MIA) / grid = %.4f; exact Jacobi / grid = %.4f, fit error in the box %.1f%%; "
                      "d_r = %.0f, %.0f m",
                      k, ratio, why.jacobiRatio, 100.0 * why.fitError,
                      (context.receivers[0].positionM - positionOf(context.targets[0].x)).norm(),
                      (context.receivers[1].positionM - positionOf(context.targets[0].x)).norm());
                QVERIFY2(why.explained(), qPrintable(QString::asprintf("step %d: MIA reaches %.4f of the grid with an "
                                                                       "accurate fit and a good Jacobi step",
                                                                       k, ratio)));
            }
        }
        for (int i = 0; i < context.receiverCount(); ++i)
            context.receivers[i] = context.receiverAt(i, d.headingsRad[i]);
        context.targets[0].x = context.A * context.targets[0].x;
    }
    QVERIFY2(checked >= 50, qPrintable(QString::asprintf("only %d far-field steps", checked)));
    qInfo("det Phi(MIA) / det Phi(41x41 grid) along the run: >= 0.98 at %d of %d far-field steps, worst %.4f", reached,
          checked, worst);
    QVERIFY(reached >= requiredFraction * checked);
}

void TestMia::respectsTheTurnLimit_data()
{
    QTest::addColumn<double>("turnDeg");
    QTest::newRow("1 deg") << 1.0;
    QTest::newRow("20 deg (paper)") << 20.0;
    QTest::newRow("90 deg") << 90.0;
    QTest::newRow("180 deg (free)") << 180.0;
}

void TestMia::respectsTheTurnLimit()
{
    QFETCH(double, turnDeg);
    std::mt19937 rng(static_cast<unsigned>(turnDeg * 10.0));
    for (int trial = 0; trial < 60; ++trial) {
        Scenario s = randomScenario(rng, 2000.0, 60000.0, 1 + trial % 2, 3);
        for (Receiver &r : s.receivers)
            r.maxTurnDegPerStep = turnDeg;
        s.receivers[2].mobile = trial % 3 == 0 ? false : true;
        s.receivers[2].headingDeg = 1000.0 + trial; // unwrapped previous headings are legal too
        const PolicyContext context = policyContext(s, kPredictedCovariance);
        MiaPolicy mia(PolicySetup{s, 0});
        const HeadingDecision d = mia.decide(context);
        checkDecisionShape(context, d);
    }
}

void TestMia::respectsTheStandoff()
{
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
    constexpr double kStandoffM = 2000.0;
    int constrainedCases = 0, infeasibleCases = 0, openCases = 0;
    for (int trial = 0; trial < 200; ++trial) {
        // Receivers near the standoff circle, flying roughly across the line to the target, so
        // that the box's edge is cut off (or, from inside the circle, all of it).
        Scenario s = randomScenario(rng, 3000.0, 6000.0);
        s.policy.standoffM = kStandoffM;
        const Vec2 target = s.targets[0].positionM;
        for (Receiver &r : s.receivers) {
            const double bearing = uniform(-kPi, kPi);
            const double range = trial % 4 == 0 ? uniform(1500.0, 1850.0) : uniform(1850.0, 2200.0);
            r.positionM = target - range * unitVector(bearing);
            r.headingDeg = radToDeg(bearing + (unit(rng) < 0.5 ? -1.0 : 1.0) * kPi / 2.0 + uniform(-0.45, 0.45));
        }
        const PolicyContext context = policyContext(s, kPredictedCovariance);
        MiaPolicy mia(PolicySetup{s, 0});
        const HeadingDecision d = mia.decide(context);
        checkDecisionShape(context, d);
        for (int i = 0; i < context.receiverCount(); ++i) {
            const std::vector<HeadingInterval> feasible = context.feasibleIntervals(i);
            if (feasible.empty()) {
                ++infeasibleCases;
                QCOMPARE(d.headingsRad[i], context.farthestHeading(i));
                continue;
            }
            const HeadingInterval box = context.turnBox(i);
            if (feasible.size() > 1 || feasible[0].loRad > box.loRad || feasible[0].hiRad < box.hiRad)
                ++constrainedCases;
            else
                ++openCases;
            QVERIFY2(context.standoffMargin(i, d.headingsRad[i]) >= -1e-6,
                     qPrintable(QString::asprintf("trial %d receiver %d: margin %.6f m", trial, i,
                                                  context.standoffMargin(i, d.headingsRad[i]))));
            QVERIFY(insideArcs(d.headingsRad[i], feasible, 1e-12));
        }
    }
    qInfo("standoff cases: %d constrained, %d infeasible, %d open", constrainedCases, infeasibleCases, openCases);
    QVERIFY(constrainedCases >= 50);
    QVERIFY(infeasibleCases >= 20);
}

void TestMia::multiTargetScoresAtLeastADenseSearch_data()
{
    QTest::addColumn<int>("targets");
    QTest::addColumn<int>("transmitters");
    QTest::newRow("2 targets, 1 tx") << 2 << 1;
    QTest::newRow("3 targets, 1 tx") << 3 << 1;
    QTest::newRow("2 targets, 2 tx") << 2 << 2;
}

void TestMia::multiTargetScoresAtLeastADenseSearch()
{
    QFETCH(int, targets);
    QFETCH(int, transmitters);
    std::mt19937 rng(77 + targets * 3 + transmitters);
    constexpr int kDense = 100000;
    for (int trial = 0; trial < 25; ++trial) {
        Scenario s = randomScenario(rng, 3000.0, 40000.0, transmitters, 2, targets);
        if (trial % 5 == 0)
            for (Receiver &r : s.receivers)
                r.maxTurnDegPerStep = 180.0;
        const PolicyContext context = policyContext(s, kPredictedCovariance);
        MiaPolicy mia(PolicySetup{s, 0});
        const HeadingDecision d = mia.decide(context);
        checkDecisionShape(context, d);
        const std::vector<char> prior = miiPriorForms(context);
        const int L = s.policy.resolvedMiaSamples(transmitters);
        for (int i = 0; i < 2; ++i) {
            // Receiver i's fits, rebuilt here: det Phi_t sampled with the other receiver at its
            // previous heading, fitted by QR.
            std::vector<Eigen::VectorXd> fits;
            for (int t = 0; t < targets; ++t) {
                std::vector<double> headings = context.previousHeadings();
                Eigen::VectorXd samples(L);
                for (int l = 0; l < L; ++l) {
                    headings[i] = 2.0 * kPi * l / L;
                    samples[l] = detPhi(context, headings, t, prior[t] != 0);
                }
                fits.push_back(leastSquaresFit(samples, 2 * transmitters));
            }
            auto objective = [&](double theta) {
                double total = 0.0;
                for (int t = 0; t < targets; ++t) {
                    const double f = seriesAt(fits[t], theta);
                    if (!(f > 0.0))
                        return kNegInf;
                    total += context.targets[t].weight * std::log(f);
                }
                return total;
            };
            const std::vector<HeadingInterval> box{context.turnBox(i)};
            const double dense = denseMaximum(box, kDense, objective);
            const double value = objective(d.headingsRad[i]);
            QVERIFY2(value >= dense - 1e-9 * (1.0 + std::abs(dense)),
                     qPrintable(QString::asprintf("trial %d receiver %d: sum w ln fit = %.12g, dense search %.12g",
                                                  trial, i, value, dense)));
        }
    }
}

void TestMia::priorFallbackWithOneChannel()
{
    // One receiver and one transmitter: one channel, Phi of rank 2, so MIA maximises
    // det(P^-1 + Phi) (MODEL.md 7.2) and says so.
    std::mt19937 rng(3);
    const Mat4 broadCovariance = Vec4(4e4, 4e4, 400.0, 400.0).asDiagonal();
    for (int trial = 0; trial < 40; ++trial) {
        const Scenario s = randomScenario(rng, 3000.0, 40000.0, 1, 1);
        const PolicyContext context = policyContext(s, broadCovariance);
        MiaPolicy mia(PolicySetup{s, 0});
        const HeadingDecision d = mia.decide(context);
        checkDecisionShape(context, d);
        QCOMPARE(d.priorFallbacks, 1);
        QCOMPARE(d.costKind, CostKind::LogDetPrior);
        // The cost is miiCost at the applied headings, and that is ln det(P^-1 + Phi) (to the
        // rounding that Phi's conditioning allows).
        QCOMPARE(d.cost, miiCost(context, d.headingsRad, {1}));
        const double direct = std::log(detPhi(context, d.headingsRad, 0, true));
        QVERIFY2(std::abs(d.cost - direct) <= 1e-6 * (1.0 + std::abs(direct)),
                 qPrintable(QString::asprintf("cost %.12g, ln det(P^-1 + Phi) %.12g", d.cost, direct)));
        // Near the best of a fine 1-D grid of det(P^-1 + Phi), relative to its spread over the box.
        double gridMax = kNegInf, gridMin = std::numeric_limits<double>::infinity();
        for (double h : boxGrid(context.receivers[0], 2001)) {
            const double v = detPhi(context, {h}, 0, true);
            gridMax = std::max(gridMax, v);
            gridMin = std::min(gridMin, v);
        }
        const double achieved = detPhi(context, d.headingsRad, 0, true);
        QVERIFY2(gridMax - achieved <= 0.02 * (gridMax - gridMin) + 1e-12 * gridMax,
                 qPrintable(QString::asprintf("trial %d: det %.9g, grid max %.9g, min %.9g", trial, achieved, gridMax,
                                              gridMin)));
    }
}

void TestMia::costIsMiiAtTheAppliedHeadings()
{
    std::mt19937 rng(9);
    for (int trial = 0; trial < 30; ++trial) {
        const Scenario s = randomScenario(rng, 3000.0, 50000.0, 1 + trial % 2, 2, 1 + trial % 3);
        const PolicyContext context = policyContext(s, kPredictedCovariance);
        MiaPolicy mia(PolicySetup{s, 0});
        const HeadingDecision d = mia.decide(context);
        checkDecisionShape(context, d);
        QCOMPARE(d.priorFallbacks, 0);
        QCOMPARE(d.costKind, CostKind::LogDet);
        QCOMPARE(d.cost, miiCost(context, d.headingsRad, std::vector<char>(context.targets.size(), 0)));
        double direct = 0.0;
        for (int t = 0; t < context.targetCount(); ++t)
            direct += context.targets[t].weight * std::log(detPhi(context, d.headingsRad, t));
        QVERIFY2(std::abs(d.cost - direct) <= 1e-6 * (1.0 + std::abs(direct)),
                 qPrintable(QString::asprintf("cost %.12g, sum w ln det Phi %.12g", d.cost, direct)));
    }
}

void TestMia::neverNaN()
{
    std::mt19937 rng(13);
    // A receiver one step from the target: one sample heading flies onto it (channel left out).
    {
        Scenario s = randomScenario(rng, 5000.0, 6000.0);
        const Vec2 target = s.targets[0].positionM;
        s.receivers[0].positionM = target - Receiver{}.speedMps * unitVector(0.0);
        s.receivers[0].maxTurnDegPerStep = 180.0;
        const PolicyContext context = policyContext(s, kPredictedCovariance);
        MiaPolicy mia(PolicySetup{s, 0});
        const HeadingDecision d = mia.decide(context);
        checkDecisionShape(context, d);
    }
    // The target on the transmitter: no usable channel at all, prior form for the target.
    {
        Scenario s = randomScenario(rng, 5000.0, 6000.0);
        s.targets[0].positionM = s.transmitters[0].positionM;
        s.targets[0].speedMps = 0.0;
        const PolicyContext context = policyContext(s, kPredictedCovariance);
        MiaPolicy mia(PolicySetup{s, 0});
        const HeadingDecision d = mia.decide(context);
        checkDecisionShape(context, d);
        QCOMPARE(d.priorFallbacks, 1);
        QVERIFY(std::isfinite(d.cost));
        // Nothing to gain anywhere (the fit is flat): the receivers fly straight on.
        QVERIFY(d.headingsRad == context.previousHeadings());
    }
    // No transmitter, no target, all receivers fixed.
    {
        Scenario s = randomScenario(rng, 5000.0, 6000.0);
        s.transmitters.clear();
        PolicyContext context = policyContext(s, kPredictedCovariance);
        MiaPolicy noTransmitter(PolicySetup{s, 0});
        checkDecisionShape(context, noTransmitter.decide(context));

        Scenario empty = randomScenario(rng, 5000.0, 6000.0);
        empty.targets.clear();
        context = policyContext(empty, kPredictedCovariance);
        MiaPolicy noTarget(PolicySetup{empty, 0});
        const HeadingDecision d = noTarget.decide(context);
        checkDecisionShape(context, d);

        Scenario fixed = randomScenario(rng, 5000.0, 6000.0);
        for (Receiver &r : fixed.receivers)
            r.mobile = false;
        context = policyContext(fixed, kPredictedCovariance);
        MiaPolicy allFixed(PolicySetup{fixed, 0});
        const HeadingDecision f = allFixed.decide(context);
        checkDecisionShape(context, f);
        QVERIFY(f.headingsRad == context.previousHeadings());
    }
    // One policy object across contexts of different transmitter counts.
    {
        const Scenario one = randomScenario(rng, 5000.0, 30000.0, 1);
        const Scenario two = randomScenario(rng, 5000.0, 30000.0, 2);
        MiaPolicy mia(PolicySetup{one, 0});
        for (const Scenario *s : {&one, &two, &one}) {
            const PolicyContext context = policyContext(*s, kPredictedCovariance);
            const HeadingDecision d = mia.decide(context);
            checkDecisionShape(context, d);
            QVERIFY(std::isfinite(d.cost));
        }
    }
}

QTEST_GUILESS_MAIN(TestMia)
#include "tst_mia.moc"
