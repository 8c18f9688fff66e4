#pragma once
// The quasi-Newton heading solver (MODEL.md 7.1: "for higher dimensional problems, we employ a
// Quasi-Newton approach"): NLopt's bound-constrained L-BFGS over the mobile receivers' turn boxes
// with the analytic gradient, or SLSQP when the standoff of 7.6 adds one inequality constraint
// per receiver. Several starts, the best feasible point wins.
#include "policy/HeadingGrid.h"

#include <functional>
#include <span>
#include <vector>

namespace msts {

// A cost to minimise over the full heading vector (one per receiver); with gradient, also its
// gradient (same size).
using HeadingCost = std::function<double(const std::vector<double> &headingsRad, std::vector<double> *gradient)>;

// Which receivers the solver varies, and where the others are held.
struct HeadingProblem {
    std::vector<double> heldHeadingsRad; // a full heading vector: the previous headings, except a
                                         // receiver with no standoff-keeping heading at its farthest
    std::vector<int> freeReceivers;      // mobile, C_i > 0 and with a feasible heading, in order
};
HeadingProblem makeHeadingProblem(const PolicyContext &context);

// Points per receiver of the coarse grid the search starts from: the largest g >= 3 with
// g^N <= 4096, at most maxPoints (and at least 3); 0 when even 3^N is too many.
int coarseGridPoints(int freeReceivers, int maxPoints);

// The coarse grid: per free receiver the turn-box grid of g points that keep the standoff, plus
// the middle of each standoff-feasible interval; the held receivers as their single candidate.
HeadingGrid makeCoarseGrid(const PolicyContext &context, const HeadingProblem &problem, int pointsPerReceiver);

// A cost that depends on the headings only through each target's Phi_t = sum_i Phi_t,i(theta_i),
// given per target (ECM and MII: ecmInformationCost, miiInformationCost).
using InformationCost = std::function<double(std::span<const Mat4> phiPerTarget)>;

// Instead of a coarse grid when it would be too large: from start, two sweeps in which every free
// receiver in turn takes its best coarse candidate with the others held. finite tells whether any
// candidate had a finite cost. Each receiver's Phi_t,i is computed once per candidate and the
// others' sum once per receiver and sweep, so a sweep costs N G one-receiver terms, not N^2 G.
std::vector<double> coordinateCoarsePass(const PolicyContext &context, const HeadingProblem &problem,
                                         const InformationCost &cost, const std::vector<double> &start,
                                         int pointsPerReceiver, bool *finite = nullptr);

// The solver's airspace constraints c(theta) <= 0 (MODEL.md 11.2), with their derivatives:
// zone's at receiver i's step end (sign +1 for a no-fly zone, -1 for the keep-in area: minus the
// signed distance, or the signed distance), and the separation of two receivers' step ends
// (min_separation_m minus their distance).
double zoneStepConstraint(const PolicyContext &context, int receiver, const Zone &zone, double sign, double headingRad,
                          double *dTheta = nullptr);
double separationStepConstraint(const PolicyContext &context, int first, int second, double firstHeadingRad,
                                double secondHeadingRad, double *dFirst = nullptr, double *dSecond = nullptr);

// Minimises cost from every start (full heading vectors) and returns the best point found among
// the results and the starts that is inside the turn boxes and keeps the standoff; the held
// receivers stay held. Never NaN.
std::vector<double> quasiNewtonHeadings(const PolicyContext &context, const HeadingProblem &problem,
                                        const HeadingCost &cost, const std::vector<std::vector<double>> &starts);

} // namespace msts
