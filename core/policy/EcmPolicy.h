#pragma once
// ECM, error covariance minimisation (MODEL.md 7.1, paper eq. 17-19): the headings minimising the
// weighted trace of the next predicted covariance, summed over the targets with their weights
// (sec. 8), by the exhaustive grid or by quasi-Newton as the scenario's policy.solver resolves.
#include "model/Scenario.h"
#include "policy/HeadingPolicy.h"
#include "policy/PolicySetup.h"
#include "policy/RecedingHorizon.h"

#include <optional>

namespace msts {

class EcmPolicy final : public HeadingPolicy {
public:
    explicit EcmPolicy(const PolicySetup &setup);
    HeadingDecision decide(const PolicyContext &context) override;

private:
    SolverKind m_solver = SolverKind::Grid;
    int m_gridPoints = 41;
    std::optional<HorizonPlanner> m_planner; // policy.horizon_steps > 1 (MODEL.md 7.7)
};

} // namespace msts
