// ECM and MII (MODEL.md 7.1, 7.2, 7.6, 8) against independent derivations: the grid against a
// brute-force loop over every combination scored with ecmCost/miiCost, quasi-Newton against the
// fine grid, the turn limit and the standoff, the prior-form fallback, and no NaN ever.
#include "policy/EcmPolicy.h"
#include "filter/Ekf.h"
#include "policy/HeadingGrid.h"
#include "policy/HeadingQuasiNewton.h"
#include "policy/MiiPolicy.h"
#include "policy/PolicyObjectives.h"
#include "policy/PolicyRegistry.h"
#include "radar/RadarEquation.h"
#include "TestSupport.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <QtTest>

#include <cmath>
#include <limits>
#include <memory>
#include <random>

using namespace msts;

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Two costs are the same to this relative tolerance. The grid and the brute force build their
// candidates with different rounding (1e-16 rad), and ln det Phi of an ill-conditioned Phi moves
// by 1e-9 under that; neighbouring grid points differ by far more than 1e-7.
constexpr double kSameCost = 1e-7;

// The policy's view of a scenario, built the way the simulation builds it: receivers at k-1,
// transmitters at k, the predicted targets (x, P, P^-1, weight), radar constants indexed
// (t * M + j) * N + i, A = transitionMatrix(dt), Q the filter's process noise.
PolicyContext contextFromScenario(const Scenario &scenario, const std::vector<Vec4> &x, const std::vector<Mat4> &P)
{
    PolicyContext c;
    c.stepS = scenario.time.stepS;
    for (const Receiver &r : scenario.receivers) {
        ReceiverKinematics k;
        k.positionM = r.positionM;
        k.headingRad = degToRad(r.headingDeg);
        k.speedMps = r.speedMps;
        k.velocityMps = r.mobile ? Vec2(r.speedMps * unitVector(k.headingRad)) : Vec2::Zero();
        k.maxTurnRad = degToRad(r.maxTurnDegPerStep);
        k.mobile = r.mobile;
        c.receivers.push_back(k);
    }
    for (const Transmitter &t : scenario.transmitters)
        c.transmitters.push_back({t.positionM, t.velocityMps});
    for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
        PredictedTarget p;
        p.x = x[t];
        p.P = P[t];
        p.information = P[t].llt().solve(Mat4::Identity());
        p.weight = scenario.targets[t].weight;
        c.targets.push_back(p);
    }
    for (const Target &target : scenario.targets)
        for (const Transmitter &tx : scenario.transmitters)
            for (const Receiver &rx : scenario.receivers)
                c.radar.push_back(makeChannelRadar(tx, rx, target, scenario));
    c.A = transitionMatrix(scenario.time.stepS);
    c.Q = scenario.filter.processNoise.asDiagonal();
    c.ecmWeights = scenario.policy.ecmWeights;
    c.standoffM = scenario.policy.standoffM;
    return c;
}

// A scenario and the predictions a policy sees.
struct Case {
    Scenario scenario;
    std::vector<Vec4> x;
    std::vector<Mat4> P;
    PolicyContext context() const { return contextFromScenario(scenario, x, P); }
};

double uniform(std::mt19937_64 &rng, double lo, double hi)
{
    return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Mat4 randomCovariance(std::mt19937_64 &rng)
{
    std::normal_distribution<double> normal;
    Mat4 L;
    for (int r = 0; r < 4; ++r)
        for (int k = 0; k < 4; ++k)
            L(r, k) = normal(rng);
    L.topRows<2>() *= 4.0;
    L.bottomRows<2>() *= 0.5;
    return L * L.transpose() + Vec4(15.0, 15.0, 0.3, 0.3).asDiagonal().toDenseMatrix();
}

struct CaseShape {
    int receivers = 2;
    int fixedReceivers = 0; // the last ones are not mobile
    int transmitters = 1;
    int targets = 1;
    double turnDeg = 20.0;
    int gridPoints = 41;
    double standoffM = 0.0;
};

// Like the paper scenario (sec. 10), perturbed: the transmitter near the origin, the receivers
// around (10, 20) km and (10, 10) km (more on a line below them), the targets around (0, 50) km at
// 100 m/s, random headings and predicted covariances.
Case paperLikeCase(std::mt19937_64 &rng, const CaseShape &shape)
{
    Case c;
    Scenario &s = c.scenario;
    for (int j = 0; j < shape.transmitters; ++j) {
        Transmitter tx;
        tx.positionM = j == 0 ? Vec2(uniform(rng, -2e3, 2e3), uniform(rng, -2e3, 2e3))
                              : Vec2(uniform(rng, 20e3, 30e3), uniform(rng, -5e3, 5e3));
        s.transmitters.push_back(tx);
    }
    for (int i = 0; i < shape.receivers; ++i) {
        Receiver rx;
        const Vec2 nominal = i == 0 ? Vec2(10e3, 20e3) : Vec2(10e3, 10e3 - 8e3 * (i - 1));
        rx.positionM = nominal + Vec2(uniform(rng, -5e3, 5e3), uniform(rng, -5e3, 5e3));
        rx.headingDeg = uniform(rng, -180.0, 180.0);
        rx.maxTurnDegPerStep = shape.turnDeg;
        rx.mobile = i < shape.receivers - shape.fixedReceivers;
        s.receivers.push_back(rx);
    }
    for (int t = 0; t < shape.targets; ++t) {
        Target target;
        target.positionM = Vec2(0.0, 50e3) + Vec2(uniform(rng, -10e3, 10e3), uniform(rng, -10e3, 10e3));
        target.headingDeg = uniform(rng, -180.0, 180.0);
        target.weight = t == 0 ? 1.0 : uniform(rng, 0.5, 2.0);
        s.targets.push_back(target);
        c.x.push_back(target.initialState());
        c.P.push_back(randomCovariance(rng));
    }
    s.policy.gridPoints = shape.gridPoints;
    s.policy.standoffM = shape.standoffM;
    return c;
}

// Close to a target for the standoff (d_min = 2 km, V dt = 113 m): receiver 0 at 2.02..2.1 km,
// flying roughly at the target, so part of its turn box is forbidden; receiver 1 at 1.2..1.8 km,
// where no heading keeps 2 km; receiver 2 (if any) far away.
Case standoffCase(std::mt19937_64 &rng, int receivers)
{
    CaseShape shape;
    shape.receivers = receivers;
    shape.standoffM = 2000.0;
    Case c = paperLikeCase(rng, shape);
    const Vec2 target = c.scenario.targets[0].positionM;
    auto placeAt = [&](Receiver &rx, double distanceM) {
        const double bearing = uniform(rng, -kPi, kPi);
        rx.positionM = target + distanceM * unitVector(bearing);
        rx.headingDeg = radToDeg(wrapAngle(bearing + kPi + degToRad(uniform(rng, -15.0, 15.0))));
    };
    placeAt(c.scenario.receivers[0], uniform(rng, 2020.0, 2100.0));
    if (receivers > 1)
        placeAt(c.scenario.receivers[1], uniform(rng, 1200.0, 1800.0));
    return c;
}

std::unique_ptr<HeadingPolicy> makeEcmOrMii(const QString &policy, const Scenario &scenario, SolverKind solver)
{
    Scenario s = scenario;
    s.policy.solver = solver;
    const PolicySetup setup{s, 0};
    if (policy == QLatin1String("ecm"))
        return std::make_unique<EcmPolicy>(setup);
    return std::make_unique<MiiPolicy>(setup);
}

// The grid of MODEL.md 7.1/7.6 written out again: theta_prev + C (2k/(G-1) - 1), k = 0..G-1, the
// last dropped at C = 180 deg; standoff-breaking candidates dropped, the farthest heading if none.
std::vector<double> independentCandidates(const PolicyContext &c, int i, int G)
{
    const ReceiverKinematics &r = c.receivers[i];
    std::vector<double> out;
    if (r.maxTurnRad <= 0.0 || G == 1) {
        out.push_back(r.headingRad);
    } else {
        const bool full = r.maxTurnRad >= kPi - 1e-12;
        const double C = full ? kPi : r.maxTurnRad;
        for (int k = 0; k < (full ? G - 1 : G); ++k)
            out.push_back(r.headingRad + C * (2.0 * k / (G - 1) - 1.0));
    }
    if (c.standoffM > 0.0) {
        std::vector<double> kept;
        for (double h : out)
            if (c.standoffMargin(i, h) >= 0.0)
                kept.push_back(h);
        if (kept.empty())
            kept.push_back(c.farthestHeading(i));
        out = kept;
    }
    return out;
}

struct BruteForce {
    std::vector<double> headings;
    double best = kInfinity; // ECM: smallest cost; MII: largest (as the cost is)
    double tolerance = 0.0;  // kSameCost and, for MII, the rounding of log det at the best
    bool nearTie = false;    // another combination within kSameCost of the best
    std::vector<char> forms; // MII: the forms used
};

// The largest condition number of the targets' Phi at the given headings, scaled to a unit
// diagonal: what limits the accuracy of log det (diagonal scaling only shifts it).
double informationCondition(const PolicyContext &c, const std::vector<double> &headings)
{
    double worst = 1.0;
    for (int t = 0; t < c.targetCount(); ++t) {
        Mat4 phi = Mat4::Zero();
        for (int i = 0; i < c.receiverCount(); ++i)
            phi += c.receiverInformation(t, i, headings[i]);
        const Vec4 scale = phi.diagonal().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
        const Eigen::SelfAdjointEigenSolver<Mat4> eigen(scale.asDiagonal() * phi * scale.asDiagonal());
        const Vec4 lambda = eigen.eigenvalues().cwiseAbs();
        worst = std::max(worst, lambda.maxCoeff() / std::max(lambda.minCoeff(), 1e-300));
    }
    return worst;
}

// Every combination in row-major order (first mobile receiver slowest), the first strict optimum.
BruteForce bruteForce(const PolicyContext &c, int G, bool ecm)
{
    const std::vector<int> mobile = c.mobileReceivers();
    std::vector<std::vector<double>> candidates;
    for (int i : mobile)
        candidates.push_back(independentCandidates(c, i, G));
    BruteForce result;
    result.forms = miiPriorForms(c);
    for (int attempt = 0; attempt < 2; ++attempt) {
        std::vector<double> values;
        std::vector<std::vector<double>> points;
        std::vector<std::size_t> index(mobile.size(), 0);
        for (;;) {
            std::vector<double> h = c.previousHeadings();
            for (std::size_t l = 0; l < mobile.size(); ++l)
                h[mobile[l]] = candidates[l][index[l]];
            values.push_back(ecm ? ecmCost(c, h) : miiCost(c, h, result.forms));
            points.push_back(h);
            int l = static_cast<int>(mobile.size()) - 1;
            while (l >= 0 && ++index[l] == candidates[l].size()) {
                index[l] = 0;
                --l;
            }
            if (l < 0)
                break;
        }
        std::size_t bestIndex = 0;
        bool found = false;
        for (std::size_t n = 0; n < values.size(); ++n) {
            const double v = ecm ? values[n] : -values[n];
            if (std::isfinite(v) && (!found || v < (ecm ? values[bestIndex] : -values[bestIndex]))) {
                bestIndex = n;
                found = true;
            }
        }
        if (!found && !ecm && attempt == 0) {
            result.forms.assign(c.targets.size(), 1); // every combination -inf: the prior form
            continue;
        }
        result.headings = points[bestIndex];
        result.best = values[bestIndex];
        const double same = kSameCost * std::max(1.0, std::abs(result.best));
        // MII's log det is evaluated to about eps cond(Phi) (scaled; a pair of channels can
        // give 1e9), so the grid's table sums and miiCost's sums, added in other orders, may rank
        // two combinations that close either way.
        result.tolerance = same;
        if (!ecm)
            result.tolerance += 16.0 * std::numeric_limits<double>::epsilon() * informationCondition(c, result.headings);
        for (std::size_t n = 0; n < values.size(); ++n)
            if (n != bestIndex && points[n] != points[bestIndex] && std::abs(values[n] - result.best) <= same)
                result.nearTie = true;
        break;
    }
    return result;
}

bool insideTurnBoxes(const PolicyContext &c, const std::vector<double> &h, QString *why)
{
    if (h.size() != c.receivers.size()) {
        *why = QStringLiteral("%1 headings for %2 receivers").arg(h.size()).arg(c.receivers.size());
        return false;
    }
    for (int i = 0; i < c.receiverCount(); ++i) {
        const ReceiverKinematics &r = c.receivers[i];
        if (!std::isfinite(h[i])) {
            *why = QStringLiteral("receiver %1: heading not finite").arg(i);
            return false;
        }
        if (!r.mobile && h[i] != r.headingRad) {
            *why = QStringLiteral("fixed receiver %1 changed heading").arg(i);
            return false;
        }
        if (std::abs(wrapAngle(h[i] - r.headingRad)) > r.maxTurnRad + 1e-12) {
            *why = QStringLiteral("receiver %1 turned %2 deg, limit %3")
                       .arg(i)
                       .arg(radToDeg(wrapAngle(h[i] - r.headingRad)))
                       .arg(radToDeg(r.maxTurnRad));
            return false;
        }
    }
    return true;
}

// The variable part of ECM: the cost without sum_t w_t tr(W Q), so that 1% means something.
double ecmVariablePart(const PolicyContext &c, double cost)
{
    double constant = 0.0;
    for (const PredictedTarget &t : c.targets)
        constant += t.weight * (c.ecmWeights.asDiagonal() * c.Q).trace();
    return cost - constant;
}

SymmetricPacked4 packed(const Mat4 &m)
{
    return packSymmetric(m);
}

} // namespace

class TestEcmMii : public QObject {
    Q_OBJECT

private slots:
    void packedKernelsMatchEigen();
    void turnBoxCandidates();
    void coarseGridSize();
    void gridMatchesBruteForce_data();
    void gridMatchesBruteForce();
    void exactTiesGoToTheFirstCandidate();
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

void TestEcmMii::packedKernelsMatchEigen()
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

void TestEcmMii::turnBoxCandidates()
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

void TestEcmMii::coarseGridSize()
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

void TestEcmMii::gridMatchesBruteForce_data()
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

void TestEcmMii::gridMatchesBruteForce()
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

void TestEcmMii::exactTiesGoToTheFirstCandidate()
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
            const std::vector<double> pass = coordinateCoarsePass(context, problem, cost, straight, 41);
            const double chosen = ecm ? d.cost : -d.cost;
            QVERIFY(chosen <= cost(straight, nullptr));
            QVERIFY(chosen <= cost(pass, nullptr));
            QVERIFY(cost(pass, nullptr) <= cost(straight, nullptr));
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
