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
    for (int i = 0; i < context.receiverCount(); ++i) {
        // Every receiver draws every step, mobile or not, so that streams stay aligned.
        const double c = context.receivers[i].maxTurnRad;
        const double turn = m_streams[i].uniform(-c, c);
        if (context.receivers[i].mobile)
            decision.headingsRad[i] += turn;
    }
    return decision;
}

} // namespace msts
