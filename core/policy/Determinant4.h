#pragma once
// Determinants of symmetric 4x4 matrices: the information matrices Phi and P^-1 + Phi of MII and
// MIA (MODEL.md 7.2, 7.3), whose entries span 1e-3 (position) to 1e8 (velocity), so that det Phi
// can be 1e-12 of the product of its diagonal. Inline: MIA and the heading grid call them in their
// innermost loops.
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

// Symmetric Gaussian elimination of the upper triangle a[r][c], c >= r, in place.
inline double eliminationDeterminant(double a[4][4])
{
    double det = 1.0;
    for (int k = 0; k < 4; ++k) {
        const double pivot = a[k][k];
        if (!(pivot > 0.0))
            return 0.0;
        det *= pivot;
        for (int r = k + 1; r < 4; ++r) {
            const double factor = a[k][r] / pivot;
            for (int c = r; c < 4; ++c)
                a[r][c] -= factor * a[k][c];
        }
    }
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
    double a[4][4];
    for (int r = 0; r < 4; ++r)
        for (int c = r; c < 4; ++c)
            a[r][c] = m(r, c);
    return detail::eliminationDeterminant(a);
}

inline double positiveDefiniteDeterminant(const SymmetricPacked4 &m)
{
    double a[4][4];
    for (int r = 0, n = 0; r < 4; ++r)
        for (int c = r; c < 4; ++c)
            a[r][c] = m[n++];
    return detail::eliminationDeterminant(a);
}

// det M by the Laplace expansion in 2x2 minors of rows (0, 1) and (2, 3): no division, but no test
// of definiteness either, and it loses digits when the entries' scales spread. The heading grid's
// score: it equilibrates its matrices first and confirms a new best with
// positiveDefiniteDeterminant.
inline double cofactorDeterminant(const SymmetricPacked4 &m)
{
    const double a00 = m[0], a01 = m[1], a02 = m[2], a03 = m[3];
    const double a11 = m[4], a12 = m[5], a13 = m[6];
    const double a22 = m[7], a23 = m[8], a33 = m[9];
    const double s0 = a00 * a11 - a01 * a01;
    const double s1 = a00 * a12 - a01 * a02;
    const double s2 = a00 * a13 - a01 * a03;
    const double s3 = a01 * a12 - a11 * a02;
    const double s4 = a01 * a13 - a11 * a03;
    const double s5 = a02 * a13 - a12 * a03;
    const double c5 = a22 * a33 - a23 * a23;
    const double c4 = a12 * a33 - a13 * a23;
    const double c3 = a12 * a23 - a13 * a22;
    const double c2 = a02 * a33 - a03 * a23;
    const double c1 = a02 * a23 - a03 * a22;
    return s0 * c5 - s1 * c4 + s2 * c3 + s3 * c2 - s4 * c1 + s5 * s5;
}

} // namespace msts
