#pragma once
// The maximisation of fitted trigonometric series (TrigonometricFit.h) over arcs of headings, for
// MIA (MODEL.md 7.3 and 8): one series by its arc ends and stationary headings (the roots of the
// derivative's polynomial, ArcMaximiserRoots.cpp), a weighted sum of their logarithms by a dense
// scan and Newton refinement.
#include "policy/PolicyContext.h" // HeadingInterval
#include "policy/TrigonometricFit.h"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <complex>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace msts {

struct ArcMaximum {
    bool found = false; // false: no arc, or (log sum) no point where every fit is positive
    double headingRad = 0.0;
    double value = -std::numeric_limits<double>::infinity();
};

// Maximisation of fitted series over a union of arcs [loRad, hiRad] (unwrapped, hiRad - loRad <=
// 2 pi being the usual case; the whole circle is [theta - pi, theta + pi]). The buffers for the
// polynomial roots and the dense scans are owned here and sized once, so that maximise() does not
// allocate in the policy's per-step loop.
class ArcMaximiser {
public:
    // How the polynomial's roots are found. Aberth: first the roots on the unit circle that a sign
    // change of J' at kScanPerHarmonic * K equally spaced headings brackets, each polished by a
    // safeguarded Newton iteration in theta and deflated from the polynomial; then the rest
    // (roots off the circle, and pairs closer than the scan spacing) by the quadratic formula when
    // two remain, or else by the Aberth-Ehrlich iteration, which falls back on the companion
    // matrix if it does not converge. Companion: the companion matrix's eigenvalues of the whole
    // polynomial, always (the tests' independent reference).
    enum class RootFinder { Aberth, Companion };
    static constexpr int kScanPerHarmonic = 8;
    static constexpr double kStartPhase = 0.4; // rad: Aberth's starts, off the symmetric positions

    explicit ArcMaximiser(int harmonics, RootFinder rootFinder = RootFinder::Aberth);

    int harmonics() const { return m_harmonics; }
    RootFinder rootFinder() const { return m_rootFinder; }

    // The stationary headings of the series, in (-pi, pi]: the angles of the roots of the
    // degree-2K polynomial z^K J'(theta), z = exp(i theta), in whose coefficients z^(K+m) has
    // m (b_m + i a_m) / 2 and z^(K-m) has m (b_m - i a_m) / 2. Every root gives its angle (the
    // projection onto the unit circle), with no tolerance on | |z| - 1 |: rounding moves a root of
    // multiplicity m off the circle by ~eps^(1/m) (6e-6 for a triple one), so a tolerance could
    // only lose true stationary points, while the roots off the circle are at most 2K extra
    // candidates, harmless where every candidate is scored on the series. The span points into
    // this object's buffer.
    std::span<const double> stationaryHeadings(const Eigen::Ref<const Eigen::VectorXd> &coefficients);

    // The maximum of one series over the arcs (MODEL.md 7.3): candidates are every arc's ends and
    // the stationary headings inside it, each scored on the series. Ties: the first candidate.
    ArcMaximum maximise(const Eigen::Ref<const Eigen::VectorXd> &coefficients, std::span<const HeadingInterval> arcs);

    // The maximum of sum_t w_t ln(series_t) over the arcs (MODEL.md 8), one series per column of
    // coefficients: a dense scan of each arc (scanIntervals(width) + 1 points, ends included), then a
    // safeguarded Newton refinement on the analytic derivatives from every local maximum of the
    // scan. Points where a series with non-zero weight is <= 0 score -infinity and are skipped.
    ArcMaximum maximiseLogSum(const Eigen::Ref<const Eigen::MatrixXd> &coefficients, std::span<const double> weights,
                              std::span<const HeadingInterval> arcs);

    // The log-sum objective at one heading, with its first two derivatives (slope and curvature
    // are zero where the value is -infinity).
    SeriesPoint logSumPoint(const Eigen::Ref<const Eigen::MatrixXd> &coefficients, std::span<const double> weights,
                            double thetaRad);

    // The scan's intervals over an arc of widthRad: kScanSpacingRad apart, at least
    // kMinScanIntervals and at most kScanIntervals. The log sum's stationary points are roots of a
    // trigonometric polynomial of degree T K (2 T K of them at most around the circle), so the
    // spacing is set by the series' degree, not by the arc: a turn box of +-20 deg gets 16.
    static int scanIntervals(double widthRad);
    static constexpr int kScanIntervals = 64;
    static constexpr int kMinScanIntervals = 16;
    static constexpr double kScanSpacingRad = 2.0 * kPi / 128.0;

  private:
    using Complex = std::complex<double>;

    // Roots of sum_k m_polynomial[k] z^k for k = 0..degree (degree >= 1, leading coefficient non
    // zero) into m_roots, by the chosen root finder.
    void findRoots(int degree);
    // RootFinder::Aberth's first pass, on the untrimmed polynomial of degree 2K in m_polynomial:
    // the bracketed circle roots into m_angles and m_unitRoots, deflated (m_polynomial then holds
    // the quotient, of degree 2K - count); their count, or 0 with nothing changed when the scan
    // finds no sign change or more than 2K.
    int circleRoots(const Eigen::Ref<const Eigen::VectorXd> &coefficients);
    // J' (and J'' when asked) at the scan headings into m_scanSlopes (m_scanCurvatures).
    void scanSlopes(const Eigen::Ref<const Eigen::VectorXd> &coefficients, bool withCurvature);
    // The root of J' in the scan bracket [theta_s, theta_s+1], where J' changes sign: its offset
    // from theta_s and its point on the unit circle.
    struct BracketRoot {
        double offset = 0.0;
        Complex unit;
    };
    BracketRoot bracketedRoot(const Eigen::Ref<const Eigen::VectorXd> &coefficients, int s) const;
    // maximise()'s short way for RootFinder::Aberth: the stationary points inside the arcs into
    // m_arcCandidates, when bounds on J''' and J'' certify that the scan brackets every one of
    // them; false (use the roots) otherwise.
    struct DerivativeBounds {
        double secondDerivative = 0.0; // sum_m m^2 |(a_m, b_m)| >= |J''|
        double thirdDerivative = 0.0;  // sum_m m^3 |(a_m, b_m)| >= |J'''|
    };
    static DerivativeBounds derivativeBounds(const Eigen::Ref<const Eigen::VectorXd> &coefficients);
    bool certifiedArcCandidates(const Eigen::Ref<const Eigen::VectorXd> &coefficients,
                                std::span<const HeadingInterval> arcs, const DerivativeBounds &bounds);
    bool aberth(const Complex *p, int degree);
    void companionRoots(const Complex *p, int degree);
    void fillHarmonicTable(double thetaRad);
    // The log sum's value alone at the heading whose cosine and sine are given (the scan's points).
    double logSumValue(const Eigen::Ref<const Eigen::MatrixXd> &coefficients, std::span<const double> weights,
                       double cosTheta, double sinTheta);
    // Safeguarded Newton ascent of the log sum inside [loRad, hiRad], from startRad.
    ArcMaximum refineLogSum(const Eigen::Ref<const Eigen::MatrixXd> &coefficients, std::span<const double> weights,
                            double loRad, double hiRad, double startRad, double startValue);

    int m_harmonics = 0;
    RootFinder m_rootFinder = RootFinder::Aberth;
    std::vector<Complex> m_polynomial; // 2K + 1 coefficients, z^0 first
    std::vector<Complex> m_roots;
    std::vector<double> m_moduli; // |p_k|
    std::vector<char> m_converged;
    std::vector<double> m_angles;
    std::vector<Complex> m_unitRoots;       // the roots projected onto the unit circle
    std::vector<Complex> m_startDirections; // Aberth's starting directions for degree 2K
    std::vector<double> m_harmonicTable; // cos m theta, sin m theta, m = 1..K
    std::vector<double> m_scanCos, m_scanSin; // of the scan headings
    std::vector<double> m_scanSlopeTable;     // m cos m theta_s, m sin m theta_s, m = 1..K, per scan heading
    std::vector<double> m_scanSlopes;         // J' at the scan headings
    std::vector<double> m_scanCurvatures;     // J'' at the scan headings (certifiedArcCandidates)
    struct ArcCandidate {
        double headingRad = 0.0;
        double value = 0.0;
    };
    std::vector<ArcCandidate> m_arcCandidates;
    std::vector<double> m_scan;          // the dense scan's values
    std::vector<double> m_fitValues;     // logSumValue's fits at one heading, one per target
    Eigen::MatrixXcd m_companion;
    // Held by pointer: Eigen leaves a solver's ComputationInfo uninitialised until its first
    // compute(), and a member-wise move (MiaPolicy::prepare's m_maximiser = ArcMaximiser(K))
    // would read that indeterminate enum (UBSan: invalid value for ComputationInfo). A move now
    // only hands the pointer over.
    std::unique_ptr<Eigen::ComplexEigenSolver<Eigen::MatrixXcd>> m_eigenSolver;
};

} // namespace msts
