// Determinant4.h (the 4x4 determinants of MIA and the heading grid) against Eigen's LU with full
// pivoting: random symmetric positive definite matrices from well conditioned to eigenvalues
// 1e-6..1e6 and near singular, scaled like Phi (1e-3 to 1e8) or not; 0 for what is not positive
// definite; and the grid's division-free cofactor score on equilibrated matrices.
#include "policy/Determinant4.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <QtTest>

#include <cmath>
#include <limits>
#include <random>

using namespace msts;

namespace {

// Q diag(lambda) Q^T with Q a random rotation and the eigenvalues log-uniform in [lo, hi] (both
// ends taken), as an exact reference: det = prod lambda up to Q's rounding.
Mat4 randomSpd(std::mt19937_64 &rng, double lo, double hi, Vec4 *eigenvalues = nullptr)
{
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Mat4 g;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            g(r, c) = normal(rng);
    const Mat4 q = Eigen::HouseholderQR<Mat4>(g).householderQ();
    Vec4 lambda;
    for (int k = 0; k < 4; ++k)
        lambda[k] = lo * std::pow(hi / lo, k == 0 ? 0.0 : k == 3 ? 1.0 : unit(rng));
    if (eigenvalues)
        *eigenvalues = lambda;
    const Mat4 m = q * lambda.asDiagonal() * q.transpose();
    return 0.5 * (m + m.transpose());
}

} // namespace

class TestDeterminant4 : public QObject {
    Q_OBJECT

private slots:
    void positiveDefiniteMatchesFullPivotLu_data();
    void positiveDefiniteMatchesFullPivotLu();
    void notPositiveDefiniteIsZero_data();
    void notPositiveDefiniteIsZero();
    void cofactorMatchesFullPivotLuWhenEquilibrated();
};

void TestDeterminant4::positiveDefiniteMatchesFullPivotLu_data()
{
    // Eigenvalue range, then the diagonal scaling D (M -> D M D) of Phi's position and velocity
    // entries; relative tolerance on det against the full-pivot LU of the unscaled matrix times
    // det(D)^2 (elimination is insensitive to the scaling, so the bound is the conditioning's).
    QTest::addColumn<double>("lowestEigenvalue");
    QTest::addColumn<double>("highestEigenvalue");
    QTest::addColumn<double>("positionScale");
    QTest::addColumn<double>("velocityScale");
    QTest::addColumn<double>("relativeTolerance");
    QTest::newRow("well conditioned") << 0.5 << 2.0 << 1.0 << 1.0 << 1e-13;
    QTest::newRow("eigenvalues 1e-6..1e6") << 1e-6 << 1e6 << 1.0 << 1.0 << 1e-3;
    QTest::newRow("near singular, 1e-12..1") << 1e-12 << 1.0 << 1.0 << 1.0 << 1e-2;
    QTest::newRow("scaled like Phi") << 0.5 << 2.0 << std::sqrt(1e-3) << std::sqrt(1e8) << 1e-13;
    QTest::newRow("scaled like Phi, 1e-6..1e6") << 1e-6 << 1e6 << std::sqrt(1e-3) << std::sqrt(1e8) << 1e-3;
}

void TestDeterminant4::positiveDefiniteMatchesFullPivotLu()
{
    QFETCH(double, lowestEigenvalue);
    QFETCH(double, highestEigenvalue);
    QFETCH(double, positionScale);
    QFETCH(double, velocityScale);
    QFETCH(double, relativeTolerance);
    std::mt19937_64 rng(41);
    const Vec4 d(positionScale, positionScale, velocityScale, velocityScale);
    const double scaling = d.prod() * d.prod(); // det(D M D) = det(D)^2 det M
    for (int trial = 0; trial < 500; ++trial) {
        Vec4 lambda;
        const Mat4 m = randomSpd(rng, lowestEigenvalue, highestEigenvalue, &lambda);
        const Mat4 scaled = d.asDiagonal() * m * d.asDiagonal();
        const double reference = Eigen::FullPivLU<Mat4>(m).determinant() * scaling;
        const double det = positiveDefiniteDeterminant(scaled);
        QVERIFY2(std::abs(det - reference) <= relativeTolerance * reference,
                 qPrintable(QString::asprintf("trial %d: det %.17g, full-pivot LU %.17g, eigenvalues %g..%g", trial,
                                              det, reference, lambda.minCoeff(), lambda.maxCoeff())));
        // The packed form is the same routine: the same bits; the lower triangle is never read.
        QCOMPARE(positiveDefiniteDeterminant(packSymmetric(scaled)), det);
        // The grid's check, the same factorisation with reciprocal pivots: the same accuracy.
        const double ldlt = ldltDeterminant(packSymmetric(scaled));
        QVERIFY2(std::abs(ldlt - reference) <= relativeTolerance * reference,
                 qPrintable(QString::asprintf("trial %d: LDL^T %.17g, full-pivot LU %.17g", trial, ldlt, reference)));
        Mat4 upper = scaled.triangularView<Eigen::Upper>();
        upper.triangularView<Eigen::StrictlyLower>().setConstant(std::numeric_limits<double>::quiet_NaN());
        QCOMPARE(positiveDefiniteDeterminant(upper), det);
    }
}

void TestDeterminant4::notPositiveDefiniteIsZero_data()
{
    QTest::addColumn<int>("kind");
    QTest::newRow("indefinite") << 0;
    QTest::newRow("negative definite") << 1;
    QTest::newRow("zero") << 2;
    QTest::newRow("singular, last pivot zero") << 3;
    QTest::newRow("rank one") << 4;
    QTest::newRow("NaN on the diagonal") << 5;
    QTest::newRow("overflowing product") << 6;
}

void TestDeterminant4::notPositiveDefiniteIsZero()
{
    QFETCH(int, kind);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Vec4 u(1.0, 2.0, 3.0, 4.0);
    Mat4 singular = Mat4::Identity();
    singular(3, 3) = 0.0;
    const Mat4 matrices[] = {
        Vec4(1.0, -1.0, 1.0, -1.0).asDiagonal(), -Mat4::Identity(), Mat4::Zero(), singular, u * u.transpose(),
        Vec4(1.0, nan, 1.0, 1.0).asDiagonal(), Vec4(1e100, 1e100, 1e100, 1e100).asDiagonal(),
    };
    const Mat4 &matrix = matrices[kind];
    QCOMPARE(positiveDefiniteDeterminant(matrix), 0.0);
    QCOMPARE(positiveDefiniteDeterminant(packSymmetric(matrix)), 0.0);
    if (kind != 6) // ldltDeterminant returns an overflowing product as it is
        QCOMPARE(ldltDeterminant(packSymmetric(matrix)), 0.0);
}

void TestDeterminant4::cofactorMatchesFullPivotLuWhenEquilibrated()
{
    std::mt19937_64 rng(43);
    for (int trial = 0; trial < 500; ++trial) {
        // Unit diagonal, as the grid's tables are scaled (HeadingGrid.cpp, GridTables).
        const Mat4 m = randomSpd(rng, 1e-3, 1.0);
        const Vec4 s = m.diagonal().cwiseSqrt().cwiseInverse();
        const Mat4 equilibrated = s.asDiagonal() * m * s.asDiagonal();
        const double reference = Eigen::FullPivLU<Mat4>(equilibrated).determinant();
        const double det = cofactorDeterminant(packSymmetric(equilibrated));
        QVERIFY2(std::abs(det - reference) <= 1e-10 * reference,
                 qPrintable(QString::asprintf("trial %d: cofactor %.17g, full-pivot LU %.17g", trial, det, reference)));
        QVERIFY(std::abs(positiveDefiniteDeterminant(equilibrated) - reference) <= 1e-10 * reference);
    }
    // No test of definiteness: an indefinite matrix with a positive determinant scores positive.
    QCOMPARE(cofactorDeterminant(packSymmetric(Mat4(Vec4(1.0, -1.0, 1.0, -1.0).asDiagonal()))), 1.0);
}

QTEST_GUILESS_MAIN(TestDeterminant4)
#include "tst_determinant4.moc"
