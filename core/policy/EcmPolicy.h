#pragma once
// ECM, error covariance minimisation (MODEL.md 7.1, paper eq. 17-19): the headings minimising the
// weighted trace of the next predicted covariance, summed over the targets with their weights
// (sec. 8), by the exhaustive grid or by quasi-Newton as the scenario's policy.solver resolves.
#include "policy/HeadingPolicy.h"
#include "policy/PolicySetup.h"
#include "model/Scenario.h"

namespace msts {

class EcmPolicy final : public HeadingPolicy {
public:
    explicit EcmPolicy(const PolicySetup &setup);
    HeadingDecision decide(const PolicyContext &context) override;

private:
    SolverKind m_solver = SolverKind::Grid;
    int m_gridPoints = 41;
};

} // namespace msts
