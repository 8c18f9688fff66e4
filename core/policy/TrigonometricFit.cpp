#include "policy/TrigonometricFit.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace msts {

TrigonometricFit::TrigonometricFit(int sampleCount, int harmonics)
    : m_sampleCount(std::max(sampleCount, 1)), m_harmonics(std::max(harmonics, 0))
{
    // Design matrix: row l = [1, cos theta_l, sin theta_l, ..., cos K theta_l, sin K theta_l].
    Eigen::MatrixXd design(m_sampleCount, coefficientCount());
    for (int l = 0; l < m_sampleCount; ++l) {
        const double theta = sampleHeadingRad(l);
        m_sampleUnits.push_back(unitVector(theta));
        design(l, 0) = 1.0;
        for (int m = 1; m <= m_harmonics; ++m) {
            design(l, 2 * m - 1) = std::cos(m * theta);
            design(l, 2 * m) = std::sin(m * theta);
        }
    }
    // The least-squares (minimum-norm if L < 2K + 1 or the harmonics alias) solution operator.
    m_pseudoInverse = design.completeOrthogonalDecomposition().pseudoInverse();
}

SeriesPoint seriesPointOnCircle(const Eigen::Ref<const Eigen::VectorXd> &coefficients, double cosTheta,
                                double sinTheta)
{
    const int harmonics = static_cast<int>((coefficients.size() - 1) / 2);
    double cm = 1.0;
    double sm = 0.0;
    SeriesPoint p;
    p.value = coefficients[0];
    for (int m = 1; m <= harmonics; ++m) {
        const double next = cm * cosTheta - sm * sinTheta; // exp(i m theta) = exp(i (m-1) theta) exp(i theta)
        sm = sm * cosTheta + cm * sinTheta;
        cm = next;
        const double a = coefficients[2 * m - 1];
        const double b = coefficients[2 * m];
        const double harmonic = a * cm + b * sm;
        p.value += harmonic;
        p.slope += m * (b * cm - a * sm);
        p.curvature -= m * m * harmonic;
    }
    return p;
}

SeriesPoint seriesPoint(const Eigen::Ref<const Eigen::VectorXd> &coefficients, double thetaRad)
{
    return seriesPointOnCircle(coefficients, std::cos(thetaRad), std::sin(thetaRad));
}

double seriesValue(const Eigen::Ref<const Eigen::VectorXd> &coefficients, double thetaRad)
{
    return seriesPoint(coefficients, thetaRad).value;
}

} // namespace msts
