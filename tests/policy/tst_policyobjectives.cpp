// The optimising policies' costs (MODEL.md 7.1, 7.2, 8) against independent derivations: the
// analytic gradients (eq. 19 and tr(M^-1 dPhi)) and the per-channel dPhi against central finite
// differences at random geometries, with the accuracy floor on and off; the ECM value against the
// covariance form of the EKF update; the MII value against a stacked H^T R^-1 H.
#include "filter/Ekf.h"
#include "MatrixCompare.h"
#include "policy/PolicyObjectives.h"
#include "radar/RadarEquation.h"
#include "TestSupport.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <QtTest>

#include <cmath>
#include <limits>
#include <random>

using namespace msts;

namespace {

// Finite-difference steps. Phi itself is formed without cancellation, so its derivative is
// checked with a plain central difference at 1e-6 rad. The costs are not: B = P^-1 + Phi and Phi
// are ill-conditioned (velocity information ~1e5 against position ~1e-2), and their rounding,
// 1e-13 of the cost and far more where Phi is nearly singular, would swamp a 1e-6 step (errors
// ~1e-3 of the gradient there). The costs vary on the scale of a radian (the receiver moves V dt,
// far less than d_r), so they use the five-point stencil at 1e-2 rad, whose truncation error is
// O(h^4); a case counts only where the stencils at h and h/2 agree to a tenth of the tolerance
// (the finite difference is then resolved), and three in four must be.
constexpr double kStepRad = 1e-6;
constexpr double kCostStepRad = 1e-2;
constexpr double kRelativeTolerance = 1e-5;
// Above this condition number the cost's rounding is beyond any finite difference.
constexpr double kMaxCondition = 1e10;

struct RandomCase {
    Scenario scenario;
    std::vector<Vec4> x;
    std::vector<Mat4> P;
    std::vector<double> headingsRad;
};

Vec2 uniformPoint(std::mt19937_64 &rng, double halfWidthM)
{
    std::uniform_real_distribution<double> u(-halfWidthM, halfWidthM);
    return {u(rng), u(rng)};
}

// A random geometry: receivers and transmitters within +-40 km, targets at least 3 km from every
// platform, random predicted covariances, random candidate headings; every receiver after the
// first is fixed with probability 0.2.
RandomCase randomCase(std::mt19937_64 &rng, int receivers, int transmitters, int targets, bool movingTransmitter)
{
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal;
    RandomCase c;
    Scenario &s = c.scenario;
    for (int j = 0; j < transmitters; ++j) {
        Transmitter tx;
        tx.positionM = uniformPoint(rng, 20e3);
        tx.carrierHz = 8e9 + 4e9 * unit(rng);
        if (movingTransmitter && j == 0)
            tx.velocityMps = (50.0 + 150.0 * unit(rng)) * unitVector(angle(rng));
        s.transmitters.push_back(tx);
    }
    for (int i = 0; i < receivers; ++i) {
        Receiver rx;
        rx.positionM = uniformPoint(rng, 40e3);
        rx.headingDeg = radToDeg(angle(rng));
        rx.mobile = i == 0 || unit(rng) > 0.2;
        s.receivers.push_back(rx);
    }
    for (int t = 0; t < targets; ++t) {
        Target target;
        for (;;) {
            target.positionM = uniformPoint(rng, 50e3);
            bool clear = true;
            for (const Receiver &rx : s.receivers)
                clear = clear && (target.positionM - rx.positionM).norm() > 3e3;
            for (const Transmitter &tx : s.transmitters)
                clear = clear && (target.positionM - tx.positionM).norm() > 3e3;
            if (clear)
                break;
        }
        target.headingDeg = radToDeg(angle(rng));
        target.speedMps = 50.0 + 100.0 * unit(rng);
        target.weight = t == 0 ? 1.0 : 0.5 + unit(rng);
        s.targets.push_back(target);
        c.x.push_back(target.initialState());
        Mat4 L;
        for (int r = 0; r < 4; ++r)
            for (int k = 0; k < 4; ++k)
                L(r, k) = normal(rng);
        L.topRows<2>() *= 5.0;
        c.P.push_back(L * L.transpose() + Vec4(10.0, 10.0, 0.5, 0.5).asDiagonal().toDenseMatrix());
    }
    s.policy.ecmWeights = {1.0, 1.0, 0.5 + unit(rng), 0.5 + unit(rng)};
    for (const Receiver &rx : s.receivers)
        c.headingsRad.push_back(rx.mobile ? angle(rng) : degToRad(rx.headingDeg));
    return c;
}

void setFloor(Scenario &s, bool on)
{
    // Comparable to the CRB at tens of km (46 m and 0.006 m/s at 50/40 km), so it matters.
    s.measurement.floorDelayS = on ? 1e-7 : 0.0;    // 30 m of range sum
    s.measurement.floorDopplerHz = on ? 0.3 : 0.0; // about 0.009 m/s of range rate
}

using Cost = std::function<double(const std::vector<double> &)>;

// (-f(x+2h) + 8 f(x+h) - 8 f(x-h) + f(x-2h)) / 12h.
double fivePointDifference(const Cost &f, std::vector<double> headings, int i, double h)
{
    const double h0 = headings[i];
    auto at = [&](double offset) {
        headings[i] = h0 + offset;
        return f(headings);
    };
    return (-at(2.0 * h) + 8.0 * at(h) - 8.0 * at(-h) + at(-2.0 * h)) / (12.0 * h);
}

struct GradientCheck {
    QString mismatch; // empty: every resolved receiver agrees
    int resolved = 0;
    int unresolved = 0;
};

// |analytic - fd| within the relative tolerance, with an absolute floor of 1e-9 |f| for
// gradients near zero; a fixed receiver must have an exactly zero gradient.
GradientCheck checkGradient(const std::vector<double> &analytic, const Cost &f, const std::vector<double> &headings,
                            const PolicyContext &context)
{
    GradientCheck check;
    const double value = f(headings);
    const double floor = 1e-9 * std::max(1.0, std::abs(value));
    for (int i = 0; i < context.receiverCount(); ++i) {
        if (!context.receivers[i].mobile) {
            if (analytic[i] != 0.0 && check.mismatch.isEmpty())
                check.mismatch = QStringLiteral("receiver %1 is fixed but has gradient %2").arg(i).arg(analytic[i]);
            continue;
        }
        const double fd = fivePointDifference(f, headings, i, kCostStepRad);
        const double fdHalf = fivePointDifference(f, headings, i, 0.5 * kCostStepRad);
        const double tolerance = kRelativeTolerance * std::abs(fd) + floor;
        if (!(std::abs(fd - fdHalf) <= 0.1 * tolerance)) {
            ++check.unresolved;
            continue;
        }
        ++check.resolved;
        if (!(std::abs(analytic[i] - fd) <= tolerance) && check.mismatch.isEmpty())
            check.mismatch = QStringLiteral("receiver %1: analytic %2, finite difference %3, tolerance %4 (cost %5)")
                                 .arg(i)
                                 .arg(analytic[i], 0, 'g', 12)
                                 .arg(fd, 0, 'g', 12)
                                 .arg(tolerance, 0, 'g', 3)
                                 .arg(value, 0, 'g', 12);
    }
    return check;
}

// The largest 2-norm condition number over the targets of the matrix a cost factorises: B = P^-1 +
// Phi for ECM (all forms set), Phi or P^-1 + Phi for MII. Infinite when it is not positive definite.
double worstCondition(const PolicyContext &context, const std::vector<double> &headings, const std::vector<char> &prior)
{
    const std::vector<Mat4> phi = informationAt(context, headings);
    double worst = 1.0;
    for (int t = 0; t < context.targetCount(); ++t) {
        const Mat4 M = prior[t] ? Mat4(context.targets[t].information + phi[t]) : phi[t];
        const Vec4 eigenvalues = Eigen::SelfAdjointEigenSolver<Mat4>(M, Eigen::EigenvaluesOnly).eigenvalues();
        if (!(eigenvalues(0) > 0.0))
            return std::numeric_limits<double>::infinity();
        worst = std::max(worst, eigenvalues(3) / eigenvalues(0));
    }
    return worst;
}

// The covariance form of the EKF update with every usable channel at the given headings, then
// one prediction: tr(W (A P+ A^T + Q)) per target, the quantity eq. (17) writes in information form.
double ecmByCovarianceForm(const PolicyContext &context, const std::vector<double> &headings)
{
    double total = 0.0;
    for (int t = 0; t < context.targetCount(); ++t) {
        Mat4 P = context.targets[t].P;
        for (int j = 0; j < context.transmitterCount(); ++j)
            for (int i = 0; i < context.receiverCount(); ++i) {
                const ReceiverKinematics rx = context.receiverAt(i, headings[i]);
                const ChannelGeometry g{context.transmitters[j].positionM, context.transmitters[j].velocityMps,
                                        rx.positionM, rx.velocityMps};
                const ChannelEvaluation ch = evaluateChannel(context.channelRadar(t, j, i), context.targets[t].x, g);
                if (!ch.usable)
                    continue;
                const Mat2 S = ch.H * P * ch.H.transpose() + Mat2(ch.rDiag.asDiagonal());
                const Eigen::Matrix<double, 2, 4> KT = S.ldlt().solve(ch.H * P); // K^T = S^-1 H P
                P = P - KT.transpose() * ch.H * P; // sequential channels = the batch update (block-diagonal R)
                P = 0.5 * (P + P.transpose());
            }
        const Mat4 next = context.A * P * context.A.transpose() + context.Q;
        total += context.targets[t].weight * (context.ecmWeights.asDiagonal() * next).trace();
    }
    return total;
}

// ln det of the stacked H^T R^-1 H (optionally plus P^-1), by LU, summed with the weights.
double miiByStackedJacobian(const PolicyContext &context, const std::vector<double> &headings,
                            const std::vector<char> &priorForms)
{
    double total = 0.0;
    for (int t = 0; t < context.targetCount(); ++t) {
        Eigen::MatrixXd H(0, 4);
        Eigen::VectorXd rInverse(0);
        for (int j = 0; j < context.transmitterCount(); ++j)
            for (int i = 0; i < context.receiverCount(); ++i) {
                const ReceiverKinematics rx = context.receiverAt(i, headings[i]);
                const ChannelGeometry g{context.transmitters[j].positionM, context.transmitters[j].velocityMps,
                                        rx.positionM, rx.velocityMps};
                const ChannelEvaluation ch = evaluateChannel(context.channelRadar(t, j, i), context.targets[t].x, g);
                if (!ch.usable)
                    continue;
                H.conservativeResize(H.rows() + 2, 4);
                H.bottomRows<2>() = ch.H;
                rInverse.conservativeResize(rInverse.size() + 2);
                rInverse.tail<2>() = ch.rDiag.cwiseInverse();
            }
        Mat4 M = H.transpose() * rInverse.asDiagonal() * H;
        if (priorForms[t])
            M += context.targets[t].information;
        // Full-pivoting LU: a fixed-size determinant() would expand cofactors, which loses digits
        // on matrices scaled like these (entries from 1e-2 to 1e7).
        total += context.targets[t].weight * std::log(Eigen::FullPivLU<Mat4>(M).determinant());
    }
    return total;
}

} // namespace

class TestPolicyObjectives : public QObject {
    Q_OBJECT

private slots:
    void gradientsMatchFiniteDifferences_data();
    void gradientsMatchFiniteDifferences();
    void channelInformationDerivativeMatchesFiniteDifferences_data();
    void channelInformationDerivativeMatchesFiniteDifferences();
    void ecmEqualsTheCovarianceFormUpdate_data();
    void ecmEqualsTheCovarianceFormUpdate();
    void miiEqualsTheStackedInformation_data();
    void miiEqualsTheStackedInformation();
    void floorLowersTheInformation();
    void priorFormsFollowTheUsableChannels();
};

namespace {

void addGeometryColumns()
{
    QTest::addColumn<int>("receivers");
    QTest::addColumn<int>("transmitters");
    QTest::addColumn<int>("targets");
    QTest::addColumn<bool>("movingTransmitter");
    QTest::addColumn<bool>("floor");
    QTest::addColumn<int>("seed");
    struct Row {
        const char *name;
        int receivers, transmitters, targets;
        bool moving;
    };
    const Row rows[] = {
        {"1rx-1tx-1tgt", 1, 1, 1, false},         {"2rx-1tx-1tgt", 2, 1, 1, false},
        {"3rx-1tx-1tgt", 3, 1, 1, false},         {"2rx-2tx-1tgt-moving", 2, 2, 1, true},
        {"1rx-2tx-2tgt-moving", 1, 2, 2, true},   {"3rx-2tx-2tgt", 3, 2, 2, false},
        {"2rx-1tx-2tgt-moving", 2, 1, 2, true},
    };
    int seed = 11;
    for (const Row &r : rows)
        for (bool floor : {false, true})
            QTest::addRow("%s-%s", r.name, floor ? "floor" : "nofloor")
                << r.receivers << r.transmitters << r.targets << r.moving << floor << seed++;
}

} // namespace

void TestPolicyObjectives::gradientsMatchFiniteDifferences_data()
{
    addGeometryColumns();
}

void TestPolicyObjectives::gradientsMatchFiniteDifferences()
{
    QFETCH(int, receivers);
    QFETCH(int, transmitters);
    QFETCH(int, targets);
    QFETCH(bool, movingTransmitter);
    QFETCH(bool, floor);
    QFETCH(int, seed);
    std::mt19937_64 rng(seed);
    // Per cost (ECM, MII): receivers whose finite difference resolved / did not, and the checks
    // skipped because the factorised matrix is too ill-conditioned for any finite difference.
    int resolved[2] = {0, 0};
    int unresolved[2] = {0, 0};
    int illConditioned[2] = {0, 0};
    auto check = [&](int k, const std::vector<double> &gradient, const Cost &f, const RandomCase &c,
                     const PolicyContext &context, const std::vector<char> &forms) {
        if (!(worstCondition(context, c.headingsRad, forms) <= kMaxCondition)) {
            illConditioned[k] += receivers;
            return QString();
        }
        const GradientCheck result = checkGradient(gradient, f, c.headingsRad, context);
        resolved[k] += result.resolved;
        unresolved[k] += result.unresolved;
        return result.mismatch;
    };
    for (int n = 0; n < 40; ++n) {
        RandomCase c = randomCase(rng, receivers, transmitters, targets, movingTransmitter);
        setFloor(c.scenario, floor);
        const PolicyContext context = test::policyContext(c.scenario, c.x, c.P);
        const std::vector<char> allPrior(context.targets.size(), 1);

        std::vector<double> gradient;
        QVERIFY(std::isfinite(ecmCost(context, c.headingsRad, &gradient)));
        QCOMPARE(gradient.size(), c.headingsRad.size());
        const Cost ecmF = [&](const std::vector<double> &h) { return ecmCost(context, h); };
        const QString ecmMismatch = check(0, gradient, ecmF, c, context, allPrior);
        QVERIFY2(ecmMismatch.isEmpty(), qPrintable(QStringLiteral("ECM case %1: ").arg(n) + ecmMismatch));

        // MII in the form the step would use, and in the prior form for every target.
        for (const std::vector<char> &f : {miiPriorForms(context), allPrior}) {
            const double mii = miiCost(context, c.headingsRad, f, &gradient);
            if (f == allPrior)
                QVERIFY2(std::isfinite(mii), qPrintable(QStringLiteral("MII case %1 not finite").arg(n)));
            const Cost miiF = [&](const std::vector<double> &h) { return miiCost(context, h, f); };
            const QString miiMismatch = check(1, gradient, miiF, c, context, f);
            QVERIFY2(miiMismatch.isEmpty(), qPrintable(QStringLiteral("MII case %1: ").arg(n) + miiMismatch));
        }
    }
    for (int k = 0; k < 2; ++k) {
        const char *name = k == 0 ? "ECM" : "MII";
        qDebug("%s: %d resolved, %d unresolved, %d ill-conditioned", name, resolved[k], unresolved[k],
               illConditioned[k]);
        QVERIFY2(resolved[k] >= 3 * unresolved[k], qPrintable(QStringLiteral("%1: too few resolved").arg(name)));
        QVERIFY2(resolved[k] + unresolved[k] >= illConditioned[k],
                 qPrintable(QStringLiteral("%1: too many ill-conditioned cases").arg(name)));
    }
}

void TestPolicyObjectives::channelInformationDerivativeMatchesFiniteDifferences_data()
{
    addGeometryColumns();
}

void TestPolicyObjectives::channelInformationDerivativeMatchesFiniteDifferences()
{
    QFETCH(int, receivers);
    QFETCH(int, transmitters);
    QFETCH(int, targets);
    QFETCH(bool, movingTransmitter);
    QFETCH(bool, floor);
    QFETCH(int, seed);
    std::mt19937_64 rng(seed + 1000);
    for (int n = 0; n < 20; ++n) {
        RandomCase c = randomCase(rng, receivers, transmitters, targets, movingTransmitter);
        setFloor(c.scenario, floor);
        // One transmitter at a time: receiverInformation is then a single channel's H^T R^-1 H.
        for (int j = 0; j < transmitters; ++j) {
            Scenario single = c.scenario;
            single.transmitters = {c.scenario.transmitters[j]};
            const PolicyContext context = test::policyContext(single, c.x, c.P);
            for (int t = 0; t < targets; ++t)
                for (int i = 0; i < receivers; ++i) {
                    if (!context.receivers[i].mobile)
                        continue;
                    const double h = c.headingsRad[i];
                    Mat4 dPhi;
                    int usable = 0;
                    const Mat4 phi = context.receiverInformation(t, i, h, &dPhi, &usable);
                    QCOMPARE(usable, 1);
                    const Mat4 fd = (context.receiverInformation(t, i, h + kStepRad)
                                     - context.receiverInformation(t, i, h - kStepRad))
                        / (2.0 * kStepRad);
                    // Entries span many orders (position vs velocity): compare D^-1 dPhi D^-1 with
                    // D = sqrt(diag Phi), where every entry is on the scale of the largest.
                    const Vec4 d = phi.diagonal().cwiseSqrt().cwiseInverse();
                    const Mat4 scaled = d.asDiagonal() * dPhi * d.asDiagonal();
                    const Mat4 scaledFd = d.asDiagonal() * fd * d.asDiagonal();
                    const double scale = std::max(test::maxAbs(scaledFd), 1e-300);
                    MSTS_COMPARE_MATRIX(scaled, scaledFd, kRelativeTolerance, kRelativeTolerance * scale + 1e-9);
                    // And the derivative is symmetric, as Phi is.
                    MSTS_COMPARE_MATRIX(dPhi, Mat4(dPhi.transpose()), 0.0, 1e-12 * test::maxAbs(dPhi));
                }
        }
    }
}

void TestPolicyObjectives::ecmEqualsTheCovarianceFormUpdate_data()
{
    addGeometryColumns();
}

void TestPolicyObjectives::ecmEqualsTheCovarianceFormUpdate()
{
    QFETCH(int, receivers);
    QFETCH(int, transmitters);
    QFETCH(int, targets);
    QFETCH(bool, movingTransmitter);
    QFETCH(bool, floor);
    QFETCH(int, seed);
    std::mt19937_64 rng(seed + 2000);
    for (int n = 0; n < 20; ++n) {
        RandomCase c = randomCase(rng, receivers, transmitters, targets, movingTransmitter);
        setFloor(c.scenario, floor);
        const PolicyContext context = test::policyContext(c.scenario, c.x, c.P);
        const double information = ecmCost(context, c.headingsRad);
        const double covariance = ecmByCovarianceForm(context, c.headingsRad);
        QVERIFY2(std::abs(information - covariance) <= 1e-7 * std::abs(covariance),
                 qPrintable(QStringLiteral("case %1: information form %2, covariance form %3")
                                .arg(n)
                                .arg(information, 0, 'g', 15)
                                .arg(covariance, 0, 'g', 15)));
    }
}

void TestPolicyObjectives::miiEqualsTheStackedInformation_data()
{
    addGeometryColumns();
}

void TestPolicyObjectives::miiEqualsTheStackedInformation()
{
    QFETCH(int, receivers);
    QFETCH(int, transmitters);
    QFETCH(int, targets);
    QFETCH(bool, movingTransmitter);
    QFETCH(bool, floor);
    QFETCH(int, seed);
    std::mt19937_64 rng(seed + 3000);
    for (int n = 0; n < 20; ++n) {
        RandomCase c = randomCase(rng, receivers, transmitters, targets, movingTransmitter);
        setFloor(c.scenario, floor);
        const PolicyContext context = test::policyContext(c.scenario, c.x, c.P);
        const std::vector<char> forms = miiPriorForms(context);
        const double value = miiCost(context, c.headingsRad, forms);
        const double expected = miiByStackedJacobian(context, c.headingsRad, forms);
        // Forming M rounds its entries by eps |M|, which moves ln det by up to about 4 eps cond(M).
        const double tolerance = 1e-9 * std::max(1.0, std::abs(expected))
            + 64.0 * std::numeric_limits<double>::epsilon() * worstCondition(context, c.headingsRad, forms);
        QVERIFY2(std::abs(value - expected) <= tolerance,
                 qPrintable(QStringLiteral("case %1: miiCost %2, stacked %3, tolerance %4")
                                .arg(n)
                                .arg(value, 0, 'g', 15)
                                .arg(expected, 0, 'g', 15)
                                .arg(tolerance, 0, 'g', 3)));
    }
}

void TestPolicyObjectives::floorLowersTheInformation()
{
    // The floor adds to R, so it removes information: ECM's trace grows, MII's ln det shrinks.
    std::mt19937_64 rng(77);
    for (int n = 0; n < 20; ++n) {
        RandomCase c = randomCase(rng, 2, 1, 1, false);
        for (Receiver &r : c.scenario.receivers)
            r.mobile = true;
        setFloor(c.scenario, false);
        const PolicyContext off = test::policyContext(c.scenario, c.x, c.P);
        setFloor(c.scenario, true);
        const PolicyContext on = test::policyContext(c.scenario, c.x, c.P);
        QVERIFY(on.radar[0].floorRangeVarM2 > 0.0 && on.radar[0].floorRateVarM2S2 > 0.0);
        QCOMPARE(off.radar[0].floorRangeVarM2, 0.0);
        QVERIFY(ecmCost(on, c.headingsRad) > ecmCost(off, c.headingsRad));
        const std::vector<char> forms(1, 0);
        QVERIFY(miiCost(on, c.headingsRad, forms) < miiCost(off, c.headingsRad, forms));
    }
}

void TestPolicyObjectives::priorFormsFollowTheUsableChannels()
{
    // One receiver and one transmitter: one channel, Phi has rank 2, the prior form is needed.
    std::mt19937_64 rng(5);
    RandomCase one = randomCase(rng, 1, 1, 1, false);
    const PolicyContext single = test::policyContext(one.scenario, one.x, one.P);
    QVERIFY(miiPriorForms(single) == std::vector<char>{1});
    QVERIFY(std::isinf(miiCost(single, one.headingsRad, {0})));
    QVERIFY(std::isfinite(miiCost(single, one.headingsRad, {1})));

    // Two receivers, two targets; the second target sits where receiver 0 flies to on its
    // previous heading, so that channel is left out (d_r < 1 m) and the target has one channel.
    RandomCase two = randomCase(rng, 2, 1, 2, false);
    for (Receiver &r : two.scenario.receivers)
        r.mobile = true;
    PolicyContext context = test::policyContext(two.scenario, two.x, two.P);
    const ReceiverKinematics straight = context.receiverAt(0, context.receivers[0].headingRad);
    context.targets[1].x.head<2>() = straight.positionM;
    QVERIFY(miiPriorForms(context) == (std::vector<char>{0, 1}));
}

QTEST_GUILESS_MAIN(TestPolicyObjectives)
#include "tst_policyobjectives.moc"
