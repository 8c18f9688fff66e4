#include "policy/EcmPolicy.h"

#include "policy/HeadingGrid.h"
#include "policy/HeadingQuasiNewton.h"
#include "policy/PolicyObjectives.h"

namespace msts {

EcmPolicy::EcmPolicy(const PolicySetup &setup)
    : m_solver(setup.scenario.resolvedSolver()), m_gridPoints(setup.scenario.policy.gridPoints)
{
    if (setup.scenario.policy.horizonSteps > 1)
        m_planner.emplace(HorizonObjective::Ecm, setup.scenario.policy.horizonSteps);
}

HeadingDecision EcmPolicy::decide(const PolicyContext &context)
{
    std::vector<double> headings;
    if (m_solver == SolverKind::Grid) {
        headings = ecmGridSearch(context, makeHeadingGrid(context, m_gridPoints)).headingsRad;
    } else {
        const HeadingProblem problem = makeHeadingProblem(context);
        const HeadingCost cost = [&context](const std::vector<double> &h, std::vector<double> *gradient) {
            return ecmCost(context, h, gradient); // eq. (17), gradient eq. (19)
        };
        std::vector<std::vector<double>> starts{problem.heldHeadingsRad};
        const int coarse = coarseGridPoints(static_cast<int>(problem.freeReceivers.size()), m_gridPoints);
        if (coarse > 0)
            starts.push_back(ecmGridSearch(context, makeCoarseGrid(context, problem, coarse)).headingsRad);
        else
            starts.push_back(coordinateCoarsePass(
                context, problem, [&context](std::span<const Mat4> phi) { return ecmInformationCost(context, phi); },
                problem.heldHeadingsRad, m_gridPoints));
        headings = quasiNewtonHeadings(context, problem, cost, starts);
    }

    HeadingDecision decision;
    decision.headingsRad = headingsInsideTurnBoxes(context, std::move(headings));
    if (m_planner) { // the greedy choice above is the plan's start and its fallback
        decision.headingsRad = m_planner->decide(context, decision.headingsRad);
        decision.plannedPositionsM = m_planner->plannedPositionsM();
    }
    decision.costKind = CostKind::Trace;
    decision.cost = ecmCost(context, decision.headingsRad);
    return decision;
}

} // namespace msts
