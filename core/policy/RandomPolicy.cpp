#include "policy/RandomPolicy.h"

namespace msts {

RandomPolicy::RandomPolicy(const PolicySetup &setup)
{
    for (std::size_t i = 0; i < setup.scenario.receivers.size(); ++i)
        m_streams.emplace_back(setup.scenario.seed, setup.runIndex, StreamKind::RandomPolicy,
                               std::initializer_list<std::uint32_t>{static_cast<std::uint32_t>(i)});
}

HeadingDecision RandomPolicy::decide(const PolicyContext &context)
{
    HeadingDecision decision;
    decision.headingsRad = context.previousHeadings();
    const bool separation = context.minSeparationM() > 0.0;
    std::vector<ReceiverKinematics> placed; // the mobile receivers placed this step, in scenario order
    for (int i = 0; i < context.receiverCount(); ++i) {
        // Every receiver draws every step, mobile or not, so that streams stay aligned.
        const double c = context.receivers[i].maxTurnRad;
        if (!context.constrained() && !separation) {
            const double turn = m_streams[i].uniform(-c, c);
            if (context.receivers[i].mobile)
                decision.headingsRad[i] += turn;
            continue;
        }
        // Uniform over the union of the feasible arcs (MODEL.md 11.2): one draw of its length.
        const double u = m_streams[i].uniform();
        if (!context.receivers[i].mobile)
            continue;
        const std::vector<HeadingInterval> arcs = context.feasibleIntervals(i, placed);
        const HeadingInterval box = context.turnBox(i);
        if (arcs.size() == 1 && arcs.front().loRad == box.loRad && arcs.front().hiRad == box.hiRad) {
            // Nothing excluded: exactly the unconstrained draw (uniform(-c, c) from the same u).
            decision.headingsRad[i] += -c + (c - -c) * u;
            placed.push_back(context.receiverAt(i, decision.headingsRad[i]));
            continue;
        }
        double total = 0.0;
        for (const HeadingInterval &a : arcs)
            total += a.hiRad - a.loRad;
        double heading = context.farthestHeading(i, placed); // the fallback, when no heading is feasible
        if (!arcs.empty()) {
            double along = u * total;
            heading = arcs.back().hiRad;
            for (const HeadingInterval &a : arcs) {
                if (along <= a.hiRad - a.loRad) {
                    heading = a.loRad + along;
                    break;
                }
                along -= a.hiRad - a.loRad;
            }
        }
        decision.headingsRad[i] = heading;
        placed.push_back(context.receiverAt(i, heading));
    }
    return decision;
}

} // namespace msts
