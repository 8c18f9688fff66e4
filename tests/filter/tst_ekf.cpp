// Tests of Ekf (MODEL.md sec. 6): the transition matrix, the prediction, the sequential per-channel
// Joseph-form update against an independent batch EKF update written here, positive definiteness
// over long runs, NEES consistency on a linear-Gaussian problem, and the refusal of updates whose
// innovation covariance is not positive.
#include "filter/Ekf.h"
#include "MatrixCompare.h"
#include "model/RandomStreams.h"
#include "TestSupport.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <QtTest/QtTest>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

using namespace msts;

namespace {

constexpr double kTestPi = 3.14159265358979323846;

// A seeded generator with a platform-independent transform (for test inputs only).
class TestRng {
public:
    explicit TestRng(std::uint64_t seed) : m_engine(seed) {}
    double uniform(double lo, double hi) { return lo + (hi - lo) * double(m_engine() >> 11) * 0x1.0p-53; }
    Mat4 matrix(double lo, double hi)
    {
        Mat4 m;
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                m(i, j) = uniform(lo, hi);
        return m;
    }
    // A random covariance with standard deviations `sigma` and random correlations.
    Mat4 covariance(const Vec4 &sigma)
    {
        const Mat4 b = matrix(-1.0, 1.0);
        Mat4 c = b * b.transpose() + 0.2 * Mat4::Identity();
        const Vec4 d = c.diagonal().cwiseSqrt().cwiseInverse();
        c = d.asDiagonal() * c * d.asDiagonal(); // a correlation matrix
        return sigma.asDiagonal() * c * sigma.asDiagonal();
    }

private:
    std::mt19937_64 m_engine;
};

Mat4 symmetricPart(const Mat4 &m) { return (0.5 * (m + m.transpose())).eval(); }

// max |P_ij - P_ji| / sqrt(P_ii P_jj).
double relativeAsymmetry(const Mat4 &P)
{
    double worst = 0.0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < i; ++j)
            worst = std::max(worst, std::abs(P(i, j) - P(j, i)) / std::sqrt(std::abs(P(i, i) * P(j, j))));
    return worst;
}

// Tolerances for a covariance-shaped matrix: relTol * sqrt(P_ii P_jj).
Mat4 covarianceTolerance(const Mat4 &P, double relTol)
{
    const Vec4 s = P.diagonal().cwiseAbs().cwiseSqrt();
    return relTol * s * s.transpose();
}

// The channels of one update, with stable addresses for Ekf::Observation.
struct ChannelSet {
    std::vector<ChannelEvaluation> channels;
    std::vector<Vec2> measurements;

    std::vector<Ekf::Observation> observations() const
    {
        std::vector<Ekf::Observation> obs;
        for (std::size_t c = 0; c < channels.size(); ++c)
            obs.push_back({&channels[c], measurements[c]});
        return obs;
    }
};

// Realistic channels: the paper radar, a ground transmitter at the origin and `count` receivers
// at random places, evaluated at the predicted state; measurements a few sigma off h(x_pred).
ChannelSet realisticChannels(TestRng &rng, const Vec4 &xPredicted, int count)
{
    const ChannelRadar radar = makeChannelRadar(Transmitter{}, Receiver{}, Target{}, Scenario{});
    ChannelSet set;
    while (int(set.channels.size()) < count) {
        ChannelGeometry g;
        g.receiverPositionM = {rng.uniform(-60e3, 60e3), rng.uniform(-60e3, 60e3)};
        const double heading = rng.uniform(-kTestPi, kTestPi);
        g.receiverVelocityMps = 113.0 * Vec2(std::cos(heading), std::sin(heading));
        const ChannelEvaluation ch = evaluateChannel(radar, xPredicted, g);
        if (!ch.usable || ch.drM < 1e3)
            continue;
        set.channels.push_back(ch);
        set.measurements.push_back(ch.z
                                   + Vec2(rng.uniform(-3.0, 3.0) * std::sqrt(ch.rDiag(0)),
                                          rng.uniform(-3.0, 3.0) * std::sqrt(ch.rDiag(1))));
    }
    return set;
}

// Generic channels: random H and R of order one.
ChannelSet genericChannels(TestRng &rng, const Vec4 &xPredicted, int count)
{
    ChannelSet set;
    for (int c = 0; c < count; ++c) {
        ChannelEvaluation ch;
        ch.usable = true;
        for (int i = 0; i < 2; ++i)
            for (int j = 0; j < 4; ++j)
                ch.H(i, j) = rng.uniform(-1.0, 1.0);
        ch.rDiag = {rng.uniform(0.1, 2.0), rng.uniform(0.1, 2.0)};
        ch.z = ch.H * xPredicted + Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        set.channels.push_back(ch);
        set.measurements.push_back(ch.H * xPredicted + Vec2(rng.uniform(-3.0, 3.0), rng.uniform(-3.0, 3.0)));
    }
    return set;
}

// The textbook batch EKF update with every channel stacked: H (2n x 4), R block diagonal (here
// diagonal), S = H P H^T + R, K = P H^T S^-1, x += K (z - h), Joseph form for P.
void batchUpdate(const ChannelSet &set, Vec4 &x, Mat4 &P)
{
    const int n = int(set.channels.size());
    Eigen::MatrixXd H(2 * n, 4);
    Eigen::MatrixXd R = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    Eigen::VectorXd innovation(2 * n);
    for (int c = 0; c < n; ++c) {
        const ChannelEvaluation &ch = set.channels[std::size_t(c)];
        H.middleRows(2 * c, 2) = ch.H;
        R.block(2 * c, 2 * c, 2, 2) = ch.rDiag.asDiagonal();
        innovation.segment(2 * c, 2) = set.measurements[std::size_t(c)] - ch.z;
    }
    const Eigen::MatrixXd S = H * P * H.transpose() + R;
    // K^T = S^-1 H P (S and P symmetric), solved with a full-pivoting LU, not the filter's LLT.
    const Eigen::MatrixXd K = S.fullPivLu().solve(H * P).transpose();
    x += K * innovation;
    const Eigen::MatrixXd IKH = Eigen::MatrixXd::Identity(4, 4) - K * H;
    P = IKH * P * IKH.transpose() + K * R * K.transpose();
}

// Two numbers as a QTest data column.
struct Vec2Holder {
    double a = 0.0;
    double b = 0.0;
};

// The two-sided 95% band for the mean of n independent chi-square(dof) values: the sum is
// chi-square(n dof), whose quantiles come from the Wilson-Hilferty approximation.
std::pair<double, double> meanChiSquareBand95(int n, int dof)
{
    const double k = double(n) * dof;
    const double z = 1.959963984540054;
    auto quantile = [k](double zp) {
        const double a = 2.0 / (9.0 * k);
        return k * std::pow(1.0 - a + zp * std::sqrt(a), 3);
    };
    return {quantile(-z) / n, quantile(z) / n};
}

} // namespace

Q_DECLARE_METATYPE(Vec2Holder)

class TestEkf : public QObject {
    Q_OBJECT

private slots:
    void transitionMatrixIsNearlyConstantVelocity_data();
    void transitionMatrixIsNearlyConstantVelocity();
    void predictIsAPAtPlusQ_data();
    void predictIsAPAtPlusQ();
    void sequentialUpdateEqualsBatchUpdate_data();
    void sequentialUpdateEqualsBatchUpdate();
    void updateWithoutObservationsChangesNothing();
    void covarianceIsExactlySymmetric_data();
    void covarianceIsExactlySymmetric();
    void covarianceStaysSymmetricPositiveDefinite_data();
    void covarianceStaysSymmetricPositiveDefinite();
    void neesMatchesDefinition();
    void neesIsChiSquareOnLinearGaussianProblem_data();
    void neesIsChiSquareOnLinearGaussianProblem();
    void updateRefusesNonPositiveInnovationCovariance_data();
    void updateRefusesNonPositiveInnovationCovariance();
};

void TestEkf::transitionMatrixIsNearlyConstantVelocity_data()
{
    QTest::addColumn<double>("stepS");
    QTest::newRow("1 s (paper)") << 1.0;
    QTest::newRow("0.5 s") << 0.5;
    QTest::newRow("2.5 s") << 2.5;
    QTest::newRow("0 s") << 0.0;
}

void TestEkf::transitionMatrixIsNearlyConstantVelocity()
{
    QFETCH(double, stepS);
    Mat4 expected;
    expected << 1.0, 0.0, stepS, 0.0, //
        0.0, 1.0, 0.0, stepS,         //
        0.0, 0.0, 1.0, 0.0,           //
        0.0, 0.0, 0.0, 1.0;
    const Mat4 A = transitionMatrix(stepS);
    QCOMPARE(A, expected);
    // The position advances by v dt, the velocity is kept.
    const Vec4 x(100.0, -200.0, 3.0, -4.0);
    QCOMPARE((A * x).eval(), Vec4(100.0 + 3.0 * stepS, -200.0 - 4.0 * stepS, 3.0, -4.0));
}

void TestEkf::predictIsAPAtPlusQ_data()
{
    QTest::addColumn<double>("stepS");
    QTest::addColumn<int>("seed");
    QTest::newRow("dt 1, seed 1") << 1.0 << 1;
    QTest::newRow("dt 1, seed 2") << 1.0 << 2;
    QTest::newRow("dt 0.25") << 0.25 << 3;
    QTest::newRow("dt 4") << 4.0 << 4;
}

void TestEkf::predictIsAPAtPlusQ()
{
    QFETCH(double, stepS);
    QFETCH(int, seed);
    TestRng rng{static_cast<std::uint64_t>(seed)};
    const Vec4 x(rng.uniform(-5e4, 5e4), rng.uniform(-5e4, 5e4), rng.uniform(-200, 200), rng.uniform(-200, 200));
    const Mat4 P = rng.covariance(Vec4(300.0, 200.0, 10.0, 5.0));
    const Mat4 Q = rng.covariance(Vec4(7.0, 7.0, 1.7, 1.7));
    Ekf ekf(x, P);
    const Mat4 A = transitionMatrix(stepS);
    ekf.predict(A, Q);

    Mat4 A2 = Mat4::Identity();
    A2(0, 2) = A2(1, 3) = stepS;
    const Vec4 xExpected(x(0) + stepS * x(2), x(1) + stepS * x(3), x(2), x(3));
    const Mat4 PExpected = A2 * P * A2.transpose() + Q;
    MSTS_COMPARE_MATRIX(ekf.state(), xExpected, 1e-15, 1e-12);
    MSTS_COMPARE_MATRIX_WITHIN(ekf.covariance(), PExpected, covarianceTolerance(PExpected, 1e-14));
    QVERIFY(relativeAsymmetry(ekf.covariance()) <= 1e-15);
}

void TestEkf::sequentialUpdateEqualsBatchUpdate_data()
{
    QTest::addColumn<int>("channels");
    QTest::addColumn<bool>("realistic");
    QTest::addColumn<int>("seed");
    for (int n = 1; n <= 4; ++n) {
        for (int seed = 1; seed <= 3; ++seed) {
            QTest::addRow("%d generic channel(s), seed %d", n, seed) << n << false << 100 * n + seed;
            QTest::addRow("%d realistic channel(s), seed %d", n, seed) << n << true << 200 * n + seed;
        }
    }
}

void TestEkf::sequentialUpdateEqualsBatchUpdate()
{
    QFETCH(int, channels);
    QFETCH(bool, realistic);
    QFETCH(int, seed);
    TestRng rng{static_cast<std::uint64_t>(seed)};

    const Vec4 xPredicted = realistic
        ? Vec4(rng.uniform(-3e4, 3e4), rng.uniform(2e4, 6e4), rng.uniform(-150, 150), rng.uniform(-150, 150))
        : Vec4(rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2), rng.uniform(-2, 2));
    const Mat4 P = realistic ? rng.covariance(Vec4(100.0, 80.0, 5.0, 4.0)) : rng.covariance(Vec4(1.0, 2.0, 0.5, 1.5));
    const ChannelSet set = realistic ? realisticChannels(rng, xPredicted, channels) : genericChannels(rng, xPredicted, channels);

    Ekf ekf(xPredicted, P);
    QVERIFY(ekf.update(set.observations()));

    Vec4 xBatch = xPredicted;
    Mat4 PBatch = P;
    batchUpdate(set, xBatch, PBatch);

    // The correction, per component relative to the prior standard deviation.
    const Vec4 priorSigma = P.diagonal().cwiseSqrt();
    MSTS_COMPARE_MATRIX_WITHIN(Vec4(ekf.state() - xPredicted), Vec4(xBatch - xPredicted), Vec4(1e-9 * priorSigma));
    // The posterior covariance, relative to its own scale.
    MSTS_COMPARE_MATRIX_WITHIN(ekf.covariance(), symmetricPart(PBatch), covarianceTolerance(PBatch, 1e-9));
    QVERIFY2(relativeAsymmetry(ekf.covariance()) <= 1e-10, qPrintable(QString::number(relativeAsymmetry(ekf.covariance()))));
}

void TestEkf::updateWithoutObservationsChangesNothing()
{
    const Vec4 x(1.0, 2.0, 3.0, 4.0);
    const Mat4 P = Vec4(5.0, 6.0, 7.0, 8.0).asDiagonal();
    Ekf ekf(x, P);
    QVERIFY(ekf.update({}));
    QCOMPARE(ekf.state(), x);
    QCOMPARE(ekf.covariance(), P);
}

void TestEkf::covarianceIsExactlySymmetric_data()
{
    QTest::addColumn<bool>("withUpdate");
    QTest::addColumn<double>("stepS");
    QTest::addColumn<int>("seed");
    for (int seed = 1; seed <= 5; ++seed) {
        QTest::addRow("predict, dt 1, seed %d", seed) << false << 1.0 << seed;
        QTest::addRow("predict, dt 4, seed %d", seed) << false << 4.0 << seed;
        QTest::addRow("predict, dt 0.3, seed %d", seed) << false << 0.3 << seed;
        QTest::addRow("predict and update, dt 1, seed %d", seed) << true << 1.0 << seed;
    }
    QTest::newRow("predict, P asymmetric at rounding level") << false << 1.0 << -1;
}

void TestEkf::covarianceIsExactlySymmetric()
{
    // Ekf symmetrises P after predict and after each channel's Joseph update (P = (P + P^T)/2),
    // so the covariance out is symmetric to the bit.
    QFETCH(bool, withUpdate);
    QFETCH(double, stepS);
    QFETCH(int, seed);
    TestRng rng{static_cast<std::uint64_t>(500 + seed)};
    const Vec4 x(rng.uniform(-3e4, 3e4), rng.uniform(2e4, 6e4), rng.uniform(-150, 150), rng.uniform(-150, 150));
    Mat4 P = symmetricPart(rng.covariance(Vec4(300.0, 200.0, 10.0, 5.0)));
    const Mat4 Q = symmetricPart(rng.covariance(Vec4(7.0, 7.0, 1.7, 1.7)));
    QVERIFY(P == P.transpose() && Q == Q.transpose());
    if (seed < 0) // what a Joseph update leaves behind: P_01 and P_10 a few ulp apart
        P(0, 1) = P(1, 0) * (1.0 + 8.0 * std::numeric_limits<double>::epsilon());
    Ekf ekf(x, P);
    ekf.predict(transitionMatrix(stepS), Q);
    if (withUpdate) {
        const ChannelSet set = realisticChannels(rng, ekf.state(), 3);
        QVERIFY(ekf.update(set.observations()));
    }
    const Mat4 &out = ekf.covariance();
    QVERIFY2(out == out.transpose(), qPrintable(QStringLiteral("P - P^T has entries up to %1 (relative %2)")
                                                    .arg((out - out.transpose()).cwiseAbs().maxCoeff())
                                                    .arg(relativeAsymmetry(out))));
}

void TestEkf::covarianceStaysSymmetricPositiveDefinite_data()
{
    QTest::addColumn<double>("floorDelayS");
    QTest::addColumn<double>("floorDopplerHz");
    QTest::addColumn<double>("rangeScaleM");
    QTest::addColumn<int>("seed");

    QTest::newRow("paper radar, tens of km") << 0.0 << 0.0 << 40e3 << 1;
    QTest::newRow("paper radar, a few km (very accurate)") << 0.0 << 0.0 << 3e3 << 2;
    QTest::newRow("with an accuracy floor") << 30e-9 << 0.1 << 20e3 << 3;
}

void TestEkf::covarianceStaysSymmetricPositiveDefinite()
{
    QFETCH(double, floorDelayS);
    QFETCH(double, floorDopplerHz);
    QFETCH(double, rangeScaleM);
    QFETCH(int, seed);

    Scenario scenario;
    scenario.measurement.floorDelayS = floorDelayS;
    scenario.measurement.floorDopplerHz = floorDopplerHz;
    const ChannelRadar radar = makeChannelRadar(Transmitter{}, Receiver{}, Target{}, scenario);
    const Mat4 A = transitionMatrix(1.0);
    const Mat4 Q = Vec4(50.0, 50.0, 3.0, 3.0).asDiagonal();

    Vec4 truth(0.0, rangeScaleM, 0.0, 100.0);
    Ekf ekf(truth, Mat4::Identity());
    RandomStream truthNoise(std::uint64_t(seed), 0, StreamKind::TargetTruth, {0});
    RandomStream measurementNoise(std::uint64_t(seed), 0, StreamKind::MeasurementNoise, {0, 0, 0});

    for (int k = 1; k <= 2000; ++k) {
        truth = A * truth;
        for (int i = 0; i < 4; ++i)
            truth(i) += std::sqrt(Q(i, i)) * truthNoise.normal();
        ekf.predict(A, Q);

        // Two receivers circling the transmitter at the range scale, on opposite sides.
        ChannelSet set;
        for (int r = 0; r < 2; ++r) {
            const double angle = 0.01 * k + r * kTestPi;
            ChannelGeometry g;
            g.receiverPositionM = rangeScaleM * Vec2(std::cos(angle), std::sin(angle));
            g.receiverVelocityMps = 113.0 * Vec2(-std::sin(angle), std::cos(angle));
            const ChannelEvaluation predicted = evaluateChannel(radar, ekf.state(), g);
            const ChannelEvaluation actual = evaluateChannel(radar, truth, g);
            if (!predicted.usable || !actual.usable)
                continue;
            set.channels.push_back(predicted);
            set.measurements.push_back(actual.z
                                       + Vec2(std::sqrt(actual.rDiag(0)) * measurementNoise.normal(),
                                              std::sqrt(actual.rDiag(1)) * measurementNoise.normal()));
        }
        QVERIFY2(ekf.update(set.observations()), qPrintable(QStringLiteral("step %1").arg(k)));

        const Mat4 &P = ekf.covariance();
        QVERIFY2(relativeAsymmetry(P) <= 1e-10,
                 qPrintable(QStringLiteral("step %1: P asymmetric by %2").arg(k).arg(relativeAsymmetry(P))));
        const Eigen::SelfAdjointEigenSolver<Mat4> eig(P);
        QVERIFY2(eig.eigenvalues().minCoeff() > 0.0,
                 qPrintable(QStringLiteral("step %1: smallest eigenvalue %2").arg(k).arg(eig.eigenvalues().minCoeff())));
        QVERIFY(P.llt().info() == Eigen::Success);
        QVERIFY(ekf.state().allFinite());
    }
    // The filter tracked: the final error is a few standard deviations at most.
    QVERIFY2(ekf.nees(truth) < 40.0, qPrintable(QString::number(ekf.nees(truth))));
}

void TestEkf::neesMatchesDefinition()
{
    TestRng rng(7);
    for (int trial = 0; trial < 20; ++trial) {
        const Vec4 x(rng.uniform(-10, 10), rng.uniform(-10, 10), rng.uniform(-1, 1), rng.uniform(-1, 1));
        const Mat4 P = rng.covariance(Vec4(3.0, 2.0, 0.4, 0.3));
        const Vec4 truth = x + Vec4(rng.uniform(-5, 5), rng.uniform(-5, 5), rng.uniform(-1, 1), rng.uniform(-1, 1));
        const Ekf ekf(x, P);
        const Vec4 e = x - truth;
        const double expected = e.dot(P.fullPivLu().solve(e));
        QVERIFY(std::abs(ekf.nees(truth) - expected) <= 1e-10 * expected);
    }
    QCOMPARE(Ekf(Vec4(1, 2, 3, 4), Mat4::Identity()).nees(Vec4(1, 2, 3, 4)), 0.0);
    // Diagonal P: the sum of squared normalised errors.
    const Ekf diagonal(Vec4(3, 0, 0, 2), Vec4(9.0, 1.0, 1.0, 4.0).asDiagonal());
    QVERIFY(std::abs(diagonal.nees(Vec4::Zero()) - 2.0) <= 1e-14);
    // An indefinite P (what rounding leaves of a diverged filter's): a huge positive NEES, never a
    // negative or NaN one. Eigenvalues 1e10, 1, 1 and -1e-3 along the axes.
    const Ekf broken(Vec4(0, 0, 0, 1), Vec4(1e10, 1.0, 1.0, -1e-3).asDiagonal());
    const double value = broken.nees(Vec4::Zero());
    QVERIFY(std::isfinite(value));
    QVERIFY(value >= 1.0 / (1e10 * std::numeric_limits<double>::epsilon()) * 0.999); // 1 / floor
}

void TestEkf::neesIsChiSquareOnLinearGaussianProblem_data()
{
    QTest::addColumn<int>("layout");
    QTest::addColumn<int>("seed");
    // 0: two channels, [x, vx] and [y, vy]; 1: one channel, position only; 2: two channels
    // with a bistatic-like H (range-sum row and range-rate row) held fixed.
    QTest::newRow("position and velocity observed") << 0 << 1;
    QTest::newRow("position only, one channel") << 1 << 2;
    QTest::newRow("bistatic-like fixed H, two channels") << 2 << 3;
}

void TestEkf::neesIsChiSquareOnLinearGaussianProblem()
{
    QFETCH(int, layout);
    QFETCH(int, seed);

    // The linear measurement model: h(x) = H x exactly, so the EKF is the Kalman filter and its
    // NEES is chi-square with 4 degrees of freedom at every step.
    std::vector<Mat24> Hs;
    std::vector<Vec2> rDiags;
    Mat24 H;
    switch (layout) {
    case 0:
        H << 1, 0, 0, 0, 0, 0, 1, 0;
        Hs.push_back(H);
        rDiags.emplace_back(25.0, 0.25);
        H << 0, 1, 0, 0, 0, 0, 0, 1;
        Hs.push_back(H);
        rDiags.emplace_back(16.0, 0.5);
        break;
    case 1:
        H << 1, 0, 0, 0, 0, 1, 0, 0;
        Hs.push_back(H);
        rDiags.emplace_back(100.0, 100.0);
        break;
    default:
        H << 0.8, 1.1, 0, 0, 0.002, -0.001, 0.8, 1.1;
        Hs.push_back(H);
        rDiags.emplace_back(400.0, 0.01);
        H << -0.3, 1.6, 0, 0, -0.004, 0.0005, -0.3, 1.6;
        Hs.push_back(H);
        rDiags.emplace_back(900.0, 0.04);
        break;
    }

    const Mat4 A = transitionMatrix(1.0);
    const Vec4 q(50.0, 50.0, 3.0, 3.0);
    const Mat4 Q = q.asDiagonal();
    const Vec4 p0(100.0, 100.0, 4.0, 4.0);
    const Vec4 x0(1000.0, 50000.0, 10.0, 100.0);

    constexpr int kRuns = 2000;
    constexpr int kSteps = 30;
    double neesSum = 0.0;
    for (int run = 0; run < kRuns; ++run) {
        RandomStream truthNoise(std::uint64_t(seed), std::uint64_t(run), StreamKind::TargetTruth, {0});
        RandomStream initialNoise(std::uint64_t(seed), std::uint64_t(run), StreamKind::InitialEstimate, {0});
        RandomStream measurementNoise(std::uint64_t(seed), std::uint64_t(run), StreamKind::MeasurementNoise, {0, 0, 0});

        Vec4 truth = x0;
        Vec4 estimate;
        for (int i = 0; i < 4; ++i)
            estimate(i) = x0(i) + std::sqrt(p0(i)) * initialNoise.normal(); // x_0|0 ~ N(x_0, P_0)
        Ekf ekf(estimate, p0.asDiagonal());

        for (int k = 1; k <= kSteps; ++k) {
            truth = A * truth;
            for (int i = 0; i < 4; ++i)
                truth(i) += std::sqrt(q(i)) * truthNoise.normal();
            ekf.predict(A, Q);

            ChannelSet set;
            for (std::size_t c = 0; c < Hs.size(); ++c) {
                ChannelEvaluation ch;
                ch.usable = true;
                ch.H = Hs[c];
                ch.rDiag = rDiags[c];
                ch.z = Hs[c] * ekf.state(); // h(x_pred)
                set.channels.push_back(ch);
                set.measurements.push_back(Hs[c] * truth
                                           + Vec2(std::sqrt(rDiags[c](0)) * measurementNoise.normal(),
                                                  std::sqrt(rDiags[c](1)) * measurementNoise.normal()));
            }
            QVERIFY(ekf.update(set.observations()));
        }
        neesSum += ekf.nees(truth); // one value per run: independent across runs
    }
    const double meanNees = neesSum / kRuns;
    const auto [lo, hi] = meanChiSquareBand95(kRuns, 4);
    QVERIFY2(lo < meanNees && meanNees < hi,
             qPrintable(QStringLiteral("mean NEES %1 outside the 95% band [%2, %3]").arg(meanNees).arg(lo).arg(hi)));
}

void TestEkf::updateRefusesNonPositiveInnovationCovariance_data()
{
    QTest::addColumn<Vec2Holder>("badRDiag");
    QTest::addColumn<bool>("badChannelSecond");
    QTest::addColumn<bool>("zeroH");

    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    QTest::newRow("R strongly negative") << Vec2Holder{-1e9, -1e9} << false << false;
    QTest::newRow("R range entry negative") << Vec2Holder{-1e9, 1.0} << false << false;
    QTest::newRow("R rate entry negative") << Vec2Holder{1.0, -1e9} << false << false;
    QTest::newRow("R NaN") << Vec2Holder{nan, nan} << false << false;
    QTest::newRow("R one entry NaN") << Vec2Holder{1.0, nan} << false << false;
    QTest::newRow("R minus infinity") << Vec2Holder{-inf, 1.0} << false << false;
    QTest::newRow("H zero, R zero: S = 0") << Vec2Holder{0.0, 0.0} << false << true;
    QTest::newRow("H zero, R negative") << Vec2Holder{-1.0, -1.0} << false << true;
    QTest::newRow("bad second channel after a good one") << Vec2Holder{-1e9, -1e9} << true << false;
    QTest::newRow("NaN second channel after a good one") << Vec2Holder{nan, 1.0} << true << false;
}

void TestEkf::updateRefusesNonPositiveInnovationCovariance()
{
    QFETCH(Vec2Holder, badRDiag);
    QFETCH(bool, badChannelSecond);
    QFETCH(bool, zeroH);

    const Vec4 x(1000.0, 40000.0, 20.0, 90.0);
    const Mat4 P = Vec4(100.0, 100.0, 4.0, 4.0).asDiagonal();
    Ekf ekf(x, P);

    ChannelEvaluation good;
    good.usable = true;
    good.H << 0.6, 0.8, 0, 0, 0.001, -0.002, 0.6, 0.8;
    good.rDiag = {50.0, 0.01};
    good.z = good.H * x;
    ChannelEvaluation bad = good;
    if (zeroH)
        bad.H.setZero();
    bad.rDiag = {badRDiag.a, badRDiag.b};

    ChannelSet set;
    if (badChannelSecond) {
        set.channels.push_back(good);
        set.measurements.push_back(good.z + Vec2(5.0, 0.1));
    }
    set.channels.push_back(bad);
    set.measurements.push_back(bad.z + Vec2(5.0, 0.1));

    QVERIFY(!ekf.update(set.observations()));
    // Unchanged, to the bit.
    QVERIFY(ekf.state() == x);
    QVERIFY(ekf.covariance() == P);
}

QTEST_GUILESS_MAIN(TestEkf)
#include "tst_ekf.moc"
