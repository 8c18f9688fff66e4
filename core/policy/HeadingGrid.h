#pragma once
// The exhaustive heading grid of ECM and MII (MODEL.md 7.1, 7.2, 7.6, 8): every mobile receiver
// gets a list of candidate headings, Phi_i(theta) is tabulated once per receiver, candidate and
// target, and every combination is scored from the tables (Phi = sum_i Phi_i, eq. 22).
// Combinations run in row-major order (receivers in scenario order, the first receiver the
// slowest-varying index); the first strict minimum (ECM) or maximum (MII) wins ties.
#include "policy/Determinant4.h" // SymmetricPacked4
#include "policy/PolicyContext.h"

#include <cstddef>
#include <vector>

namespace msts {

// tr(C B^-1) for symmetric C and B, B^-1 from the adjugate (cofactors of 2x2 minors).
double traceTimesInverse(const SymmetricPacked4 &c, const SymmetricPacked4 &b);

// The turn-box candidates of one receiver: theta_i,k-1 + linspace(-C_i, C_i, G), the duplicate
// end dropped when C_i is 180 degrees; a single candidate (the previous heading) when C_i = 0 or
// G = 1, and for a receiver that does not move.
std::vector<double> turnBoxHeadings(const PolicyContext &context, int receiver, int gridPoints);

// The candidates per mobile receiver, in scenario order.
struct HeadingGrid {
    std::vector<int> receivers;                  // the mobile receivers
    std::vector<std::vector<double>> candidates; // one list per entry of receivers, never empty
    std::size_t combinations() const;
};

// The grid of MODEL.md 7.1 with the standoff of 7.6: candidates that do not keep the standoff are
// dropped; a receiver left with none takes its farthest heading as its only candidate.
HeadingGrid makeHeadingGrid(const PolicyContext &context, int gridPoints);

struct GridSearchResult {
    std::vector<double> headingsRad; // every receiver, non-mobile ones at their previous heading
    bool finite = false;             // false: no combination had a finite cost (the first is returned);
                                     // true also when only the separation failed (farthestHeadings)
};

// ECM, eq. (17): the first combination minimising sum_t w_t J_t.
GridSearchResult ecmGridSearch(const PolicyContext &context, const HeadingGrid &grid);
// MII, eq. (21): the first combination maximising sum_t w_t ln det(M_t), M_t = Phi_t, or
// P_t^-1 + Phi_t where priorForms[t] is set (MODEL.md 7.2).
GridSearchResult miiGridSearch(const PolicyContext &context, const HeadingGrid &grid,
                               const std::vector<char> &priorForms);

// What both solvers hand back, made safe: non-mobile receivers at their previous heading, a
// heading that is not finite replaced by the previous one, every heading inside its turn box.
std::vector<double> headingsInsideTurnBoxes(const PolicyContext &context, std::vector<double> headingsRad);

} // namespace msts
