#pragma once
// A small matrix-compare helper for the Qt tests: element-wise |actual - expected| <= absTol +
// relTol * |expected| (or an explicit tolerance per entry), with a message naming the worst entry
// when it fails.
#include <Eigen/Core>
#include <QString>
#include <QtTest/QTest>

#include <cmath>

namespace msts::test {

// Empty when |actual - expected| <= tolerance entry by entry; otherwise a description of the
// worst offending entry (a NaN anywhere is a mismatch).
template <typename Actual, typename Expected, typename Tolerance>
QString matrixMismatchWithin(const Eigen::MatrixBase<Actual> &actual, const Eigen::MatrixBase<Expected> &expected,
                             const Eigen::MatrixBase<Tolerance> &tolerance)
{
    if (actual.rows() != expected.rows() || actual.cols() != expected.cols() || tolerance.rows() != expected.rows()
        || tolerance.cols() != expected.cols())
        return QStringLiteral("size %1x%2, expected %3x%4")
            .arg(actual.rows())
            .arg(actual.cols())
            .arg(expected.rows())
            .arg(expected.cols());
    double worstExcess = 0.0;
    Eigen::Index worstRow = -1;
    Eigen::Index worstCol = -1;
    for (Eigen::Index i = 0; i < actual.rows(); ++i) {
        for (Eigen::Index j = 0; j < actual.cols(); ++j) {
            const double diff = std::abs(double(actual(i, j)) - double(expected(i, j)));
            const double tol = tolerance(i, j);
            const bool bad = !(diff <= tol);
            const double excess = !std::isfinite(diff) ? HUGE_VAL : (tol > 0.0 ? diff / tol : HUGE_VAL);
            if (bad && (worstRow < 0 || excess > worstExcess)) {
                worstExcess = excess;
                worstRow = i;
                worstCol = j;
            }
        }
    }
    if (worstRow < 0)
        return {};
    const double a = actual(worstRow, worstCol);
    const double e = expected(worstRow, worstCol);
    return QStringLiteral("entry (%1,%2): actual %3, expected %4, |diff| %5 > tolerance %6")
        .arg(worstRow)
        .arg(worstCol)
        .arg(a, 0, 'g', 17)
        .arg(e, 0, 'g', 17)
        .arg(std::abs(a - e), 0, 'g', 3)
        .arg(double(tolerance(worstRow, worstCol)), 0, 'g', 3);
}

// Element-wise |actual - expected| <= absTol + relTol * |expected|.
template <typename Actual, typename Expected>
QString matrixMismatch(const Eigen::MatrixBase<Actual> &actual, const Eigen::MatrixBase<Expected> &expected,
                       double relTol, double absTol)
{
    const Eigen::MatrixXd e = expected.template cast<double>();
    const Eigen::MatrixXd tolerance = (relTol * e.cwiseAbs()).array() + absTol;
    return matrixMismatchWithin(actual, e, tolerance);
}

// Largest absolute entry, for tolerances relative to a matrix's scale.
template <typename Derived>
double maxAbs(const Eigen::MatrixBase<Derived> &m)
{
    return m.cwiseAbs().maxCoeff();
}

} // namespace msts::test

// Fails the current test with the worst entry named.
#define MSTS_COMPARE_MATRIX(actual, expected, relTol, absTol)                                              \
    do {                                                                                                   \
        const QString mstsMismatch_ = msts::test::matrixMismatch((actual), (expected), (relTol), (absTol)); \
        QVERIFY2(mstsMismatch_.isEmpty(), qPrintable(mstsMismatch_));                                      \
    } while (false)

// The same with an explicit tolerance per entry.
#define MSTS_COMPARE_MATRIX_WITHIN(actual, expected, tolerance)                                             \
    do {                                                                                                   \
        const QString mstsMismatch_ = msts::test::matrixMismatchWithin((actual), (expected), (tolerance));  \
        QVERIFY2(mstsMismatch_.isEmpty(), qPrintable(mstsMismatch_));                                      \
    } while (false)
