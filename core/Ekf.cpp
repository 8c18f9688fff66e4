#include "Ekf.h"

#include <Eigen/Cholesky>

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
    return e.dot(m_P.ldlt().solve(e));
}

} // namespace msts
