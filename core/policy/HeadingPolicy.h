#pragma once
// The heading policy interface (MODEL.md sec. 7): at step k, from the predictions and the
// receivers at k-1, choose theta_k for every receiver. A new policy is one class implementing
// this and one line in PolicyRegistry.cpp.
#include "policy/PolicyContext.h"

#include <limits>
#include <string>
#include <vector>

namespace msts {

// What decisions.csv reports as cost_kind.
enum class CostKind { None, Trace, LogDet, LogDetPrior };
const char *costKindName(CostKind kind); // "", "trace", "logdet", "logdet_prior"

struct HeadingDecision {
    std::vector<double> headingsRad; // one per receiver, in scenario order (fixed ones: unchanged)
    CostKind costKind = CostKind::None;
    double cost = std::numeric_limits<double>::quiet_NaN(); // at the applied headings; NaN for None
    int priorFallbacks = 0; // targets for which MII used ln det(P^-1 + Phi) (MODEL.md 7.2)
    // A receding-horizon policy's plan: per look-ahead step k + h, every receiver's position (the
    // app draws it ahead of the receivers); empty for a greedy policy.
    std::vector<std::vector<Vec2>> plannedPositionsM;
};

class HeadingPolicy {
public:
    virtual ~HeadingPolicy() = default;
    virtual HeadingDecision decide(const PolicyContext &context) = 0;
    // False for the fixed-sensor policy: then no receiver moves at all (MODEL.md 7.5).
    virtual bool movesReceivers() const { return true; }
};

} // namespace msts
