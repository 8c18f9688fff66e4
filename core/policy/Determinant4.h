#pragma once
// Determinants of symmetric 4x4 matrices: the information matrices Phi and P^-1 + Phi of MII and
// MIA (MODEL.md 7.2, 7.3), whose entries span 1e-3 (position) to 1e8 (velocity), so that det Phi
// can be 1e-12 of the product of its diagonal. Inline: MIA and the heading grid call them in their
// innermost loops. Three routines, each for what its caller relies on: MIA's samples
// (positiveDefiniteDeterminant), the grid's definiteness check (ldltDeterminant) and the grid's
// division-free score (cofactorDeterminant).
#include "model/Geometry.h"

#include <array>
#include <cmath>

namespace msts {

// A symmetric 4x4 matrix packed as its upper triangle, row by row:
// (0,0) (0,1) (0,2) (0,3) (1,1) (1,2) (1,3) (2,2) (2,3) (3,3).
using SymmetricPacked4 = std::array<double, 10>;

inline SymmetricPacked4 packSymmetric(const Mat4 &m)
{
    return {m(0, 0), m(0, 1), m(0, 2), m(0, 3), m(1, 1), m(1, 2), m(1, 3), m(2, 2), m(2, 3), m(3, 3)};
}

namespace detail {

// Symmetric Gaussian elimination of the upper triangle, written out: pivot k, then every entry
// (r, c), k < r <= c, less (a_kr / pivot) a_kc, in the order of the loop over k, r, c.
inline double eliminationDeterminant(double a00, double a01, double a02, double a03, double a11, double a12,
                                     double a13, double a22, double a23, double a33)
{
    if (!(a00 > 0.0))
        return 0.0;
    double det = 1.0 * a00;
    const double f01 = a01 / a00;
    a11 -= f01 * a01;
    a12 -= f01 * a02;
    a13 -= f01 * a03;
    const double f02 = a02 / a00;
    a22 -= f02 * a02;
    a23 -= f02 * a03;
    const double f03 = a03 / a00;
    a33 -= f03 * a03;
    if (!(a11 > 0.0))
        return 0.0;
    det *= a11;
    const double f12 = a12 / a11;
    a22 -= f12 * a12;
    a23 -= f12 * a13;
    const double f13 = a13 / a11;
    a33 -= f13 * a13;
    if (!(a22 > 0.0))
        return 0.0;
    det *= a22;
    const double f23 = a23 / a22;
    a33 -= f23 * a23;
    if (!(a33 > 0.0))
        return 0.0;
    det *= a33;
    return std::isfinite(det) ? det : 0.0;
}

} // namespace detail

// det M of a symmetric positive semi-definite matrix as the product of the pivots of symmetric
// Gaussian elimination (LDL^T without pivoting: backward stable for such matrices, like Cholesky,
// and without its square roots, and insensitive to diagonal scaling, so it keeps the relative
// accuracy where the cofactor expansion of Matrix4d::determinant() returns rounding noise); 0
// where a pivot is not positive (M not positive definite to rounding, as Eigen's LLT would report)
// or the product is not finite. Reads the upper triangle only.
inline double positiveDefiniteDeterminant(const Mat4 &m)
{
    return detail::eliminationDeterminant(m(0, 0), m(0, 1), m(0, 2), m(0, 3), m(1, 1), m(1, 2), m(1, 3), m(2, 2),
                                          m(2, 3), m(3, 3));
}

inline double positiveDefiniteDeterminant(const SymmetricPacked4 &m)
{
    return detail::eliminationDeterminant(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8], m[9]);
}

// det M by the unrolled LDL^T factorisation with reciprocal pivots (l = m * (1 / d)): the heading
// grid's check that a new best is positive definite, which has to agree with miiCost's LLT on
// the margin. Its rounding differs from positiveDefiniteDeterminant's, and on nearly singular
// matrices so does the verdict (measured: with the grid on positiveDefiniteDeterminant, two-targets
// under MII changes from step 1298), so both are kept, each where its bits are relied on.
// 0 where a pivot is not positive; an overflowing product is returned as it is.
inline double ldltDeterminant(const SymmetricPacked4 &m)
{
    // M = L D L^T with unit lower L; det M = d0 d1 d2 d3.
    const double d0 = m[0];
    if (!(d0 > 0.0))
        return 0.0;
    const double r0 = 1.0 / d0;
    const double l10 = m[1] * r0;
    const double l20 = m[2] * r0;
    const double l30 = m[3] * r0;
    const double d1 = m[4] - m[1] * l10;
    if (!(d1 > 0.0))
        return 0.0;
    const double r1 = 1.0 / d1;
    const double s12 = m[5] - m[1] * l20; // the Schur complement after the first pivot
    const double s13 = m[6] - m[1] * l30;
    const double l21 = s12 * r1;
    const double l31 = s13 * r1;
    const double d2 = m[7] - m[2] * l20 - s12 * l21;
    if (!(d2 > 0.0))
        return 0.0;
    const double s23 = m[8] - m[2] * l30 - s12 * l31;
    const double d3 = m[9] - m[3] * l30 - s13 * l31 - s23 * s23 / d2;
    if (!(d3 > 0.0))
        return 0.0;
    return d0 * d1 * d2 * d3;
}

// The 2x2 minors of rows (0, 1) (s) and of rows (2, 3) (c) of a symmetric 4x4 matrix: the
// Laplace expansion's terms, shared by cofactorDeterminant and the grid's adjugate (HeadingGrid).
struct LaplaceMinors {
    explicit LaplaceMinors(const SymmetricPacked4 &m)
        : s0(m[0] * m[4] - m[1] * m[1]), s1(m[0] * m[5] - m[1] * m[2]), s2(m[0] * m[6] - m[1] * m[3]),
          s3(m[1] * m[5] - m[4] * m[2]), s4(m[1] * m[6] - m[4] * m[3]), s5(m[2] * m[6] - m[5] * m[3]),
          c1(m[2] * m[8] - m[3] * m[7]), c2(m[2] * m[9] - m[3] * m[8]), c3(m[5] * m[8] - m[6] * m[7]),
          c4(m[5] * m[9] - m[6] * m[8]), c5(m[7] * m[9] - m[8] * m[8])
    {
    }
    // c0 = a02 a13 - a03 a12 is s5, by symmetry.
    double determinant() const { return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * s5; }

    double s0, s1, s2, s3, s4, s5;
    double c1, c2, c3, c4, c5;
};

// det M by the Laplace expansion in 2x2 minors of rows (0, 1) and (2, 3): no division, but no test
// of definiteness either, and it loses digits when the entries' scales spread. The heading grid's
// score: it equilibrates its matrices first and confirms a new best with ldltDeterminant.
inline double cofactorDeterminant(const SymmetricPacked4 &m) { return LaplaceMinors(m).determinant(); }

} // namespace msts
