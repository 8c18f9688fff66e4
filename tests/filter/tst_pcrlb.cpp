// Tests of Pcrlb (MODEL.md sec. 9): with a linear measurement model and the filter's own Q, the
// Tichavsky recursion J_k = (Q + A J_k-1^-1 A^T)^-1 + H^T R^-1 H is the inverse of the Kalman
// filter's covariance, computed here independently by the Riccati recursion in covariance form;
// and positionBoundM = sqrt(P00 + P11).
#include "filter/Ekf.h"
#include "MatrixCompare.h"
#include "filter/Pcrlb.h"
#include "TestSupport.h"

#include <Eigen/LU>
#include <QtTest/QtTest>

#include <cmath>
#include <random>
#include <vector>

using namespace msts;

namespace {

// Four numbers as a QTest data column.
struct Vec4Holder {
    double v[4] = {0.0, 0.0, 0.0, 0.0};
};

class TestRng {
public:
    explicit TestRng(std::uint64_t seed) : m_engine(seed) {}
    double uniform(double lo, double hi) { return lo + (hi - lo) * double(m_engine() >> 11) * 0x1.0p-53; }

private:
    std::mt19937_64 m_engine;
};

Mat4 symmetricPart(const Mat4 &m) { return (0.5 * (m + m.transpose())).eval(); }

// Tolerances for a covariance- or information-shaped matrix: relTol * sqrt(M_ii M_jj).
Mat4 scaledTolerance(const Mat4 &M, double relTol)
{
    const Vec4 s = M.diagonal().cwiseAbs().cwiseSqrt();
    return relTol * s * s.transpose();
}

// One step's linear measurement: stacked H (2n x 4) and diagonal R.
struct LinearMeasurement {
    Eigen::MatrixXd H;
    Eigen::VectorXd rDiag;
};

// The measurements of step k for a scenario layout.
LinearMeasurement measurementAt(int layout, int k)
{
    LinearMeasurement m;
    switch (layout) {
    case 0: // x with vx and y with vy, fixed
        m.H = Eigen::MatrixXd::Zero(4, 4);
        m.H(0, 0) = m.H(1, 2) = m.H(2, 1) = m.H(3, 3) = 1.0;
        m.rDiag = Eigen::Vector4d(25.0, 0.25, 16.0, 0.5);
        break;
    case 1: { // two bistatic-like channels whose geometry rotates with k
        m.H = Eigen::MatrixXd::Zero(4, 4);
        m.rDiag.resize(4);
        for (int c = 0; c < 2; ++c) {
            const double a = 0.05 * k + c * 2.0;
            const Vec2 u(std::cos(a), std::sin(a));
            const Vec2 w(-std::sin(a), std::cos(a));
            m.H.block<1, 2>(2 * c, 0) = 1.7 * u.transpose();
            m.H.block<1, 2>(2 * c + 1, 0) = 0.003 * w.transpose();
            m.H.block<1, 2>(2 * c + 1, 2) = 1.7 * u.transpose();
            m.rDiag(2 * c) = 400.0 * (1.0 + 0.5 * std::sin(0.1 * k + c));
            m.rDiag(2 * c + 1) = 1e-4 * (1.0 + 0.5 * std::cos(0.07 * k + c));
        }
        break;
    }
    case 2: // position only, and nothing at all on every third step
        if (k % 3 == 0)
            return {Eigen::MatrixXd(0, 4), Eigen::VectorXd(0)};
        m.H = Eigen::MatrixXd::Zero(2, 4);
        m.H(0, 0) = m.H(1, 1) = 1.0;
        m.rDiag = Eigen::Vector2d(100.0, 100.0);
        break;
    default: // a single range-rate-like row pair from a slowly turning direction
        m.H = Eigen::MatrixXd::Zero(2, 4);
        m.H.block<1, 2>(0, 0) = Vec2(std::cos(0.02 * k), std::sin(0.02 * k)).transpose();
        m.H.block<1, 2>(1, 2) = Vec2(std::cos(0.02 * k), std::sin(0.02 * k)).transpose();
        m.rDiag = Eigen::Vector2d(50.0, 0.01);
        break;
    }
    return m;
}

// Phi = H^T R^-1 H, one row at a time.
Mat4 informationOf(const LinearMeasurement &m)
{
    Mat4 phi = Mat4::Zero();
    for (Eigen::Index r = 0; r < m.H.rows(); ++r)
        phi += m.H.row(r).transpose() * m.H.row(r) / m.rDiag(r);
    return phi;
}

// The Kalman filter's covariance recursion in covariance form: predict, then the Joseph update.
Mat4 riccatiStep(const Mat4 &P, const Mat4 &A, const Mat4 &Q, const LinearMeasurement &m)
{
    const Mat4 predicted = A * P * A.transpose() + Q;
    if (m.H.rows() == 0)
        return predicted;
    const Eigen::MatrixXd R = m.rDiag.asDiagonal();
    const Eigen::MatrixXd S = m.H * predicted * m.H.transpose() + R;
    const Eigen::MatrixXd K = S.fullPivLu().solve(m.H * predicted).transpose(); // P H^T S^-1
    const Mat4 IKH = Mat4::Identity() - K * m.H;
    return symmetricPart(IKH * predicted * IKH.transpose() + K * R * K.transpose());
}

} // namespace

Q_DECLARE_METATYPE(Vec4Holder)

class TestPcrlb : public QObject {
    Q_OBJECT

private slots:
    void startsFromInitialCovariance();
    void equalsInverseKalmanCovariance_data();
    void equalsInverseKalmanCovariance();
    void matchesEkfOnLinearMeasurements();
    void positionBoundIsRootOfPositionVariances_data();
    void positionBoundIsRootOfPositionVariances();
    void informationIsExactlySymmetric_data();
    void informationIsExactlySymmetric();
};

void TestPcrlb::startsFromInitialCovariance()
{
    QCOMPARE(Pcrlb().information(), Mat4::Identity().eval());

    Mat4 P0;
    P0 << 100, 20, 3, 0, //
        20, 80, 0, 2,    //
        3, 0, 4, 0.5,    //
        0, 2, 0.5, 3;
    const Pcrlb pcrlb(P0);
    const Mat4 expectedJ = P0.fullPivLu().inverse();
    MSTS_COMPARE_MATRIX_WITHIN(pcrlb.information(), expectedJ, scaledTolerance(expectedJ, 1e-12));
    MSTS_COMPARE_MATRIX_WITHIN(pcrlb.bound(), P0, scaledTolerance(P0, 1e-12));
    QVERIFY(std::abs(pcrlb.positionBoundM() - std::sqrt(180.0)) <= 1e-12 * std::sqrt(180.0));
    QVERIFY(std::abs(pcrlb.velocityBoundMps() - std::sqrt(7.0)) <= 1e-12 * std::sqrt(7.0)); // 4 + 3
}

void TestPcrlb::equalsInverseKalmanCovariance_data()
{
    QTest::addColumn<int>("layout");
    QTest::addColumn<double>("stepS");
    QTest::addColumn<Vec4Holder>("processNoise");
    QTest::addColumn<int>("steps");

    QTest::newRow("paper Q, x/vx and y/vy observed") << 0 << 1.0 << Vec4Holder{50, 50, 3, 3} << 100;
    QTest::newRow("paper Q, rotating bistatic-like channels") << 1 << 1.0 << Vec4Holder{50, 50, 3, 3} << 300;
    QTest::newRow("position only, gaps") << 2 << 1.0 << Vec4Holder{50, 50, 3, 3} << 200;
    QTest::newRow("dt 0.5, small Q") << 1 << 0.5 << Vec4Holder{1, 2, 0.1, 0.05} << 300;
    QTest::newRow("dt 2, turning single channel") << 3 << 2.0 << Vec4Holder{10, 10, 1, 1} << 300;
}

void TestPcrlb::equalsInverseKalmanCovariance()
{
    QFETCH(int, layout);
    QFETCH(double, stepS);
    QFETCH(Vec4Holder, processNoise);
    QFETCH(int, steps);

    Mat4 A = Mat4::Identity();
    A(0, 2) = A(1, 3) = stepS;
    const Mat4 Q = Vec4(processNoise.v[0], processNoise.v[1], processNoise.v[2], processNoise.v[3]).asDiagonal();
    const Mat4 P0 = Vec4(100.0, 100.0, 4.0, 4.0).asDiagonal();

    Pcrlb pcrlb(P0);
    Mat4 P = P0;
    for (int k = 1; k <= steps; ++k) {
        const LinearMeasurement m = measurementAt(layout, k);
        pcrlb.advance(A, Q, informationOf(m));
        P = riccatiStep(P, A, Q, m);

        const QString where = QStringLiteral("step %1: ").arg(k);
        QString mismatch = test::matrixMismatchWithin(pcrlb.bound(), P, scaledTolerance(P, 1e-9));
        QVERIFY2(mismatch.isEmpty(), qPrintable(where + QStringLiteral("J^-1 against P: ") + mismatch));
        const Mat4 Pinv = P.fullPivLu().inverse();
        mismatch = test::matrixMismatchWithin(pcrlb.information(), Pinv, scaledTolerance(Pinv, 1e-9));
        QVERIFY2(mismatch.isEmpty(), qPrintable(where + QStringLiteral("J against P^-1: ") + mismatch));
        QVERIFY(std::abs(pcrlb.positionBoundM() - std::sqrt(P(0, 0) + P(1, 1))) <= 1e-9 * std::sqrt(P(0, 0) + P(1, 1)));
        QVERIFY(std::abs(pcrlb.velocityBoundMps() - std::sqrt(P(2, 2) + P(3, 3))) <=
                1e-9 * std::sqrt(P(2, 2) + P(3, 3)));
    }
}

void TestPcrlb::matchesEkfOnLinearMeasurements()
{
    // The same linear problem run through the project's Ekf: its covariance is J^-1 too.
    const Mat4 A = transitionMatrix(1.0);
    const Mat4 Q = Vec4(50.0, 50.0, 3.0, 3.0).asDiagonal();
    const Mat4 P0 = Vec4(100.0, 100.0, 4.0, 4.0).asDiagonal();
    Pcrlb pcrlb(P0);
    Ekf ekf(Vec4(0.0, 5e4, 10.0, 100.0), P0);
    for (int k = 1; k <= 200; ++k) {
        const LinearMeasurement m = measurementAt(1, k);
        pcrlb.advance(A, Q, informationOf(m));
        ekf.predict(A, Q);
        std::vector<ChannelEvaluation> channels(std::size_t(m.H.rows() / 2));
        std::vector<Ekf::Observation> observations;
        for (std::size_t c = 0; c < channels.size(); ++c) {
            channels[c].usable = true;
            channels[c].H = m.H.middleRows(Eigen::Index(2 * c), 2);
            channels[c].rDiag = m.rDiag.segment(Eigen::Index(2 * c), 2);
            channels[c].z = channels[c].H * ekf.state();
            observations.push_back({&channels[c], channels[c].z});
        }
        QVERIFY(ekf.update(observations));
        const QString mismatch = test::matrixMismatchWithin(pcrlb.bound(), ekf.covariance(),
                                                            scaledTolerance(ekf.covariance(), 1e-9));
        QVERIFY2(mismatch.isEmpty(), qPrintable(QStringLiteral("step %1: ").arg(k) + mismatch));
    }
}

void TestPcrlb::positionBoundIsRootOfPositionVariances_data()
{
    QTest::addColumn<Vec4Holder>("initialVariances");
    QTest::addColumn<int>("predictions");
    QTest::addColumn<double>("expectedM");

    // No advance: sqrt(9 + 16) = 5.
    QTest::newRow("initial, 3-4-5") << Vec4Holder{9, 16, 1, 1} << 0 << 5.0;
    // One prediction with dt 1, Q = 0, Phi = 0: P00 = 9 + 1, P11 = 16 + 1, sqrt(27).
    QTest::newRow("one pure prediction") << Vec4Holder{9, 16, 1, 1} << 1 << std::sqrt(27.0);
    // Three: P00 = 9 + 9 * 1, P11 = 16 + 9 * 4 (velocity variance times t^2), sqrt(70).
    QTest::newRow("three pure predictions") << Vec4Holder{9, 16, 1, 4} << 3 << std::sqrt(70.0);
    // Velocity uncertainty does not enter directly.
    QTest::newRow("large velocity variance") << Vec4Holder{0.16, 0.09, 1e6, 1e6} << 0 << 0.5;
}

void TestPcrlb::positionBoundIsRootOfPositionVariances()
{
    QFETCH(Vec4Holder, initialVariances);
    QFETCH(int, predictions);
    QFETCH(double, expectedM);
    const Vec4 variances(initialVariances.v[0], initialVariances.v[1], initialVariances.v[2], initialVariances.v[3]);
    const Mat4 P0 = variances.asDiagonal();
    Pcrlb pcrlb(P0);
    for (int k = 0; k < predictions; ++k)
        pcrlb.advance(transitionMatrix(1.0), Mat4::Zero(), Mat4::Zero());
    const Mat4 b = pcrlb.bound();
    QVERIFY(std::abs(pcrlb.positionBoundM() - std::sqrt(b(0, 0) + b(1, 1))) <= 1e-15 * expectedM);
    QVERIFY2(std::abs(pcrlb.positionBoundM() - expectedM) <= 1e-12 * expectedM,
             qPrintable(QString::number(pcrlb.positionBoundM(), 'g', 17)));
}

void TestPcrlb::informationIsExactlySymmetric_data()
{
    QTest::addColumn<int>("layout");
    QTest::addColumn<int>("steps");
    QTest::newRow("x/vx and y/vy, 1 step") << 0 << 1;
    QTest::newRow("rotating channels, 1 step") << 1 << 1;
    QTest::newRow("rotating channels, 20 steps") << 1 << 20;
    QTest::newRow("turning single channel, 20 steps") << 3 << 20;
}

void TestPcrlb::informationIsExactlySymmetric()
{
    // advance() symmetrises J (J = (J + J^T)/2): the information out is symmetric to the bit.
    QFETCH(int, layout);
    QFETCH(int, steps);
    TestRng rng(17);
    Mat4 P0;
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            P0(i, j) = rng.uniform(-1.0, 1.0);
    P0 = symmetricPart(P0 * P0.transpose() + Mat4::Identity());
    Pcrlb pcrlb(P0);
    const Mat4 A = transitionMatrix(1.0);
    const Mat4 Q = Vec4(50.0, 50.0, 3.0, 3.0).asDiagonal();
    for (int k = 1; k <= steps; ++k) {
        pcrlb.advance(A, Q, symmetricPart(informationOf(measurementAt(layout, k))));
        const Mat4 &J = pcrlb.information();
        QVERIFY2(J == J.transpose(), qPrintable(QStringLiteral("step %1: J - J^T has entries up to %2 (J up to %3)")
                                                    .arg(k)
                                                    .arg((J - J.transpose()).cwiseAbs().maxCoeff())
                                                    .arg(J.cwiseAbs().maxCoeff())));
    }
}

QTEST_GUILESS_MAIN(TestPcrlb)
#include "tst_pcrlb.moc"
