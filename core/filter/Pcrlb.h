#pragma once
// Posterior Cramer-Rao bound along the realised trajectories (MODEL.md sec. 9): the Tichavsky
// recursion for linear-Gaussian dynamics, J_k = (Q + A J_k-1^-1 A^T)^-1 + Phi_k(true state).
#include "model/Geometry.h"

namespace msts {

class Pcrlb {
public:
    Pcrlb() = default;
    explicit Pcrlb(const Mat4 &initialCovariance);

    void advance(const Mat4 &A, const Mat4 &Q, const Mat4 &phiAtTruth);

    const Mat4 &information() const { return m_J; }
    Mat4 bound() const; // J^-1
    // sqrt([J^-1]_00 + [J^-1]_11) (m).
    double positionBoundM() const;
    // sqrt([J^-1]_22 + [J^-1]_33) (m/s).
    double velocityBoundMps() const;

  private:
    Mat4 m_J = Mat4::Identity();
};

} // namespace msts
