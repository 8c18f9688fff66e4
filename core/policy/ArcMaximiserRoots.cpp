// ArcMaximiser's stationary headings: the roots of the polynomial of J' (the circle roots the
// scan brackets, then Aberth-Ehrlich or the companion matrix for the rest).
#include "policy/ArcMaximiser.h"

#include <algorithm>
#include <cmath>

namespace msts {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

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

} // namespace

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
    m_eigenSolver->compute(m_companion, false);
    for (int k = 0; k < n; ++k)
        m_roots[k] = m_eigenSolver->info() == Eigen::Success ? m_eigenSolver->eigenvalues()[k]
                                                            : Complex(std::numeric_limits<double>::quiet_NaN());
}

} // namespace msts
