#include "policy/MiiPolicy.h"

#include "policy/HeadingGrid.h"
#include "policy/HeadingQuasiNewton.h"
#include "policy/PolicyObjectives.h"

#include <algorithm>

namespace msts {

MiiPolicy::MiiPolicy(const PolicySetup &setup)
    : m_solver(setup.scenario.resolvedSolver()), m_gridPoints(setup.scenario.policy.gridPoints)
{
    if (setup.scenario.policy.horizonSteps > 1)
        m_planner.emplace(HorizonObjective::Mii, setup.scenario.policy.horizonSteps);
}

HeadingDecision MiiPolicy::decide(const PolicyContext &context)
{
    std::vector<char> priorForms = miiPriorForms(context);
    const std::vector<char> allPrior(context.targets.size(), 1);
    std::vector<double> headings;
    if (m_solver == SolverKind::Grid) {
        const HeadingGrid grid = makeHeadingGrid(context, m_gridPoints);
        GridSearchResult result = miiGridSearch(context, grid, priorForms);
        if (!result.finite && priorForms != allPrior) {
            priorForms = allPrior; // no candidate gave a positive-definite Phi
            result = miiGridSearch(context, grid, priorForms);
        }
        headings = std::move(result.headingsRad);
    } else {
        const HeadingProblem problem = makeHeadingProblem(context);
        // Minimise -sum_t w_t ln det M_t; the forms are read when the cost is called.
        const HeadingCost cost = [&context, &priorForms](const std::vector<double> &h, std::vector<double> *gradient) {
            const double value = miiCost(context, h, priorForms, gradient);
            if (gradient)
                for (double &g : *gradient)
                    g = -g;
            return -value;
        };
        std::vector<std::vector<double>> starts{problem.heldHeadingsRad};
        const int coarse = coarseGridPoints(static_cast<int>(problem.freeReceivers.size()), m_gridPoints);
        if (coarse > 0) {
            const HeadingGrid grid = makeCoarseGrid(context, problem, coarse);
            GridSearchResult result = miiGridSearch(context, grid, priorForms);
            if (!result.finite && priorForms != allPrior) {
                priorForms = allPrior;
                result = miiGridSearch(context, grid, priorForms);
            }
            starts.push_back(std::move(result.headingsRad));
        } else {
            const InformationCost informationCost = [&context, &priorForms](std::span<const Mat4> phi) {
                return -miiInformationCost(context, phi, priorForms);
            };
            bool finite = false;
            std::vector<double> start =
                coordinateCoarsePass(context, problem, informationCost, problem.heldHeadingsRad, m_gridPoints, &finite);
            if (!finite && priorForms != allPrior) {
                priorForms = allPrior;
                start = coordinateCoarsePass(context, problem, informationCost, problem.heldHeadingsRad, m_gridPoints);
            }
            starts.push_back(std::move(start));
        }
        headings = quasiNewtonHeadings(context, problem, cost, starts);
    }

    HeadingDecision decision;
    decision.headingsRad = headingsInsideTurnBoxes(context, std::move(headings));
    if (m_planner) { // the greedy choice above is the plan's start and its fallback
        decision.headingsRad = m_planner->decide(context, decision.headingsRad);
        decision.plannedPositionsM = m_planner->plannedPositionsM();
    }
    decision.priorFallbacks = static_cast<int>(std::count(priorForms.begin(), priorForms.end(), 1));
    decision.costKind = decision.priorFallbacks > 0 ? CostKind::LogDetPrior : CostKind::LogDet;
    decision.cost = miiCost(context, decision.headingsRad, priorForms);
    return decision;
}

} // namespace msts
