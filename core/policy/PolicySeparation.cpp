// The separation of the receivers (MODEL.md 11.2, docs/model.md 7.8): whether two receivers can
// keep min_separation_m for ever, whether a heading vector does, and the headings a receiver
// placed earlier must leave a later one room for.
#include "model/ZoneGeometry.h"
#include "policy/EscapeTurns.h"
#include "policy/PolicyContext.h"

#include <cmath>

namespace msts {

using escape::closestApproachS;
using escape::escapeTurns;
using escape::separationThreatens;

std::vector<ReceiverKinematics> PolicyContext::separationOptions(int receiver) const
{
    const HeadingInterval box = turnBox(receiver);
    std::vector<ReceiverKinematics> options, feasibleOptions;
    for (int s = 0; s < 9; ++s) {
        const double h = box.loRad + (box.hiRad - box.loRad) * s / 8;
        options.push_back(receiverAt(receiver, h));
        if (headingFeasible(receiver, h))
            feasibleOptions.push_back(options.back());
    }
    return feasibleOptions.empty() ? options : feasibleOptions;
}

const std::vector<ReceiverKinematics> &SeparationRoom::optionsOf(int receiver) const
{
    std::optional<std::vector<ReceiverKinematics>> &options = m_options[receiver];
    if (!options)
        options = m_context->separationOptions(receiver);
    return *options;
}

bool PolicyContext::canSeparate(const ReceiverKinematics &a, const ReceiverKinematics &b) const
{
    const double s = minSeparationM() - kBoundaryToleranceM;
    if ((a.positionM - b.positionM).norm() < s)
        return false;
    if (!separationThreatens(a, b, s, stepS))
        return true;
    // Both flying straight on from these positions and headings never come closer than s: their
    // relative motion is a straight line, closest where the gap stops closing.
    const auto straightOnKeeps = [&](const Vec2 &pa, double ha, const Vec2 &pb, double hb) {
        const Vec2 offset = pa - pb;
        const Vec2 relative = a.speedMps * unitVector(ha) - b.speedMps * unitVector(hb);
        return (offset + closestApproachS(offset, relative) * relative).squaredNorm() >= s * s;
    };
    if (straightOnKeeps(a.positionM, a.headingRad, b.positionM, b.headingRad))
        return true;
    const int turns = std::max(escapeTurns(a), escapeTurns(b));
    const double turnA = std::min(a.maxTurnRad, kPi);
    const double turnB = std::min(b.maxTurnRad, kPi);
    for (const int sideA : {+1, -1})
        for (const int sideB : {+1, -1}) {
            Vec2 pa = a.positionM, pb = b.positionM;
            double ha = a.headingRad, hb = b.headingRad;
            for (int h = 0; h < turns; ++h) {
                ha += sideA * turnA;
                hb += sideB * turnB;
                const Vec2 nextA = pa + stepS * a.speedMps * unitVector(ha);
                const Vec2 nextB = pb + stepS * b.speedMps * unitVector(hb);
                if (segmentDistance(Vec2::Zero(), pa - pb, nextA - nextB) < s)
                    break;
                pa = nextA;
                pb = nextB;
                if (straightOnKeeps(pa, ha, pb, hb))
                    return true;
            }
        }
    return false;
}

bool PolicyContext::separated(const std::vector<double> &headingsRad) const
{
    if (minSeparationM() <= 0.0)
        return true;
    std::vector<ReceiverKinematics> ends;
    for (int i = 0; i < receiverCount(); ++i)
        if (receivers[i].mobile)
            ends.push_back(receiverAt(i, headingsRad[i]));
    for (std::size_t i = 0; i < ends.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (!canSeparate(ends[i], ends[j]))
                return false;
    return true;
}

} // namespace msts
