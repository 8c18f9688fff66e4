#include "sim/MonteCarloStatistics.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msts {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
constexpr double kTiny = 1e-300; // Lentz's guard against a zero denominator
constexpr double kLnSqrt2Pi = 0.91893853320467274178;

// Continued fraction of I_x(a, b) (Numerical Recipes 6.4, modified Lentz); converges quickly for
// x < (a + 1) / (a + b + 2), in O(sqrt(max(a, b))) terms.
double betaContinuedFraction(double a, double b, double x)
{
    const double qab = a + b;
    const double qap = a + 1.0;
    const double qam = a - 1.0;
    double c = 1.0;
    double d = 1.0 - qab * x / qap;
    if (std::abs(d) < kTiny)
        d = kTiny;
    d = 1.0 / d;
    double h = d;
    const int maxTerms = 1000 + static_cast<int>(std::min(1e7, 100.0 * std::sqrt(std::max(a, b))));
    for (int m = 1; m <= maxTerms; ++m) {
        const double m2 = 2.0 * m;
        double aa = m * (b - m) * x / ((qam + m2) * (a + m2));
        d = 1.0 + aa * d;
        if (std::abs(d) < kTiny)
            d = kTiny;
        c = 1.0 + aa / c;
        if (std::abs(c) < kTiny)
            c = kTiny;
        d = 1.0 / d;
        h *= d * c;
        aa = -(a + m) * (qab + m) * x / ((a + m2) * (qap + m2));
        d = 1.0 + aa * d;
        if (std::abs(d) < kTiny)
            d = kTiny;
        c = 1.0 + aa / c;
        if (std::abs(c) < kTiny)
            c = kTiny;
        d = 1.0 / d;
        const double del = d * c;
        h *= del;
        if (std::abs(del - 1.0) <= kEpsilon)
            break;
    }
    return h;
}

// I_x(a, b) with y = 1 - x given separately (it is often known without cancellation).
double incompleteBeta(double a, double b, double x, double y)
{
    if (!(a > 0.0) || !(b > 0.0) || !(x >= 0.0) || !(y >= 0.0) || x > 1.0 || y > 1.0)
        return kNaN;
    if (x == 0.0)
        return 0.0;
    if (y == 0.0)
        return 1.0;
    // ln of x^a y^b / B(a, b)
    const double lnFront = std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log(y);
    const double front = std::exp(lnFront);
    if (x < (a + 1.0) / (a + b + 2.0))
        return front * betaContinuedFraction(a, b, x) / a;
    return 1.0 - front * betaContinuedFraction(b, a, y) / b;
}

// ln(x^a e^-x / Gamma(a)). For large a through Stirling's series, as
// 0.5 ln a - ln sqrt(2 pi) - S(a) + a (log1p(d) - d) with x = a (1 + d), which keeps the
// cancellation of a ln x against x and ln Gamma(a) out of the result.
double lnGammaPrefactor(double a, double x)
{
    if (a < 100.0)
        return a * std::log(x) - x - std::lgamma(a);
    const double d = (x - a) / a;
    const double a2 = a * a;
    // Stirling's series of ln Gamma(a) - ((a - 1/2) ln a - a + ln sqrt(2 pi)); the next term is
    // below 1e-21 for a >= 100.
    const double s = (1.0 / 12.0 - (1.0 / 360.0 - (1.0 / 1260.0 - 1.0 / (1680.0 * a2)) / a2) / a2) / a;
    return 0.5 * std::log(a) - kLnSqrt2Pi - s + a * (std::log1p(d) - d);
}

} // namespace

double regularizedIncompleteBeta(double a, double b, double x)
{
    return incompleteBeta(a, b, x, 1.0 - x);
}

double regularizedGammaP(double a, double x)
{
    if (!(a > 0.0) || !(x >= 0.0))
        return kNaN;
    if (x == 0.0)
        return 0.0;
    if (std::isinf(x))
        return 1.0;
    const double front = std::exp(lnGammaPrefactor(a, x));
    const long maxTerms = 1000 + static_cast<long>(std::min(1e8, 100.0 * std::sqrt(a)));
    if (x < a + 1.0) {
        // P = front * sum_n x^n / (a (a + 1) ... (a + n))   (Numerical Recipes 6.2.5)
        double ap = a;
        double term = 1.0 / a;
        double sum = term;
        for (long n = 1; n <= maxTerms; ++n) {
            ap += 1.0;
            term *= x / ap;
            sum += term;
            if (std::abs(term) < std::abs(sum) * kEpsilon)
                break;
        }
        return std::min(1.0, front * sum);
    }
    // Q = front * continued fraction   (Numerical Recipes 6.2.7, modified Lentz)
    double b = x + 1.0 - a;
    double c = 1.0 / kTiny;
    double d = 1.0 / b;
    double h = d;
    for (long i = 1; i <= maxTerms; ++i) {
        const double an = -static_cast<double>(i) * (static_cast<double>(i) - a);
        b += 2.0;
        d = an * d + b;
        if (std::abs(d) < kTiny)
            d = kTiny;
        c = b + an / c;
        if (std::abs(c) < kTiny)
            c = kTiny;
        d = 1.0 / d;
        const double del = d * c;
        h *= del;
        if (std::abs(del - 1.0) <= kEpsilon)
            break;
    }
    return std::max(0.0, 1.0 - front * h);
}

double studentTCdf(double t, double dof)
{
    if (std::isnan(t) || !(dof > 0.0))
        return kNaN;
    if (std::isinf(t))
        return t > 0.0 ? 1.0 : 0.0;
    // P(|T| > |t|) = I_x(dof/2, 1/2) with x = dof / (dof + t^2)
    const double t2 = t * t;
    const double tail = incompleteBeta(0.5 * dof, 0.5, dof / (dof + t2), t2 / (dof + t2));
    return t > 0.0 ? 1.0 - 0.5 * tail : 0.5 * tail;
}

namespace {

// The x in [lo, hi] where the increasing cdf crosses p, to the last representable bit.
template <typename Cdf>
double bisect(const Cdf &cdf, double p, double lo, double hi)
{
    for (int iteration = 0; iteration < 2000; ++iteration) {
        const double mid = lo + 0.5 * (hi - lo);
        if (mid <= lo || mid >= hi)
            break;
        if (cdf(mid) < p)
            lo = mid;
        else
            hi = mid;
    }
    return lo + 0.5 * (hi - lo);
}

} // namespace

double studentTQuantile(double p, double dof)
{
    if (!(p > 0.0 && p < 1.0) || !(dof > 0.0))
        return kNaN;
    if (p == 0.5)
        return 0.0;
    if (p < 0.5)
        return -studentTQuantile(1.0 - p, dof);
    const auto cdf = [dof](double t) { return studentTCdf(t, dof); };
    double hi = 1.0;
    while (cdf(hi) < p) {
        hi *= 2.0;
        if (std::isinf(hi))
            return hi;
    }
    return bisect(cdf, p, 0.0, hi);
}

double chiSquareCdf(double x, double dof)
{
    if (std::isnan(x) || !(dof > 0.0))
        return kNaN;
    if (x <= 0.0)
        return 0.0;
    return regularizedGammaP(0.5 * dof, 0.5 * x);
}

double chiSquareQuantile(double p, double dof)
{
    if (!(p > 0.0 && p < 1.0) || !(dof > 0.0))
        return kNaN;
    const auto cdf = [dof](double x) { return chiSquareCdf(x, dof); };
    // Bracket around the mean dof (sd sqrt(2 dof)), widened until it holds p.
    double lo = std::max(0.0, dof - 10.0 * std::sqrt(2.0 * dof));
    double hi = dof + 10.0 * std::sqrt(2.0 * dof) + 10.0;
    while (lo > 0.0 && cdf(lo) > p)
        lo = lo > 1.0 ? lo * 0.5 : 0.0;
    while (cdf(hi) < p) {
        hi *= 2.0;
        if (std::isinf(hi))
            return hi;
    }
    return bisect(cdf, p, lo, hi);
}

double blockOrderedSum(const double *values, std::size_t n)
{
    double total = 0.0;
    for (std::size_t begin = 0; begin < n; begin += kMonteCarloBlockRuns) {
        const std::size_t end = std::min(n, begin + static_cast<std::size_t>(kMonteCarloBlockRuns));
        double block = 0.0;
        for (std::size_t r = begin; r < end; ++r)
            block += values[r];
        total += block;
    }
    return total;
}

double percentileSorted(const std::vector<double> &sorted, double p)
{
    if (sorted.empty() || !(p >= 0.0 && p <= 1.0))
        return kNaN;
    const double h = static_cast<double>(sorted.size() - 1) * p;
    const std::size_t below = static_cast<std::size_t>(std::floor(h));
    if (below + 1 >= sorted.size())
        return sorted.back();
    return sorted[below] + (h - static_cast<double>(below)) * (sorted[below + 1] - sorted[below]);
}

double percentile(std::vector<double> values, double p)
{
    // NaN sorts last (a strict weak order, unlike operator< with NaN).
    std::sort(values.begin(), values.end(), [](double a, double b) {
        if (std::isnan(a))
            return false;
        return std::isnan(b) || a < b;
    });
    return percentileSorted(values, p);
}

MeanInterval meanInterval95(const std::vector<double> &values)
{
    MeanInterval interval;
    const std::size_t n = values.size();
    if (n == 0) {
        interval.mean = interval.low = interval.high = kNaN;
        return interval;
    }
    interval.mean = blockOrderedSum(values) / static_cast<double>(n);
    interval.low = interval.high = interval.mean;
    if (n < 2)
        return interval;
    std::vector<double> squaredDeviations(n);
    for (std::size_t r = 0; r < n; ++r) {
        const double deviation = values[r] - interval.mean;
        squaredDeviations[r] = deviation * deviation;
    }
    interval.standardDeviation = std::sqrt(blockOrderedSum(squaredDeviations) / static_cast<double>(n - 1));
    const double halfWidth = studentTQuantile(0.975, static_cast<double>(n - 1)) * interval.standardDeviation
        / std::sqrt(static_cast<double>(n));
    interval.low = interval.mean - halfWidth;
    interval.high = interval.mean + halfWidth;
    interval.hasInterval = true;
    return interval;
}

RmseInterval rmseInterval95(const std::vector<double> &perRunMeanSquares)
{
    const MeanInterval mean = meanInterval95(perRunMeanSquares);
    RmseInterval interval;
    interval.rmse = std::sqrt(mean.mean);
    interval.hasInterval = mean.hasInterval;
    interval.low = std::sqrt(std::max(0.0, mean.low));
    interval.high = std::sqrt(std::max(0.0, mean.high));
    if (std::isnan(mean.low))
        interval.low = mean.low;
    return interval;
}

NeesBand neesBand95(std::int64_t count, int dof)
{
    NeesBand band;
    if (count <= 0 || dof <= 0) {
        band.low = band.high = kNaN;
        return band;
    }
    const double n = static_cast<double>(count);
    const double k = static_cast<double>(dof) * n;
    band.low = chiSquareQuantile(0.025, k) / n;
    band.high = chiSquareQuantile(0.975, k) / n;
    return band;
}

} // namespace msts
