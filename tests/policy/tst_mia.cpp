// MIA (MODEL.md 7.3, 7.6, 8) against independent derivations: the harmonic fit against det Phi
// computed directly, the root-based arc maximiser and the log-sum maximiser against dense
// searches, and the policy's headings against a brute-force MII grid written out here.
#include "filter/Ekf.h"
#include "policy/MiaPolicy.h"
#include "policy/PolicyObjectives.h"
#include "policy/PolicyRegistry.h"
#include "radar/RadarEquation.h"
#include "TestSupport.h"
#include "policy/TrigonometricFit.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

using namespace msts;

namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// The view a policy gets at step k, built from a scenario the way MODEL.md 7 describes it: the
// receivers at k-1 (their file positions and headings), the transmitters at k, the targets'
// predictions (here: the file's initial states with the given covariance).
PolicyContext contextFromScenario(const Scenario &scenario, const Mat4 &covariance = Mat4::Identity(), int k = 1)
{
    PolicyContext context;
    context.stepS = scenario.time.stepS;
    for (const Receiver &r : scenario.receivers) {
        ReceiverKinematics rx;
        rx.positionM = r.positionM;
        rx.headingRad = degToRad(r.headingDeg);
        rx.speedMps = r.speedMps;
        rx.velocityMps = r.mobile ? Vec2(r.speedMps * unitVector(rx.headingRad)) : Vec2::Zero();
        rx.maxTurnRad = degToRad(r.maxTurnDegPerStep);
        rx.mobile = r.mobile;
        context.receivers.push_back(rx);
    }
    for (const Transmitter &tx : scenario.transmitters)
        context.transmitters.push_back({Vec2(tx.positionM + scenario.time.timeAt(k) * tx.velocityMps), tx.velocityMps});
    for (const Target &t : scenario.targets) {
        PredictedTarget p;
        p.x = t.initialState();
        p.P = covariance;
        p.information = covariance.inverse();
        p.weight = t.weight;
        context.targets.push_back(p);
    }
    const std::size_t N = scenario.receivers.size();
    const std::size_t M = scenario.transmitters.size();
    context.radar.resize(scenario.targets.size() * M * N);
    for (std::size_t t = 0; t < scenario.targets.size(); ++t)
        for (std::size_t j = 0; j < M; ++j)
            for (std::size_t i = 0; i < N; ++i)
                context.radar[(t * M + j) * N + i] =
                    makeChannelRadar(scenario.transmitters[j], scenario.receivers[i], scenario.targets[t], scenario);
    context.A = transitionMatrix(scenario.time.stepS);
    context.Q = Mat4(scenario.filter.processNoise.asDiagonal());
    context.standoffM = scenario.policy.standoffM;
    return context;
}

// The paper scenario (MODEL.md 10).
Scenario paperScenario()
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

const Mat4 kPredictedCovariance = Vec4(400.0, 400.0, 9.0, 9.0).asDiagonal();

// A paper-like scenario at random: the target somewhere 20-80 km from the base, receivers at
// ranges in [minRangeM, maxRangeM] from it with random headings; `transmitters` transmitters (the
// first at the origin, the others elsewhere, one of them moving).
Scenario randomScenario(std::mt19937 &rng, double minRangeM, double maxRangeM, int transmitters = 1,
                        int receivers = 2, int targets = 1)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
    Scenario s;
    s.policy.miaSamples = 0; // auto
    for (int j = 0; j < transmitters; ++j) {
        Transmitter tx;
        if (j > 0) {
            tx.positionM = {uniform(-40000.0, 40000.0), uniform(-20000.0, 20000.0)};
            tx.carrierHz = 9e9 + 0.5e9 * j;
            if (j == 1)
                tx.velocityMps = {60.0, -20.0};
        }
        s.transmitters.push_back(tx);
    }
    const Vec2 firstTarget = uniform(20000.0, 80000.0) * unitVector(uniform(0.2, kPi - 0.2));
    for (int t = 0; t < targets; ++t) {
        Target target;
        const Vec2 offset = t == 0 ? Vec2::Zero() : Vec2(uniform(-8000.0, 8000.0), uniform(-8000.0, 8000.0));
        target.positionM = firstTarget + offset;
        target.headingDeg = uniform(-180.0, 180.0);
        target.speedMps = uniform(50.0, 150.0);
        target.rcsM2 = uniform(30.0, 300.0);
        target.weight = t == 0 ? 1.0 : uniform(0.3, 2.0);
        s.targets.push_back(target);
    }
    for (int i = 0; i < receivers; ++i) {
        Receiver r;
        r.positionM = firstTarget + uniform(minRangeM, maxRangeM) * unitVector(uniform(-kPi, kPi));
        r.headingDeg = uniform(-180.0, 180.0);
        s.receivers.push_back(r);
    }
    return s;
}

// A determinant that survives Phi's conditioning (position and velocity information differ by
// ~1e8; det Phi can be 1e-12 of the diagonal's product): LU with full pivoting on the
// symmetrically equilibrated matrix. (Matrix4d::determinant(), a cofactor expansion, returns
// rounding noise on such matrices.)
double accurateDeterminant(const Mat4 &matrix)
{
    const Vec4 d = matrix.diagonal().cwiseAbs().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    const Mat4 equilibrated = d.asDiagonal() * matrix * d.asDiagonal();
    return equilibrated.fullPivLu().determinant() / (d.prod() * d.prod());
}

// det of the sum over receivers' Phi at the given headings, for target t, from informationAt.
double detPhi(const PolicyContext &context, const std::vector<double> &headings, int target = 0,
              bool priorForm = false)
{
    Mat4 phi = informationAt(context, headings)[target];
    if (priorForm)
        phi += context.targets[target].information;
    return accurateDeterminant(phi);
}

// The series a0 + sum (a_m cos m theta + b_m sin m theta), written out independently.
double seriesAt(const Eigen::VectorXd &c, double theta)
{
    double v = c[0];
    for (int m = 1; 2 * m < c.size(); ++m)
        v += c[2 * m - 1] * std::cos(m * theta) + c[2 * m] * std::sin(m * theta);
    return v;
}
double seriesSlopeAt(const Eigen::VectorXd &c, double theta)
{
    double v = 0.0;
    for (int m = 1; 2 * m < c.size(); ++m)
        v += m * (c[2 * m] * std::cos(m * theta) - c[2 * m - 1] * std::sin(m * theta));
    return v;
}

// Least squares by QR on the design matrix: the reference for TrigonometricFit.
Eigen::VectorXd leastSquaresFit(const Eigen::VectorXd &samples, int harmonics)
{
    const int L = static_cast<int>(samples.size());
    Eigen::MatrixXd design(L, 2 * harmonics + 1);
    for (int l = 0; l < L; ++l) {
        const double theta = 2.0 * kPi * l / L;
        design(l, 0) = 1.0;
        for (int m = 1; m <= harmonics; ++m) {
            design(l, 2 * m - 1) = std::cos(m * theta);
            design(l, 2 * m) = std::sin(m * theta);
        }
    }
    return design.colPivHouseholderQr().solve(samples);
}

Eigen::VectorXd randomCoefficients(std::mt19937 &rng, int harmonics, double topScale = 1.0)
{
    std::normal_distribution<double> normal;
    Eigen::VectorXd c(2 * harmonics + 1);
    for (int k = 0; k < c.size(); ++k)
        c[k] = normal(rng);
    if (harmonics > 0) {
        c[2 * harmonics - 1] *= topScale;
        c[2 * harmonics] *= topScale;
    }
    return c;
}

bool insideArcs(double theta, const std::vector<HeadingInterval> &arcs, double slack = 1e-12)
{
    for (const HeadingInterval &a : arcs)
        if (theta >= a.loRad - slack && theta <= a.hiRad + slack)
            return true;
    return false;
}

// Dense search of f over the arcs with `points` points per arc (ends included).
template <typename F>
double denseMaximum(const std::vector<HeadingInterval> &arcs, int points, F f)
{
    double best = kNegInf;
    for (const HeadingInterval &a : arcs)
        for (int s = 0; s < points; ++s) {
            const double v = f(a.loRad + (a.hiRad - a.loRad) * s / (points - 1));
            if (v > best)
                best = v;
        }
    return best;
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

ArcMaximiser::RootFinder rootFinder(bool companion)
{
    return companion ? ArcMaximiser::RootFinder::Companion : ArcMaximiser::RootFinder::Aberth;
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
    void pseudoInverseMatchesLeastSquares_data();
    void pseudoInverseMatchesLeastSquares();
    void fitReproducesDeterminant_data();
    void fitReproducesDeterminant();
    void stationaryHeadingsAreTheDerivativesZeros_data();
    void stationaryHeadingsAreTheDerivativesZeros();
    void multipleStationaryPointsAreFound();
    void stationaryPointsCloserThanTheScanAreFound();
    void narrowArcsAgreeWithTheCompanionRoots();
    void arcMaximiserMatchesDenseSearch_data();
    void arcMaximiserMatchesDenseSearch();
    void logSumMaximiserMatchesDenseSearch_data();
    void logSumMaximiserMatchesDenseSearch();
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
    const Scenario s = paperScenario();
    const std::unique_ptr<HeadingPolicy> policy = makePolicy("mia", PolicySetup{s, 0});
    QVERIFY(policy != nullptr);
    QVERIFY(dynamic_cast<MiaPolicy *>(policy.get()) != nullptr);
    QVERIFY(policy->movesReceivers());
}

void TestMia::pseudoInverseMatchesLeastSquares_data()
{
    QTest::addColumn<int>("samples");
    QTest::addColumn<int>("harmonics");
    QTest::newRow("paper: L=10, 2 harmonics") << 10 << 2;
    QTest::newRow("L=10, 4 harmonics") << 10 << 4;
    QTest::newRow("L=14, 6 harmonics") << 14 << 6;
    QTest::newRow("L=5, 2 harmonics (square)") << 5 << 2;
}

void TestMia::pseudoInverseMatchesLeastSquares()
{
    QFETCH(int, samples);
    QFETCH(int, harmonics);
    const TrigonometricFit fit(samples, harmonics);
    QCOMPARE(fit.sampleCount(), samples);
    QCOMPARE(fit.coefficientCount(), 2 * harmonics + 1);
    QCOMPARE(fit.pseudoInverse().rows(), Eigen::Index(2 * harmonics + 1));
    QCOMPARE(fit.pseudoInverse().cols(), Eigen::Index(samples));
    std::mt19937 rng(7);
    std::normal_distribution<double> normal;
    for (int trial = 0; trial < 20; ++trial) {
        Eigen::VectorXd y(samples);
        for (int l = 0; l < samples; ++l)
            y[l] = normal(rng);
        Eigen::VectorXd c(fit.coefficientCount());
        fit.fit(y, c);
        const Eigen::VectorXd reference = leastSquaresFit(y, harmonics);
        QVERIFY2((c - reference).norm() <= 1e-10 * (1.0 + reference.norm()),
                 qPrintable(QString::asprintf("trial %d: |c - c_qr| = %g", trial, (c - reference).norm())));
        // A series of the model's own order is reproduced exactly.
        const Eigen::VectorXd truth = randomCoefficients(rng, harmonics);
        for (int l = 0; l < samples; ++l)
            y[l] = seriesAt(truth, fit.sampleHeadingRad(l));
        fit.fit(y, c);
        QVERIFY((c - truth).norm() <= 1e-10 * truth.norm());
    }
}

void TestMia::fitReproducesDeterminant_data()
{
    // The far-field claim of MODEL.md 7.3, measured: |fit - det Phi| over the whole circle, as a
    // fraction of the circle's largest det Phi (a pointwise relative error is meaningless near the
    // double zeros that det Phi = det(H)^2 / det(R) has wherever det H changes sign). With one
    // transmitter, geometries whose Phi is nearly singular (det Phi below 1e-8 of the product of
    // its diagonal: position and velocity information almost collinear) carry sizeable higher
    // harmonics below ~300 V dt, so there only a fraction is required; better-conditioned ones
    // and two transmitters must always be within 1%.
    QTest::addColumn<int>("transmitters");
    QTest::addColumn<double>("rangeInSteps"); // d_r in units of V dt
    QTest::addColumn<double>("requiredFraction");
    QTest::newRow("1 tx, d_r >= 20 V dt") << 1 << 20.0 << 0.85;
    QTest::newRow("1 tx, d_r >= 50 V dt") << 1 << 50.0 << 0.9;
    QTest::newRow("1 tx, d_r >= 100 V dt") << 1 << 100.0 << 0.95;
    QTest::newRow("1 tx, d_r >= 300 V dt") << 1 << 300.0 << 0.97;
    QTest::newRow("2 tx, d_r >= 20 V dt") << 2 << 20.0 << 1.0;
    QTest::newRow("2 tx, d_r >= 100 V dt") << 2 << 100.0 << 1.0;
}

void TestMia::fitReproducesDeterminant()
{
    QFETCH(int, transmitters);
    QFETCH(double, rangeInSteps);
    QFETCH(double, requiredFraction);
    std::mt19937 rng(static_cast<unsigned>(11 + transmitters * 1000 + rangeInSteps));
    const double step = Receiver{}.speedMps * 1.0; // V dt
    constexpr int kProbes = 720;                    // (p + 1/2) 2 pi / 720: never a sample heading
    int cases = 0, within = 0, wellConditioned = 0;
    std::vector<double> errors;
    for (int trial = 0; trial < 60; ++trial) {
        const Scenario s = randomScenario(rng, rangeInSteps * step, 1.5 * rangeInSteps * step, transmitters);
        const PolicyContext context = contextFromScenario(s, kPredictedCovariance);
        const int L = s.policy.resolvedMiaSamples(transmitters);
        const TrigonometricFit fit(L, 2 * transmitters);
        for (int i = 0; i < 2; ++i) {
            // Receiver i on the sample headings, the other at its previous heading (Jacobi).
            std::vector<double> headings = context.previousHeadings();
            Eigen::VectorXd samples(L);
            for (int l = 0; l < L; ++l) {
                headings[i] = 2.0 * kPi * l / L;
                samples[l] = detPhi(context, headings);
            }
            Eigen::VectorXd c(fit.coefficientCount());
            fit.fit(samples, c);
            double maxDet = 0.0, maxError = 0.0, hadamardAtMax = 0.0;
            for (int p = 0; p < kProbes; ++p) {
                headings[i] = 2.0 * kPi * (p + 0.5) / kProbes;
                const Mat4 phi = informationAt(context, headings)[0];
                const double direct = accurateDeterminant(phi);
                if (direct > maxDet) {
                    maxDet = direct;
                    hadamardAtMax = direct / phi.diagonal().prod();
                }
                maxError = std::max(maxError, std::abs(seriesAt(c, headings[i]) - direct));
            }
            QVERIFY(maxDet > 0.0);
            const double error = maxError / maxDet;
            ++cases;
            errors.push_back(error);
            within += error <= 0.01 ? 1 : 0;
            if (hadamardAtMax >= 1e-8) {
                ++wellConditioned;
                QVERIFY2(error <= 0.01, qPrintable(QString::asprintf("trial %d receiver %d: fit off by %.3f%% of max "
                                                                     "det Phi (det Phi / prod diag = %.2g)",
                                                                     trial, i, 100.0 * error, hadamardAtMax)));
            }
        }
    }
    std::sort(errors.begin(), errors.end());
    qInfo("fit error / max det Phi: median %.4f%%, worst %.4f%%; within 1%%: %d of %d (%d well conditioned)",
          100.0 * errors[errors.size() / 2], 100.0 * errors.back(), within, cases, wellConditioned);
    QVERIFY2(within >= requiredFraction * cases,
             qPrintable(QString::asprintf("only %d of %d geometries within 1%%", within, cases)));
    QVERIFY(errors[errors.size() / 2] <= 0.002); // and typically far better
}

void TestMia::stationaryHeadingsAreTheDerivativesZeros_data()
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

void TestMia::stationaryHeadingsAreTheDerivativesZeros()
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

void TestMia::multipleStationaryPointsAreFound()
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

void TestMia::stationaryPointsCloserThanTheScanAreFound()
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

void TestMia::narrowArcsAgreeWithTheCompanionRoots()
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

void TestMia::arcMaximiserMatchesDenseSearch_data()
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

void TestMia::arcMaximiserMatchesDenseSearch()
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

void TestMia::logSumMaximiserMatchesDenseSearch_data()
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

void TestMia::logSumMaximiserMatchesDenseSearch()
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
        const PolicyContext context = contextFromScenario(s, kPredictedCovariance);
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
    Scenario s = paperScenario();
    s.targets[0].headingDeg = targetHeadingDeg;
    PolicyContext context = contextFromScenario(s, kPredictedCovariance);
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
        const PolicyContext context = contextFromScenario(s, kPredictedCovariance);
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
        const PolicyContext context = contextFromScenario(s, kPredictedCovariance);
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
        const PolicyContext context = contextFromScenario(s, kPredictedCovariance);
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
        const PolicyContext context = contextFromScenario(s, broadCovariance);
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
        const PolicyContext context = contextFromScenario(s, kPredictedCovariance);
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
        const PolicyContext context = contextFromScenario(s, kPredictedCovariance);
        MiaPolicy mia(PolicySetup{s, 0});
        const HeadingDecision d = mia.decide(context);
        checkDecisionShape(context, d);
    }
    // The target on the transmitter: no usable channel at all, prior form for the target.
    {
        Scenario s = randomScenario(rng, 5000.0, 6000.0);
        s.targets[0].positionM = s.transmitters[0].positionM;
        s.targets[0].speedMps = 0.0;
        const PolicyContext context = contextFromScenario(s, kPredictedCovariance);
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
        PolicyContext context = contextFromScenario(s, kPredictedCovariance);
        MiaPolicy noTransmitter(PolicySetup{s, 0});
        checkDecisionShape(context, noTransmitter.decide(context));

        Scenario empty = randomScenario(rng, 5000.0, 6000.0);
        empty.targets.clear();
        context = contextFromScenario(empty, kPredictedCovariance);
        MiaPolicy noTarget(PolicySetup{empty, 0});
        const HeadingDecision d = noTarget.decide(context);
        checkDecisionShape(context, d);

        Scenario fixed = randomScenario(rng, 5000.0, 6000.0);
        for (Receiver &r : fixed.receivers)
            r.mobile = false;
        context = contextFromScenario(fixed, kPredictedCovariance);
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
            const PolicyContext context = contextFromScenario(*s, kPredictedCovariance);
            const HeadingDecision d = mia.decide(context);
            checkDecisionShape(context, d);
            QVERIFY(std::isfinite(d.cost));
        }
    }
}

QTEST_GUILESS_MAIN(TestMia)
#include "tst_mia.moc"
