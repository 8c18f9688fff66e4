#pragma once
// What the app's tests share: the responsiveness bound and a shortened paper scenario.
#include "TestSupport.h"

#include <QtGlobal>

#include <string>

namespace msts::test {

// The functional bound on responsiveness; ThreadSanitizer (the MSTS_TSAN build) runs 5-15x slower.
#if defined(__SANITIZE_THREAD__)
constexpr qint64 kResponseMs = 1000;
#else
constexpr qint64 kResponseMs = 100;
#endif

// The paper scenario with the given duration, policy and time step.
inline Scenario shortPaperScenario(double durationS, const std::string &policy = "mia", double stepS = 1.0)
{
    Scenario s = paperScenario();
    s.time.durationS = durationS;
    s.time.stepS = stepS;
    s.policy.name = policy;
    return s;
}

} // namespace msts::test
