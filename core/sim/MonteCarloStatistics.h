#pragma once
// The statistics of a Monte Carlo study (FORMATS.md "Monte Carlo output"): Student-t and
// chi-square quantiles (exact, through the regularized incomplete beta and gamma functions),
// percentiles with linear interpolation, the 95% interval of a mean, and the reduction order of
// FORMATS.md ("Reduction order": blocks of 64 consecutive runs, summed in run order within a
// block, then block by block).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace msts {

// Runs per reduction block (FORMATS.md "Reduction order").
inline constexpr int kMonteCarloBlockRuns = 64;

// The regularized incomplete beta function I_x(a, b), a, b > 0, x in [0, 1] (continued
// fraction, Numerical Recipes 6.4). NaN outside the domain.
double regularizedIncompleteBeta(double a, double b, double x);
// The regularized lower incomplete gamma function P(a, x), a > 0, x >= 0 (series below a + 1,
// continued fraction above, with the prefactor x^a e^-x / Gamma(a) formed without cancellation
// for large a). NaN outside the domain.
double regularizedGammaP(double a, double x);

// Student-t distribution with dof > 0 degrees of freedom.
double studentTCdf(double t, double dof);
// Its quantile, p in (0, 1): bisection on studentTCdf to the last bit that changes the result.
double studentTQuantile(double p, double dof);

// Chi-square distribution with dof > 0 degrees of freedom.
double chiSquareCdf(double x, double dof);
// Its quantile, p in (0, 1), by bisection on chiSquareCdf (exact also for millions of dof).
double chiSquareQuantile(double p, double dof);

// Sum in FORMATS.md's reduction order: values[0..n) is a sequence of runs starting at run 0;
// each block of kMonteCarloBlockRuns is summed in run order, then the block sums in block order.
double blockOrderedSum(const double *values, std::size_t n);
inline double blockOrderedSum(const std::vector<double> &values) { return blockOrderedSum(values.data(), values.size()); }

// The p-quantile (p in [0, 1]) with linear interpolation between order statistics: at
// h = (n - 1) p, x_(floor h) + (h - floor h) (x_(floor h + 1) - x_(floor h)) on the sorted values
// (0-based; R's type 7, numpy's default). NaN for no values.
double percentileSorted(const std::vector<double> &sorted, double p);
// The same for unsorted values (sorted in a copy).
double percentile(std::vector<double> values, double p);

// The two-sided 95% interval of a mean: mean +- t(0.975, n - 1) s / sqrt(n), with the sample
// standard deviation s (n - 1 in the denominator), both in the reduction order.
struct MeanInterval {
    double mean = 0.0;
    double standardDeviation = 0.0;
    double low = 0.0;
    double high = 0.0;
    bool hasInterval = false; // false for fewer than two values (then low = high = mean)
};
MeanInterval meanInterval95(const std::vector<double> &values);

// The interval of an RMSE from the per-run mean squared errors: the square roots of the mean's
// interval, the lower end clamped at 0 (FORMATS.md summary.csv pos_rmse_ci_*).
struct RmseInterval {
    double rmse = 0.0; // sqrt of the mean of the per-run mean squared errors
    double low = 0.0;
    double high = 0.0;
    bool hasInterval = false;
};
RmseInterval rmseInterval95(const std::vector<double> &perRunMeanSquares);

// The two-sided 95% chi-square band of a mean of `count` NEES values with `dof` degrees of
// freedom each: [chi2(0.025, dof count), chi2(0.975, dof count)] / count.
struct NeesBand {
    double low = 0.0;
    double high = 0.0;
};
NeesBand neesBand95(std::int64_t count, int dof = 4);

} // namespace msts
