#pragma once
// The turning escape that the standoff's and the separation's recursive feasibility share
// (PolicyFeasibility.cpp, PolicySeparation.cpp; docs/model.md 7.6 and 7.8).
#include "policy/PolicyContext.h"

#include <algorithm>
#include <cmath>

namespace msts::escape {

inline constexpr int kMaxEscapeTurns = 720; // a whole turn at C >= 0.5 deg a step

// The steps of an escape from the standoff: enough to turn all the way round at C.
inline int escapeTurns(const ReceiverKinematics &r)
{
    const double turn = std::min(r.maxTurnRad, kPi);
    return turn > 0.0 ? std::min(kMaxEscapeTurns, static_cast<int>(std::ceil(2.0 * kPi / turn))) : 0;
}

// When offset + t relative (t >= 0, a straight relative motion) is closest to the origin.
inline double closestApproachS(const Vec2 &offset, const Vec2 &relative)
{
    const double closing = offset.dot(relative);
    const double speed2 = relative.squaredNorm();
    return closing < 0.0 && speed2 > 0.0 ? -closing / speed2 : 0.0;
}

// Whether two receivers could come within `separation` while both turn all the way round.
inline bool separationThreatens(const ReceiverKinematics &a, const ReceiverKinematics &b, double separation,
                                double stepS)
{
    const double reach = (std::max(escapeTurns(a), escapeTurns(b)) + 2) * stepS * (a.speedMps + b.speedMps);
    return (a.positionM - b.positionM).norm() - separation <= reach;
}

} // namespace msts::escape
