#include "policy/TrigonometricFit.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

namespace msts {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNegInf = -std::numeric_limits<double>::infinity();

// Polynomial coefficients below this fraction of the largest are zero: a vanishing top harmonic
// lowers the degree instead of sending roots to infinity.
constexpr double kNegligibleCoefficient = 1e-13;
constexpr int kAberthIterations = 80;
constexpr double kSettledStep = 1e-6;
constexpr int kCircleIterations = 60;
// The cosine and sine of an angle, by their Taylor series up to x^14 and x^15 where |x| <= 0.4
// (the first omitted terms are below 1e-19: exact to rounding), else by the library. The scan
// brackets are at most 0.4 rad wide for two or more harmonics, so the circle roots' starts and
// Newton steps take no library call.
inline void rotation(double x, double &c, double &s)
{
    if (!(std::abs(x) <= 0.4)) {
        c = std::cos(x);
        s = std::sin(x);
        return;
    }
    const double x2 = x * x;
    c = 1.0 + x2 * (-1.0 / 2 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 + x2 * (1.0 / 40320 + x2 * (-1.0 / 3628800
        + x2 * (1.0 / 479001600 + x2 * (-1.0 / 87178291200.0)))))));
    s = x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880 + x2 * (-1.0 / 39916800
        + x2 * (1.0 / 6227020800.0 + x2 * (-1.0 / 1307674368000.0))))))));
}
// Safety factor on the stationary-point exclusion of maximise() against rounding in J'.
constexpr double kRootFreeMargin = 1.0 + 1e-9;
constexpr double kStartPhase = 0.4; // rad, off the symmetric positions

// a / b without the library's overflow-guarded path (the polynomials are scaled to max |p_k| = 1).
inline std::complex<double> divide(std::complex<double> a, std::complex<double> b)
{
    const double d = b.real() * b.real() + b.imag() * b.imag();
    return {(a.real() * b.real() + a.imag() * b.imag()) / d, (a.imag() * b.real() - a.real() * b.imag()) / d};
}

// a * b without the library's NaN-recovery path (plain four-multiply formula).
inline std::complex<double> multiply(std::complex<double> a, std::complex<double> b)
{
    return {a.real() * b.real() - a.imag() * b.imag(), a.real() * b.imag() + a.imag() * b.real()};
}

// x mod 2 pi in [0, 2 pi).
inline double positiveTurn(double rad)
{
    const double turn = 2.0 * kPi;
    double r = rad - turn * std::floor(rad / turn);
    if (r >= turn || r < 0.0)
        r = 0.0;
    return r;
}

} // namespace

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

ArcMaximiser::ArcMaximiser(int harmonics, RootFinder rootFinder)
    : m_harmonics(std::max(harmonics, 0)), m_rootFinder(rootFinder), m_polynomial(2 * m_harmonics + 1),
      m_roots(2 * m_harmonics), m_moduli(2 * m_harmonics + 1), m_converged(2 * m_harmonics),
      m_angles(2 * m_harmonics), m_harmonicTable(2 * m_harmonics), m_scan(kScanIntervals + 1),
      m_companion(2 * m_harmonics, 2 * m_harmonics), m_eigenSolver(2 * m_harmonics)
{
    const int n = 2 * m_harmonics;
    m_startDirections.resize(n);
    m_unitRoots.resize(n);
    for (int k = 0; k < n; ++k)
        m_startDirections[k] = std::polar(1.0, 2.0 * kPi * k / n + kStartPhase);
    const int scan = kScanPerHarmonic * m_harmonics;
    for (int s = 0; s < scan; ++s) {
        const double theta = 2.0 * kPi * s / scan;
        m_scanCos.push_back(std::cos(theta));
        m_scanSin.push_back(std::sin(theta));
        for (int m = 1; m <= m_harmonics; ++m) {
            m_scanSlopeTable.push_back(m * std::cos(m * theta));
            m_scanSlopeTable.push_back(m * std::sin(m * theta));
        }
    }
    m_scanSlopes.resize(scan);
    m_scanCurvatures.resize(scan);
}

void ArcMaximiser::scanSlopes(const Eigen::Ref<const Eigen::VectorXd> &coefficients, bool withCurvature)
{
    const int n = 2 * m_harmonics;
    const int scan = static_cast<int>(m_scanSlopes.size());
    // J'(theta_s) = sum_m m (b_m cos m theta_s - a_m sin m theta_s) and
    // J''(theta_s) = -sum_m m^2 (a_m cos m theta_s + b_m sin m theta_s), from the table.
    const double *table = m_scanSlopeTable.data();
    for (int s = 0; s < scan; ++s, table += n) {
        double slope = 0.0;
        double curvature = 0.0;
        for (int m = 1; m <= m_harmonics; ++m) {
            const double a = coefficients[2 * m - 1];
            const double b = coefficients[2 * m];
            slope += b * table[2 * m - 2] - a * table[2 * m - 1];
            if (withCurvature)
                curvature -= m * (a * table[2 * m - 2] + b * table[2 * m - 1]);
        }
        m_scanSlopes[s] = slope;
        m_scanCurvatures[s] = curvature;
    }
}

ArcMaximiser::BracketRoot ArcMaximiser::bracketedRoot(const Eigen::Ref<const Eigen::VectorXd> &coefficients, int s) const
{
    // Safeguarded Newton on J' in the bracket [lo, hi] (offsets from the scan heading s), from its
    // secant point. The point is carried as (cos, sin): a small step rotates it by a short series
    // instead of a sine and cosine.
    const int scan = static_cast<int>(m_scanSlopes.size());
    const double width = 2.0 * kPi / scan;
    const double left = m_scanSlopes[s];
    const double right = m_scanSlopes[(s + 1) % scan];
    const bool leftPositive = left > 0.0;
    double lo = 0.0;
    double hi = width;
    double offset = std::clamp(width * left / (left - right), 0.0, width);
    if (!std::isfinite(offset))
        offset = 0.5 * width;
    double c = 0.0;
    double sn = 0.0;
    rotation(offset, c, sn);
    double cosTheta = m_scanCos[s] * c - m_scanSin[s] * sn;
    double sinTheta = m_scanSin[s] * c + m_scanCos[s] * sn;
    for (int iteration = 0; iteration < kCircleIterations; ++iteration) {
        const SeriesPoint p = seriesPointOnCircle(coefficients, cosTheta, sinTheta);
        if (p.slope == 0.0)
            break;
        ((p.slope > 0.0) == leftPositive ? lo : hi) = offset;
        double step = p.curvature != 0.0 ? -p.slope / p.curvature : kPi;
        if (!(offset + step > lo && offset + step < hi))
            step = 0.5 * (lo + hi) - offset; // Newton left the bracket: bisect
        offset += step;
        rotation(step, c, sn);
        const double nextCos = cosTheta * c - sinTheta * sn;
        sinTheta = sinTheta * c + cosTheta * sn;
        cosTheta = nextCos;
        // Quadratic convergence: the point just taken is accurate to rounding.
        if (std::abs(step) <= kSettledStep || hi - lo <= 4.0 * kEps)
            break;
    }
    const double norm = std::sqrt(cosTheta * cosTheta + sinTheta * sinTheta);
    return {offset, Complex(cosTheta / norm, sinTheta / norm)};
}

int ArcMaximiser::circleRoots(const Eigen::Ref<const Eigen::VectorXd> &coefficients)
{
    const int n = 2 * m_harmonics;
    const int scan = static_cast<int>(m_scanSlopes.size());
    scanSlopes(coefficients, false);
    auto changesSign = [&](int s) { return (m_scanSlopes[s] > 0.0) != (m_scanSlopes[(s + 1) % scan] > 0.0); };
    int changes = 0;
    for (int s = 0; s < scan; ++s)
        changes += changesSign(s) ? 1 : 0;
    if (changes == 0 || changes > n)
        return 0; // nothing to win, or rounding noise: the iteration takes the whole polynomial

    int degree = n;
    int count = 0;
    for (int s = 0; s < scan; ++s) {
        if (!changesSign(s))
            continue;
        const BracketRoot root = bracketedRoot(coefficients, s);
        const Complex u = root.unit;
        m_unitRoots[count] = u;
        m_angles[count++] = wrapAngle(2.0 * kPi * s / scan + root.offset); // no atan2 needed
        // Deflation by (z - u) from the top, q_{k-1} = p_k + u q_k: m_polynomial[0..degree-1]
        // becomes the quotient (the remainder p_0 + u q_0 vanishes to rounding).
        Complex carry = m_polynomial[degree];
        for (int k = degree - 1; k >= 0; --k) {
            const Complex next = m_polynomial[k] + multiply(u, carry);
            m_polynomial[k] = carry;
            carry = next;
        }
        --degree;
    }
    return count;
}

ArcMaximiser::DerivativeBounds ArcMaximiser::derivativeBounds(const Eigen::Ref<const Eigen::VectorXd> &coefficients)
{
    DerivativeBounds bounds;
    for (int m = 1; 2 * m < coefficients.size(); ++m) {
        const double a = coefficients[2 * m - 1];
        const double b = coefficients[2 * m];
        const double amplitude = std::sqrt(a * a + b * b);
        bounds.secondDerivative += m * m * amplitude;
        bounds.thirdDerivative += m * m * m * amplitude;
    }
    return bounds;
}

bool ArcMaximiser::certifiedArcCandidates(const Eigen::Ref<const Eigen::VectorXd> &coefficients,
                                          std::span<const HeadingInterval> arcs, const DerivativeBounds &bounds)
{
    // Every scan interval that meets an arc must hold no stationary point (|J'| at its ends sums
    // to more than its width times the bound on |J''|) or exactly one (J' changes sign and |J''|
    // stays away from zero: |J''| at an end exceeds the width times the bound on |J'''|). Then the
    // stationary points inside the arcs are the bracketed roots, found directly; anything less
    // certain goes to the polynomial's roots.
    const int scan = static_cast<int>(m_scanSlopes.size());
    const double width = 2.0 * kPi / scan;
    const double noRootBelow = kRootFreeMargin * width * bounds.secondDerivative;
    const double oneRootAbove = kRootFreeMargin * width * bounds.thirdDerivative;
    scanSlopes(coefficients, true);
    m_arcCandidates.clear();
    for (const HeadingInterval &arc : arcs) {
        if (!(arc.hiRad - arc.loRad < kPi))
            return false; // a wide (or broken) arc: the roots serve it better
        const long first = static_cast<long>(std::floor(arc.loRad / width));
        const long last = static_cast<long>(std::ceil(arc.hiRad / width));
        for (long k = first; k < last; ++k) {
            const int s = static_cast<int>(((k % scan) + scan) % scan);
            const int next = (s + 1) % scan;
            const double left = m_scanSlopes[s];
            const double right = m_scanSlopes[next];
            if (left == 0.0 || right == 0.0)
                return false;
            if ((left > 0.0) == (right > 0.0)) {
                if (!(std::abs(left) + std::abs(right) > noRootBelow))
                    return false;
                continue;
            }
            if (!(std::max(std::abs(m_scanCurvatures[s]), std::abs(m_scanCurvatures[next])) > oneRootAbove))
                return false;
            const BracketRoot root = bracketedRoot(coefficients, s);
            const double theta = k * width + root.offset;
            if (theta >= arc.loRad && theta <= arc.hiRad)
                m_arcCandidates.push_back({theta, seriesPointOnCircle(coefficients, root.unit.real(), root.unit.imag()).value});
        }
    }
    return true;
}

std::span<const double> ArcMaximiser::stationaryHeadings(const Eigen::Ref<const Eigen::VectorXd> &coefficients)
{
    const int K = m_harmonics;
    if (K == 0)
        return {};
    // J'(theta) = sum_m m (b_m cos m theta - a_m sin m theta). With cos = (z^m + z^-m)/2 and
    // sin = (z^m - z^-m)/(2i): -a_m sin m theta = (i a_m / 2)(z^m - z^-m), so z^m carries
    // m (b_m + i a_m)/2 and z^-m carries m (b_m - i a_m)/2; times z^K, a polynomial of degree 2K.
    double scale = 0.0;
    m_polynomial[K] = 0.0;
    for (int m = 1; m <= K; ++m) {
        const double a = coefficients[2 * m - 1];
        const double b = coefficients[2 * m];
        m_polynomial[K + m] = 0.5 * m * Complex(b, a);
        m_polynomial[K - m] = 0.5 * m * Complex(b, -a);
        scale = std::max(scale, 0.5 * m * std::sqrt(a * a + b * b));
    }
    if (!(scale > 0.0) || !std::isfinite(scale))
        return {}; // a constant (or broken) series: only the arc ends are candidates
    for (Complex &p : m_polynomial)
        p /= scale;
    // The polynomial is self-inversive (p_{K-m} = conj(p_{K+m})): dropping negligible top
    // coefficients drops as many bottom ones, whose roots sit at z = 0 and are no headings.
    int hi = 2 * K;
    constexpr double negligible = kNegligibleCoefficient * kNegligibleCoefficient;
    while (hi > 0 && std::norm(m_polynomial[hi]) <= negligible)
        --hi;
    int lo = 0;
    while (lo < hi && std::norm(m_polynomial[lo]) <= negligible)
        ++lo;
    int degree = hi - lo;
    if (degree < 1)
        return {};
    if (lo > 0)
        std::copy(m_polynomial.begin() + lo, m_polynomial.begin() + hi + 1, m_polynomial.begin());
    int count = 0;
    if (m_rootFinder == RootFinder::Aberth && degree == 2 * K) {
        count = circleRoots(coefficients);
        degree -= count;
        if (degree == 0)
            return {m_angles.data(), static_cast<std::size_t>(count)};
    }
    findRoots(degree);
    for (int k = 0; k < degree; ++k) {
        const Complex z = m_roots[k];
        const double modulus = std::sqrt(std::norm(z));
        if (std::isfinite(modulus) && modulus > 0.0) {
            m_unitRoots[count] = z / modulus; // projection onto the unit circle
            m_angles[count++] = std::atan2(z.imag(), z.real());
        }
    }
    return {m_angles.data(), static_cast<std::size_t>(count)};
}

void ArcMaximiser::findRoots(int degree)
{
    if (degree == 1) {
        m_roots[0] = -divide(m_polynomial[0], m_polynomial[1]);
        return;
    }
    if (degree == 2 && m_rootFinder == RootFinder::Aberth) {
        // The quadratic formula without cancellation: q = -(b + sign b sqrt(b^2 - 4ac)) / 2,
        // roots q / a and c / q (sign taken along b so that the sum does not cancel).
        const Complex a = m_polynomial[2], b = m_polynomial[1], c = m_polynomial[0];
        Complex root = std::sqrt(multiply(b, b) - 4.0 * multiply(a, c));
        if (b.real() * root.real() + b.imag() * root.imag() < 0.0)
            root = -root;
        const Complex q = -0.5 * (b + root);
        if (q != Complex(0.0)) {
            m_roots[0] = divide(q, a);
            m_roots[1] = divide(c, q);
            return;
        }
    }
    if (m_rootFinder == RootFinder::Companion || !aberth(m_polynomial.data(), degree))
        companionRoots(m_polynomial.data(), degree);
}

bool ArcMaximiser::aberth(const Complex *p, int n)
{
    // Moduli once (std::abs of a complex is a hypot, the slow part of a naive loop).
    for (int j = 0; j <= n; ++j)
        m_moduli[j] = std::sqrt(std::norm(p[j]));
    // Starting points on a circle of 0.9 times the roots' geometric mean radius (|p_0| / |p_n|)^(1/n),
    // which is 1 for a self-inversive polynomial, rotated off the symmetric positions. Not on the
    // unit circle itself: the polynomial's mirror symmetry about it (roots come as z, 1/conj(z))
    // then slows the iteration down (measured: 8.8 iterations on average, some 30+, against 5.3).
    const double meanRadius = m_moduli[0] == m_moduli[n] ? 1.0 : std::pow(m_moduli[0] / m_moduli[n], 1.0 / n);
    const double radius = 0.9 * meanRadius;
    const bool full = n == 2 * m_harmonics; // the usual degree: directions precomputed
    for (int k = 0; k < n; ++k) {
        m_roots[k] = radius * (full ? m_startDirections[k] : std::polar(1.0, 2.0 * kPi * k / n + kStartPhase));
        m_converged[k] = 0;
    }
    const double tolerance = 4.0 * n * kEps;
    for (int iteration = 0; iteration < kAberthIterations; ++iteration) {
        bool all = true;
        for (int k = 0; k < n; ++k) {
            if (m_converged[k])
                continue;
            const Complex z = m_roots[k];
            const double r = std::sqrt(std::norm(z));
            Complex f = p[n];
            Complex df = 0.0;
            double bound = m_moduli[n];
            for (int j = n - 1; j >= 0; --j) {
                df = multiply(df, z) + f;
                f = multiply(f, z) + p[j];
                bound = bound * r + m_moduli[j];
            }
            // Backward-stable stop: |p(z)| at the level of the rounding error of Horner's rule.
            const double limit = tolerance * bound;
            if (std::norm(f) <= limit * limit) {
                m_converged[k] = 1;
                continue;
            }
            all = false;
            Complex sum = 0.0;
            bool coincident = false;
            for (int j = 0; j < n; ++j) {
                if (j == k)
                    continue;
                const Complex d = z - m_roots[j];
                if (d == Complex(0.0)) {
                    coincident = true;
                    break;
                }
                sum += divide(1.0, d);
            }
            if (coincident || df == Complex(0.0)) {
                m_roots[k] = z * std::polar(1.0 + 1e-3, 0.1); // nudge off a degenerate point
                continue;
            }
            const Complex ratio = divide(f, df);
            const Complex w = divide(ratio, 1.0 - multiply(ratio, sum)); // Aberth-Ehrlich correction
            const Complex next = z - w;
            if (!std::isfinite(next.real()) || !std::isfinite(next.imag()))
                return false;
            m_roots[k] = next;
            // The iteration converges cubically to a simple root: once a correction is below
            // kSettledStep of |z|, the root just taken is accurate to rounding, and one more
            // Horner pass to confirm it would only cost. (A multiple root converges linearly and
            // stops within about kSettledStep; maximise() polishes the candidates on the fit.)
            if (std::norm(w) <= kSettledStep * kSettledStep * std::norm(next))
                m_converged[k] = 1;
        }
        if (all)
            return true;
    }
    for (int k = 0; k < n; ++k)
        if (!m_converged[k])
            return false;
    return true;
}

void ArcMaximiser::companionRoots(const Complex *p, int n)
{
    m_companion.setZero(n, n);
    for (int i = 0; i + 1 < n; ++i)
        m_companion(i + 1, i) = 1.0;
    for (int i = 0; i < n; ++i)
        m_companion(i, n - 1) = -divide(p[i], p[n]);
    m_eigenSolver.compute(m_companion, false);
    for (int k = 0; k < n; ++k)
        m_roots[k] = m_eigenSolver.info() == Eigen::Success ? m_eigenSolver.eigenvalues()[k]
                                                            : Complex(std::numeric_limits<double>::quiet_NaN());
}

ArcMaximum ArcMaximiser::maximise(const Eigen::Ref<const Eigen::VectorXd> &coefficients,
                                  std::span<const HeadingInterval> arcs)
{
    ArcMaximum best;
    auto consider = [&](double theta, double value) {
        if (value > best.value || !best.found) {
            best = {true, theta, value};
        }
    };
    // |J''| <= sum_m m^2 |(a_m, b_m)| (derivativeBounds). An arc holds no stationary point when
    // |J'| at its ends sums to more than its width times that bound (a zero x inside would give
    // |J'(lo)| <= (x - lo) bound and |J'(hi)| <= (hi - x) bound): its ends are then its only
    // candidates, and when that holds for every arc the roots need not be found at all.
    const DerivativeBounds bounds = derivativeBounds(coefficients);
    bool stationaryFree = true;
    for (const HeadingInterval &arc : arcs) {
        const SeriesPoint lo = seriesPoint(coefficients, arc.loRad);
        const SeriesPoint hi = seriesPoint(coefficients, arc.hiRad);
        consider(arc.loRad, lo.value);
        consider(arc.hiRad, hi.value);
        const bool oneSign = (lo.slope > 0.0 && hi.slope > 0.0) || (lo.slope < 0.0 && hi.slope < 0.0);
        stationaryFree = stationaryFree && oneSign
            && std::abs(lo.slope) + std::abs(hi.slope) > kRootFreeMargin * (arc.hiRad - arc.loRad) * bounds.secondDerivative;
    }
    if (stationaryFree)
        return best.found && !std::isfinite(best.value) ? ArcMaximum{true, best.headingRad, kNegInf} : best;
    if (m_rootFinder == RootFinder::Aberth && m_harmonics > 0 && certifiedArcCandidates(coefficients, arcs, bounds)) {
        for (const ArcCandidate &candidate : m_arcCandidates)
            consider(candidate.headingRad, candidate.value);
        return best.found && !std::isfinite(best.value) ? ArcMaximum{true, best.headingRad, kNegInf} : best;
    }
    const std::span<const double> stationary = stationaryHeadings(coefficients);
    for (std::size_t r = 0; r < stationary.size(); ++r) {
        // The fit at the root, from its point on the unit circle (no trigonometric call).
        const SeriesPoint atRoot = seriesPointOnCircle(coefficients, m_unitRoots[r].real(), m_unitRoots[r].imag());
        for (const HeadingInterval &arc : arcs) {
            // The root's angle in the arc's unwrapped frame (every turn of it, for a wide arc).
            for (double theta = arc.loRad + positiveTurn(stationary[r] - arc.loRad); theta <= arc.hiRad;
                 theta += 2.0 * kPi) {
                // Newton steps on J' polish an ill-conditioned root (a clean one is accurate to
                // rounding already); kept only if they stay in the arc and raise the fit.
                SeriesPoint p = atRoot;
                double polished = theta;
                for (int step = 0; step < 2 && p.curvature < 0.0 && std::abs(p.slope) > 1e-10 * -p.curvature; ++step) {
                    const double next = polished - p.slope / p.curvature;
                    if (!(next >= arc.loRad && next <= arc.hiRad))
                        break;
                    const SeriesPoint q = seriesPoint(coefficients, next);
                    if (!(q.value >= p.value))
                        break;
                    polished = next;
                    p = q;
                }
                consider(polished, p.value);
            }
        }
    }
    if (best.found && !std::isfinite(best.value))
        best.value = kNegInf;
    return best;
}

void ArcMaximiser::fillHarmonicTable(double thetaRad)
{
    const double c1 = std::cos(thetaRad);
    const double s1 = std::sin(thetaRad);
    double cm = 1.0;
    double sm = 0.0;
    for (int m = 1; m <= m_harmonics; ++m) {
        const double next = cm * c1 - sm * s1;
        sm = sm * c1 + cm * s1;
        cm = next;
        m_harmonicTable[2 * m - 2] = cm;
        m_harmonicTable[2 * m - 1] = sm;
    }
}

SeriesPoint ArcMaximiser::logSumPoint(const Eigen::Ref<const Eigen::MatrixXd> &coefficients,
                                      std::span<const double> weights, double thetaRad)
{
    fillHarmonicTable(thetaRad);
    const int harmonics = std::min<int>(m_harmonics, static_cast<int>((coefficients.rows() - 1) / 2));
    SeriesPoint total;
    for (Eigen::Index t = 0; t < coefficients.cols(); ++t) {
        const double w = weights[t];
        if (w == 0.0)
            continue;
        double f = coefficients(0, t);
        double df = 0.0;
        double d2f = 0.0;
        for (int m = 1; m <= harmonics; ++m) {
            const double a = coefficients(2 * m - 1, t);
            const double b = coefficients(2 * m, t);
            const double cm = m_harmonicTable[2 * m - 2];
            const double sm = m_harmonicTable[2 * m - 1];
            const double harmonic = a * cm + b * sm;
            f += harmonic;
            df += m * (b * cm - a * sm);
            d2f -= m * m * harmonic;
        }
        if (!(f > 0.0) || !std::isfinite(f))
            return {kNegInf, 0.0, 0.0};
        const double g = df / f; // d ln f
        total.value += w * std::log(f);
        total.slope += w * g;
        total.curvature += w * (d2f / f - g * g);
    }
    if (!std::isfinite(total.value))
        return {kNegInf, 0.0, 0.0};
    return total;
}

ArcMaximum ArcMaximiser::refineLogSum(const Eigen::Ref<const Eigen::MatrixXd> &coefficients,
                                      std::span<const double> weights, double loRad, double hiRad, double startRad,
                                      double startValue)
{
    double x = startRad;
    SeriesPoint p = logSumPoint(coefficients, weights, x);
    if (!(p.value >= startValue))
        return {true, startRad, startValue};
    for (int iteration = 0; iteration < 50; ++iteration) {
        double step = 0.0;
        if (p.curvature < 0.0)
            step = -p.slope / p.curvature; // Newton
        else if (p.slope != 0.0)
            step = p.slope > 0.0 ? hiRad - x : loRad - x; // not concave here: head uphill, backtrack
        const double target = std::clamp(x + step, loRad, hiRad);
        step = target - x;
        if (!(std::abs(step) > 1e-15 * (1.0 + std::abs(x))))
            break;
        bool improved = false;
        for (int halving = 0; halving < 40; ++halving) {
            const double xn = x + step;
            const SeriesPoint q = logSumPoint(coefficients, weights, xn);
            if (q.value >= p.value) {
                x = xn;
                p = q;
                improved = true;
                break;
            }
            step *= 0.5;
        }
        if (!improved || std::abs(step) <= 1e-12)
            break;
    }
    return {true, x, p.value};
}

ArcMaximum ArcMaximiser::maximiseLogSum(const Eigen::Ref<const Eigen::MatrixXd> &coefficients,
                                        std::span<const double> weights, std::span<const HeadingInterval> arcs)
{
    ArcMaximum best;
    const int n = kScanIntervals;
    for (const HeadingInterval &arc : arcs) {
        const double width = arc.hiRad - arc.loRad;
        auto at = [&](int s) { return s == n ? arc.hiRad : arc.loRad + width * s / n; };
        for (int s = 0; s <= n; ++s)
            m_scan[s] = logSumPoint(coefficients, weights, at(s)).value;
        for (int s = 0; s <= n; ++s) {
            const double v = m_scan[s];
            if (v == kNegInf)
                continue;
            const bool peak = (s == 0 || v >= m_scan[s - 1]) && (s == n || v >= m_scan[s + 1]);
            if (!peak)
                continue;
            // The scan's local maximum brackets a maximum of the objective in [s-1, s+1].
            const ArcMaximum local = refineLogSum(coefficients, weights, at(std::max(s - 1, 0)), at(std::min(s + 1, n)),
                                                  at(s), v);
            if (!best.found || local.value > best.value)
                best = local;
        }
    }
    return best;
}

} // namespace msts
