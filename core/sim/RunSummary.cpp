#include "sim/RunSummary.h"

#include <algorithm>
#include <cmath>

namespace msts {

RunSummary::RunSummary(const Scenario &scenario) : m_divergenceM(scenario.divergenceM)
{
    for (const Target &t : scenario.targets) {
        Accumulator a;
        a.summary.name = t.name;
        m_targets.push_back(a);
    }
}

void RunSummary::add(const StepRecord &record)
{
    if (record.step == 0)
        return;
    ++m_steps;
    if (std::isfinite(record.computeUs))
        m_computeUsSum += record.computeUs;
    const std::size_t count = std::min(m_targets.size(), record.tracks.size());
    for (std::size_t t = 0; t < count; ++t) {
        Accumulator &a = m_targets[t];
        const TrackRecord &track = record.tracks[t];
        a.summary.finalPositionErrorM = track.positionErrorM;
        a.summary.finalVelocityErrorMps = track.velocityErrorMps;
        a.positionSquaredSum += track.positionErrorM * track.positionErrorM;
        a.velocitySquaredSum += track.velocityErrorMps * track.velocityErrorMps;
        a.summary.maxPositionErrorM = std::max(a.summary.maxPositionErrorM, track.positionErrorM);
        if (trackLost(track.positionErrorM, m_divergenceM))
            a.summary.diverged = true;
    }
}

std::vector<TargetSummary> RunSummary::targets() const
{
    std::vector<TargetSummary> out;
    for (const Accumulator &a : m_targets) {
        TargetSummary s = a.summary;
        if (m_steps > 0) {
            s.rmsPositionErrorM = std::sqrt(a.positionSquaredSum / m_steps);
            s.rmsVelocityErrorMps = std::sqrt(a.velocitySquaredSum / m_steps);
        }
        out.push_back(s);
    }
    return out;
}

} // namespace msts
