#pragma once
// The harmonic model behind MIA (MODEL.md 7.3 and 8, paper Sec. III-C, eq. 36-37): a trigonometric
// series in the heading,
//     J(theta) ~ a0 + sum_{m=1..K} ( a_m cos m theta + b_m sin m theta ),     K = 2M harmonics,
// fitted by least squares to L samples at theta_l = 2 pi l / L, and its maximisation over arcs of
// headings (ArcMaximiser.h). Coefficients are stored as [a0, a1, b1, a2, b2, ..., aK, bK].
#include "model/Geometry.h"

#include <Eigen/Core>
#include <vector>

namespace msts {

// The least-squares fit. The pseudo-inverse of the L x (2K+1) design matrix depends only on L and
// K, so it is computed once here and a fit is one matrix-vector product.
class TrigonometricFit {
public:
    TrigonometricFit(int sampleCount, int harmonics);

    int sampleCount() const { return m_sampleCount; }
    int harmonics() const { return m_harmonics; }
    int coefficientCount() const { return 2 * m_harmonics + 1; }
    // theta_l = 2 pi l / L, from east, on the full circle.
    double sampleHeadingRad(int l) const { return 2.0 * kPi * l / m_sampleCount; }
    // [cos, sin] of sampleHeadingRad(l), computed once.
    const Vec2 &sampleUnit(int l) const { return m_sampleUnits[l]; }
    const Eigen::MatrixXd &pseudoInverse() const { return m_pseudoInverse; }

    // coefficients = pinv * samples; coefficients must already have coefficientCount() rows.
    void fit(const Eigen::Ref<const Eigen::VectorXd> &samples, Eigen::Ref<Eigen::VectorXd> coefficients) const
    {
        coefficients.noalias() = m_pseudoInverse * samples;
    }

private:
    int m_sampleCount = 0;
    int m_harmonics = 0;
    Eigen::MatrixXd m_pseudoInverse;
    std::vector<Vec2> m_sampleUnits;
};

// A series and its first two derivatives with respect to the heading at one point.
struct SeriesPoint {
    double value = 0.0;
    double slope = 0.0;
    double curvature = 0.0;
};
double seriesValue(const Eigen::Ref<const Eigen::VectorXd> &coefficients, double thetaRad);
SeriesPoint seriesPoint(const Eigen::Ref<const Eigen::VectorXd> &coefficients, double thetaRad);
// The same at the heading whose cosine and sine are given.
SeriesPoint seriesPointOnCircle(const Eigen::Ref<const Eigen::VectorXd> &coefficients, double cosTheta,
                                double sinTheta);

} // namespace msts
