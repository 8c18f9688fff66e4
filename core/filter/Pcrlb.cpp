#include "filter/Pcrlb.h"

#include <Eigen/Cholesky>

namespace msts {

Pcrlb::Pcrlb(const Mat4 &initialCovariance)
    : m_J(initialCovariance.ldlt().solve(Mat4::Identity()))
{
}

void Pcrlb::advance(const Mat4 &A, const Mat4 &Q, const Mat4 &phiAtTruth)
{
    const Mat4 predictedBound = Q + A * bound() * A.transpose();
    m_J = predictedBound.ldlt().solve(Mat4::Identity()) + phiAtTruth;
    m_J = (0.5 * (m_J + m_J.transpose())).eval(); // eval: the transpose would alias
}

Mat4 Pcrlb::bound() const
{
    return m_J.ldlt().solve(Mat4::Identity());
}

double Pcrlb::positionBoundM() const
{
    const Mat4 b = bound();
    return std::sqrt(b(state::X, state::X) + b(state::Y, state::Y));
}

double Pcrlb::velocityBoundMps() const
{
    const Mat4 b = bound();
    return std::sqrt(b(state::Vx, state::Vx) + b(state::Vy, state::Vy));
}

} // namespace msts
