#pragma once
// Small helpers shared by the tests: the paper scenario built in code (MODEL.md sec. 10, so that
// model tests do not depend on the scenario loader), a policy's context from a scenario, and
// chi-square quantiles for NEES bands.
#include "model/Scenario.h"
#include "policy/PolicyContext.h"

#include <cmath>
#include <vector>

namespace msts::test {

inline Scenario paperScenario()
{
    Scenario s;
    s.name = "paper-2010";
    Transmitter base;
    base.name = "Base";
    s.transmitters = {base};
    Receiver uav1;
    uav1.name = "UAV 1";
    uav1.positionM = {10000.0, 20000.0};
    Receiver uav2;
    uav2.name = "UAV 2";
    uav2.positionM = {10000.0, 10000.0};
    s.receivers = {uav1, uav2};
    Target target;
    target.name = "Target";
    target.positionM = {0.0, 50000.0};
    s.targets = {target};
    s.policy.name = "mia";
    return s;
}

// The policy's view of step k of a scenario, through the core's makePolicyContext as the
// simulation builds it: the receivers where the file puts them (at k-1 for the first step, k = 1),
// the transmitters at k, target t predicted at x[t] with covariance P[t].
inline PolicyContext policyContext(const Scenario &scenario, const std::vector<Vec4> &x, const std::vector<Mat4> &P,
                                   int k = 1)
{
    std::vector<TargetPrediction> predictions;
    for (std::size_t t = 0; t < x.size(); ++t)
        predictions.push_back({x[t], P[t]});
    return makePolicyContext(scenario, k, initialReceivers(scenario), predictions, channelRadars(scenario));
}

// The same with every target predicted at its initial state with one covariance.
inline PolicyContext policyContext(const Scenario &scenario, const Mat4 &covariance, int k = 1)
{
    std::vector<Vec4> x;
    for (const Target &t : scenario.targets)
        x.push_back(t.initialState());
    return policyContext(scenario, x, std::vector<Mat4>(x.size(), covariance), k);
}

// Wilson-Hilferty approximation of the chi-square quantile with k degrees of freedom at the
// standard normal quantile z (accurate to well under 1% for k >= 50).
inline double chiSquareQuantile(double k, double z)
{
    const double a = 2.0 / (9.0 * k);
    const double c = 1.0 - a + z * std::sqrt(a);
    return k * c * c * c;
}

inline constexpr double kNormalQuantile975 = 1.959963984540054;

} // namespace msts::test
