#pragma once
// MII, maximise the information increase (MODEL.md 7.2, paper eq. 21): the headings maximising
// sum_t w_t ln det Phi_t (sec. 8), by the exhaustive grid or by quasi-Newton as the scenario's
// policy.solver resolves. A target whose Phi is rank-deficient this step (fewer than two usable
// channels) is scored by ln det(P^-1 + Phi) instead, and so is every target when no candidate
// gives a positive-definite Phi; the decision reports how many targets used that prior form.
#include "model/Scenario.h"
#include "policy/HeadingPolicy.h"
#include "policy/PolicySetup.h"
#include "policy/RecedingHorizon.h"

#include <optional>

namespace msts {

class MiiPolicy final : public HeadingPolicy {
public:
    explicit MiiPolicy(const PolicySetup &setup);
    HeadingDecision decide(const PolicyContext &context) override;

private:
    SolverKind m_solver = SolverKind::Grid;
    int m_gridPoints = 41;
    std::optional<HorizonPlanner> m_planner; // policy.horizon_steps > 1 (MODEL.md 7.7)
};

} // namespace msts
