#pragma once
// Small helpers shared by the tests: the paper scenario built in code (MODEL.md sec. 10, so that
// model tests do not depend on the scenario loader) and chi-square quantiles for NEES bands.
#include "model/Scenario.h"

#include <cmath>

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
