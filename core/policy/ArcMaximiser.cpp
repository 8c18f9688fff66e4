#include "policy/ArcMaximiser.h"

#include <algorithm>
#include <cmath>

namespace msts {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
// Safety factor on the stationary-point exclusion of maximise() against rounding in J'.
constexpr double kRootFreeMargin = 1.0 + 1e-9;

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

ArcMaximiser::ArcMaximiser(int harmonics, RootFinder rootFinder)
    : m_harmonics(std::max(harmonics, 0)), m_rootFinder(rootFinder), m_polynomial(2 * m_harmonics + 1),
      m_roots(2 * m_harmonics), m_moduli(2 * m_harmonics + 1), m_converged(2 * m_harmonics),
      m_angles(2 * m_harmonics), m_harmonicTable(2 * m_harmonics), m_scan(kScanIntervals + 1),
      m_companion(2 * m_harmonics, 2 * m_harmonics), m_eigenSolver(std::make_unique<Eigen::ComplexEigenSolver<Eigen::MatrixXcd>>(2 * m_harmonics))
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
    // The scan's value came from logSumValue: the two may differ in the last bits.
    if (!(p.value > kNegInf))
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

double ArcMaximiser::logSumValue(const Eigen::Ref<const Eigen::MatrixXd> &coefficients, std::span<const double> weights,
                                 double cosTheta, double sinTheta)
{
    m_fitValues.resize(static_cast<std::size_t>(coefficients.cols()));
    const int harmonics = std::min<int>(m_harmonics, static_cast<int>((coefficients.rows() - 1) / 2));
    // With equal weights (the usual case) one logarithm of the product serves, unless the
    // product leaves the normal range.
    double total = 0.0;
    double product = 1.0;
    double commonWeight = 0.0;
    bool common = true;
    for (Eigen::Index t = 0; t < coefficients.cols(); ++t) {
        const double w = weights[t];
        if (w == 0.0)
            continue;
        double f = coefficients(0, t);
        double cm = 1.0;
        double sm = 0.0;
        for (int m = 1; m <= harmonics; ++m) {
            const double next = cm * cosTheta - sm * sinTheta;
            sm = sm * cosTheta + cm * sinTheta;
            cm = next;
            f += coefficients(2 * m - 1, t) * cm + coefficients(2 * m, t) * sm;
        }
        if (!(f > 0.0) || !std::isfinite(f))
            return kNegInf;
        m_fitValues[t] = f;
        common = common && (commonWeight == 0.0 || w == commonWeight);
        commonWeight = w;
        product *= f;
    }
    if (common && commonWeight != 0.0 && std::isnormal(product))
        return commonWeight * std::log(product);
    for (Eigen::Index t = 0; t < coefficients.cols(); ++t)
        if (weights[t] != 0.0)
            total += weights[t] * std::log(m_fitValues[t]);
    return std::isfinite(total) ? total : kNegInf;
}

int ArcMaximiser::scanIntervals(double widthRad)
{
    return std::clamp(static_cast<int>(std::ceil(widthRad / kScanSpacingRad)), kMinScanIntervals, kScanIntervals);
}

ArcMaximum ArcMaximiser::maximiseLogSum(const Eigen::Ref<const Eigen::MatrixXd> &coefficients,
                                        std::span<const double> weights, std::span<const HeadingInterval> arcs)
{
    ArcMaximum best;
    for (const HeadingInterval &arc : arcs) {
        const double width = arc.hiRad - arc.loRad;
        const int n = scanIntervals(width);
        auto at = [&](int s) { return s == n ? arc.hiRad : arc.loRad + width * s / n; };
        // The scan headings by rotation from the arc's start: one sine and cosine per arc, not per
        // point (the rounding of n rotations, ~n eps, only moves where the scan looks).
        const double stepCos = std::cos(width / n);
        const double stepSin = std::sin(width / n);
        double c = std::cos(arc.loRad);
        double sn = std::sin(arc.loRad);
        for (int s = 0; s <= n; ++s) {
            if (s == n) {
                c = std::cos(arc.hiRad);
                sn = std::sin(arc.hiRad);
            }
            m_scan[s] = logSumValue(coefficients, weights, c, sn);
            const double next = c * stepCos - sn * stepSin;
            sn = sn * stepCos + c * stepSin;
            c = next;
        }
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
