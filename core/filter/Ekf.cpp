#include "filter/Ekf.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <limits>

namespace msts {

Mat4 transitionMatrix(double stepS)
{
    Mat4 A = Mat4::Identity();
    A(state::X, state::Vx) = stepS;
    A(state::Y, state::Vy) = stepS;
    return A;
}

void Ekf::predict(const Mat4 &A, const Mat4 &Q)
{
    m_x = A * m_x;
    m_P = A * m_P * A.transpose() + Q;
    m_P = (0.5 * (m_P + m_P.transpose())).eval(); // eval: the transpose would alias
}

bool Ekf::update(const std::vector<Observation> &observations)
{
    const Vec4 xPredicted = m_x;
    Vec4 x = m_x;
    Mat4 P = m_P;
    for (const Observation &obs : observations) {
        const Mat24 &H = obs.channel->H;
        const Mat2 R = obs.channel->rDiag.asDiagonal();
        const Mat2 S = H * P * H.transpose() + R;
        const Eigen::LLT<Mat2> llt(S);
        if (llt.info() != Eigen::Success)
            return false;
        const Eigen::Matrix<double, 4, 2> K = llt.solve(H * P).transpose(); // P H^T S^-1
        const Vec2 innovation = obs.z - obs.channel->z - H * (x - xPredicted);
        x += K * innovation;
        const Mat4 IKH = Mat4::Identity() - K * H;
        P = IKH * P * IKH.transpose() + K * R * K.transpose(); // Joseph form
        P = (0.5 * (P + P.transpose())).eval();
    }
    if (!x.allFinite() || !P.allFinite())
        return false;
    m_x = x;
    m_P = P;
    return true;
}

double Ekf::nees(const Vec4 &trueState) const
{
    const Vec4 e = m_x - trueState;
    // |L^-1 e|^2 with P = L L^T: never negative, where e . (P^-1 e) can be when P is badly
    // conditioned.
    const Eigen::LLT<Mat4> llt(m_P);
    if (llt.info() == Eigen::Success)
        return llt.matrixL().solve(e).squaredNorm();
    // P has lost positive definiteness to rounding (in a diverged run, where it spans 1e20):
    // the nearest positive definite matrix, its eigenvalues floored at eps times the largest,
    // gives the huge value such a filter deserves instead of a negative or NaN one.
    const Eigen::SelfAdjointEigenSolver<Mat4> eigen(m_P);
    const Vec4 lambda = eigen.eigenvalues();
    const double floor = std::numeric_limits<double>::epsilon() * std::max(lambda.cwiseAbs().maxCoeff(), 1e-300);
    const Vec4 projected = eigen.eigenvectors().transpose() * e;
    return (projected.array().square() / lambda.array().max(floor)).sum();
}

} // namespace msts
