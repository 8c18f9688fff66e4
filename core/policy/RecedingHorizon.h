#pragma once
// Receding-horizon planning (MODEL.md 7.7, docs/model.md 7.7): the turn increments of the free
// receivers over H steps, scored by the covariance recursion without measurements
//     M_0 = P_k|k-1,  Y_h = M_h^-1 + Phi_h,  P_h = Y_h^-1,  M_h+1 = A P_h A^T + Q,
// with ECM's ln sum_t w_t tr(W M_t,H) or MII's -sum_t w_t ln det Y_t,H-1, and the analytic
// gradient by one backward (adjoint) sweep; the horizon's constraints as a quadratic penalty.
// The policy applies the plan's first step only when it is exactly feasible (else the greedy
// choice), and plans again at the next step.
#include "policy/HeadingQuasiNewton.h"
#include "policy/PolicyContext.h"

#include <vector>

namespace msts {

enum class HorizonObjective { Ecm, Mii };

// What a plan varies and how it is scored. The variables u: per free receiver f (in the order of
// freeReceivers) and look-ahead step h, u[f * steps + h] in [-C_i, C_i]; theta_i,k+h =
// theta_i,k-1 + u_f,0 + ... + u_f,h. The other receivers fly straight on at their held heading.
struct HorizonProblem {
    const PolicyContext *context = nullptr;
    HorizonObjective objective = HorizonObjective::Ecm;
    int steps = 1; // H
    std::vector<int> freeReceivers;
    std::vector<double> heldHeadingsRad; // per receiver
    // Penalty per m^2 of a constraint margin below zero at a look-ahead position: the standoff
    // from the targets' predicted positions, the no-fly zones and the keep-in area (signed
    // distances), the separation; 0 switches it off.
    double penaltyPerM2 = 0.0;
};

// The problem of this step for every free receiver of makeHeadingProblem(context).
HorizonProblem makeHorizonProblem(const PolicyContext &context, HorizonObjective objective, int steps);

// The cost to minimise of the increments u (size freeReceivers * steps), with its gradient with
// respect to u (same size). Never NaN for finite u: a channel that vanishes is left out, as in
// the greedy policies.
double horizonCost(const HorizonProblem &problem, const std::vector<double> &u,
                   std::vector<double> *gradient = nullptr);

// The headings theta_i,k+h (per look-ahead step h, one per receiver) and the positions r_i,k+h
// a plan flies (the held receivers straight on, the fixed ones where they are).
struct HorizonPath {
    std::vector<std::vector<double>> headingsRad;
    std::vector<std::vector<Vec2>> positionsM;
};
HorizonPath horizonPath(const HorizonProblem &problem, const std::vector<double> &u);

// Plans every step: multi-started (the previous plan shifted by one step, no turns, the greedy
// choice then no turns, hard left and hard right held), every start scored, the best two refined
// by NLopt's bound-constrained L-BFGS; the best plan wins.
class HorizonPlanner {
  public:
    HorizonPlanner(HorizonObjective objective, int steps) : m_objective(objective), m_steps(steps) {}
    // The headings of step k: the plan's first step when it keeps every constraint exactly (the
    // standoff, the zones, the separation), else greedy (the H = 1 policy's choice).
    std::vector<double> decide(const PolicyContext &context, const std::vector<double> &greedyHeadingsRad);
    // The positions of the last plan, per look-ahead step and receiver (empty before the first).
    const std::vector<std::vector<Vec2>> &plannedPositionsM() const { return m_plannedPositionsM; }

  private:
    HorizonObjective m_objective;
    int m_steps;
    std::vector<int> m_previousFree;    // the free receivers of the previous plan
    std::vector<double> m_previousPlan; // its increments
    std::vector<std::vector<Vec2>> m_plannedPositionsM;
};

} // namespace msts
