#include "sim/TrackHealth.h"

#include "sim/MonteCarloStatistics.h"

#include <limits>

namespace msts {

const char *trackStateName(TrackState state)
{
    switch (state) {
    case TrackState::Tracking:
        return "tracking";
    case TrackState::Overconfident:
        return "filter overconfident";
    case TrackState::Diverged:
        return "diverged";
    }
    return "";
}

TrackHealth::TrackHealth(double divergenceM) : m_divergenceM(divergenceM) {}

void TrackHealth::add(double timeS, const TrackRecord &track)
{
    m_nees[static_cast<std::size_t>(m_added % kWindowSteps)] = track.nees;
    ++m_added;
    m_positionErrorM = track.positionErrorM;
    if (!m_divergedAtS && trackLost(track.positionErrorM, m_divergenceM)) {
        m_divergedAtS = timeS;
        m_errorWhenDivergedM = track.positionErrorM;
    }
}

double TrackHealth::windowMeanNees() const
{
    if (m_added < kWindowSteps)
        return std::numeric_limits<double>::quiet_NaN();
    double sum = 0.0; // summed afresh: a running sum would drift over millions of steps
    for (const double nees : m_nees)
        sum += nees;
    return sum / kWindowSteps;
}

double TrackHealth::neesBandLow()
{
    static const double low = chiSquareQuantile(0.005, 4.0 * kWindowSteps) / kWindowSteps;
    return low;
}

double TrackHealth::neesBandHigh()
{
    static const double high = chiSquareQuantile(0.995, 4.0 * kWindowSteps) / kWindowSteps;
    return high;
}

TrackState TrackHealth::state() const
{
    if (m_divergedAtS)
        return TrackState::Diverged;
    // A non-finite window mean (a NEES that overflowed) is outside the band too.
    if (m_added >= kWindowSteps && !(windowMeanNees() <= neesBandHigh()))
        return TrackState::Overconfident;
    return TrackState::Tracking;
}

std::size_t worstTrack(std::span<const TrackHealth> tracks)
{
    std::size_t worst = 0;
    for (std::size_t t = 1; t < tracks.size(); ++t) {
        const auto a = static_cast<int>(tracks[t].state());
        const auto b = static_cast<int>(tracks[worst].state());
        if (a > b || (a == b && tracks[t].positionErrorM() > tracks[worst].positionErrorM()))
            worst = t;
    }
    return worst;
}

} // namespace msts
