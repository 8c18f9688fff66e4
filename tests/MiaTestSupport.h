#pragma once
// Helpers shared by the MIA tests (tst_trigonometricfit, tst_arcmaximiser, tst_mia): paper-like
// scenarios at random, an accurate determinant, and the trigonometric series, its least-squares
// fit and dense searches written out independently of TrigonometricFit and ArcMaximiser.
#include "model/Scenario.h"
#include "policy/PolicyContext.h"
#include "policy/PolicyObjectives.h"

#include <Eigen/LU>
#include <Eigen/QR>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace msts::test {

inline constexpr double kNegInf = -std::numeric_limits<double>::infinity();

inline const Mat4 kPredictedCovariance = Vec4(400.0, 400.0, 9.0, 9.0).asDiagonal();

// A paper-like scenario at random: the target somewhere 20-80 km from the base, receivers at
// ranges in [minRangeM, maxRangeM] from it with random headings; `transmitters` transmitters (the
// first at the origin, the others elsewhere, one of them moving).
inline Scenario randomScenario(std::mt19937 &rng, double minRangeM, double maxRangeM, int transmitters = 1,
                               int receivers = 2, int targets = 1)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
    Scenario s;
    s.policy.miaSamples = 0; // auto
    for (int j = 0; j < transmitters; ++j) {
        Transmitter tx;
        if (j > 0) {
            tx.positionM = {uniform(-40000.0, 40000.0), uniform(-20000.0, 20000.0)};
            tx.carrierHz = 9e9 + 0.5e9 * j;
            if (j == 1)
                tx.velocityMps = {60.0, -20.0};
        }
        s.transmitters.push_back(tx);
    }
    const Vec2 firstTarget = uniform(20000.0, 80000.0) * unitVector(uniform(0.2, kPi - 0.2));
    for (int t = 0; t < targets; ++t) {
        Target target;
        const Vec2 offset = t == 0 ? Vec2::Zero() : Vec2(uniform(-8000.0, 8000.0), uniform(-8000.0, 8000.0));
        target.positionM = firstTarget + offset;
        target.headingDeg = uniform(-180.0, 180.0);
        target.speedMps = uniform(50.0, 150.0);
        target.rcsM2 = uniform(30.0, 300.0);
        target.weight = t == 0 ? 1.0 : uniform(0.3, 2.0);
        s.targets.push_back(target);
    }
    for (int i = 0; i < receivers; ++i) {
        Receiver r;
        r.positionM = firstTarget + uniform(minRangeM, maxRangeM) * unitVector(uniform(-kPi, kPi));
        r.headingDeg = uniform(-180.0, 180.0);
        s.receivers.push_back(r);
    }
    return s;
}

// A determinant that survives Phi's conditioning (position and velocity information differ by
// ~1e8; det Phi can be 1e-12 of the diagonal's product): LU with full pivoting on the
// symmetrically equilibrated matrix. (Matrix4d::determinant(), a cofactor expansion, returns
// rounding noise on such matrices.)
inline double accurateDeterminant(const Mat4 &matrix)
{
    const Vec4 d = matrix.diagonal().cwiseAbs().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    const Mat4 equilibrated = d.asDiagonal() * matrix * d.asDiagonal();
    return equilibrated.fullPivLu().determinant() / (d.prod() * d.prod());
}

// det of the sum over receivers' Phi at the given headings, for target t, from informationAt.
inline double detPhi(const PolicyContext &context, const std::vector<double> &headings, int target = 0,
              bool priorForm = false)
{
    Mat4 phi = informationAt(context, headings)[target];
    if (priorForm)
        phi += context.targets[target].information;
    return accurateDeterminant(phi);
}

// The series a0 + sum (a_m cos m theta + b_m sin m theta), written out independently.
inline double seriesAt(const Eigen::VectorXd &c, double theta)
{
    double v = c[0];
    for (int m = 1; 2 * m < c.size(); ++m)
        v += c[2 * m - 1] * std::cos(m * theta) + c[2 * m] * std::sin(m * theta);
    return v;
}

// Least squares by QR on the design matrix: the reference for TrigonometricFit.
inline Eigen::VectorXd leastSquaresFit(const Eigen::VectorXd &samples, int harmonics)
{
    const int L = static_cast<int>(samples.size());
    Eigen::MatrixXd design(L, 2 * harmonics + 1);
    for (int l = 0; l < L; ++l) {
        const double theta = 2.0 * kPi * l / L;
        design(l, 0) = 1.0;
        for (int m = 1; m <= harmonics; ++m) {
            design(l, 2 * m - 1) = std::cos(m * theta);
            design(l, 2 * m) = std::sin(m * theta);
        }
    }
    return design.colPivHouseholderQr().solve(samples);
}

inline Eigen::VectorXd randomCoefficients(std::mt19937 &rng, int harmonics, double topScale = 1.0)
{
    std::normal_distribution<double> normal;
    Eigen::VectorXd c(2 * harmonics + 1);
    for (int k = 0; k < c.size(); ++k)
        c[k] = normal(rng);
    if (harmonics > 0) {
        c[2 * harmonics - 1] *= topScale;
        c[2 * harmonics] *= topScale;
    }
    return c;
}

inline bool insideArcs(double theta, const std::vector<HeadingInterval> &arcs, double slack = 1e-12)
{
    for (const HeadingInterval &a : arcs)
        if (theta >= a.loRad - slack && theta <= a.hiRad + slack)
            return true;
    return false;
}

// Dense search of f over the arcs with `points` points per arc (ends included).
template <typename F>
double denseMaximum(const std::vector<HeadingInterval> &arcs, int points, F f)
{
    double best = kNegInf;
    for (const HeadingInterval &a : arcs)
        for (int s = 0; s < points; ++s) {
            const double v = f(a.loRad + (a.hiRad - a.loRad) * s / (points - 1));
            if (v > best)
                best = v;
        }
    return best;
}

} // namespace msts::test
