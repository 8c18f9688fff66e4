#include "RunHistory.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace msts::ui {
namespace {

template <typename T>
void dropEveryOther(std::vector<T> &v)
{
    std::size_t out = 0;
    for (std::size_t in = 0; in < v.size(); in += 2)
        v[out++] = v[in];
    v.resize(out);
}

template <typename T>
void dropEveryOther(std::vector<std::vector<T>> &series)
{
    for (auto &s : series)
        dropEveryOther(s);
}

} // namespace

void RunHistory::reset(const Scenario &scenario)
{
    const std::size_t M = scenario.transmitters.size();
    const std::size_t N = scenario.receivers.size();
    const std::size_t T = scenario.targets.size();
    m_stepS = scenario.time.stepS;
    m_stride = 1;
    ++m_generation;
    m_hasLatest = false;
    m_refused = 0;
    m_targets = T;
    m_transmitters = M;
    m_receivers = N;
    m_latest = StepRecord{};
    m_health.assign(T, TrackHealth(scenario.divergenceM));
    m_records.clear();
    m_states.clear();
    m_replayPoint.reset();
    m_recordStride = 1;
    const std::size_t recordBytes = sizeof(StepRecord) + T * (sizeof(TrackRecord) + sizeof(TrackState)) +
                                    (M + N) * sizeof(PlatformRecord) + T * M * N * sizeof(MeasurementRecord);
    m_maxRecords = std::clamp<std::size_t>(kReplayBudgetBytes / recordBytes, 64, kMaxPoints);
    m_timeS.clear();
    m_computeUs.clear();
    m_headingDeg.assign(N, {});
    m_positionErrorM.assign(T, {});
    m_velocityErrorMps.assign(T, {});
    m_pcrlbM.assign(T, {});
    m_pcrlbVelocityMps.assign(T, {});
    m_snrDb.assign(T * M * N, {});
    m_trueTrack.assign(T, {});
    m_estimatedTrack.assign(T, {});
    m_receiverTrack.assign(N, {});
    m_transmitterTrack.assign(M, {});
    m_receiverMarkers.assign(N, {});
    m_targetMarkers.assign(T, {});
}

bool RunHistory::fits(const StepRecord &record) const
{
    // Step 0 has no measurements (a fabricated one may have them all).
    const std::size_t channels = m_targets * m_transmitters * m_receivers;
    return record.tracks.size() == m_targets && record.platforms.size() == m_transmitters + m_receivers
        && (record.measurements.size() == channels || (record.step == 0 && record.measurements.empty()));
}

bool RunHistory::append(const StepRecord &record)
{
    if (!fits(record)) {
        ++m_refused;
        return false;
    }
    m_latest = record;
    m_hasLatest = true;
    if (record.step > 0)
        for (std::size_t t = 0; t < m_health.size(); ++t)
            m_health[t].add(record.timeS, record.tracks[t]);
    const std::size_t M = m_transmitterTrack.size();
    // Markers at every whole multiple of 300 s, whatever the step and the thinning.
    const double markerPhase = std::remainder(record.timeS, kMarkerIntervalS);
    if (std::abs(markerPhase) < 0.5 * m_stepS - 1e-9 || record.step == 0) {
        for (std::size_t i = 0; i < m_receiverMarkers.size(); ++i)
            m_receiverMarkers[i].push_back(record.platforms[M + i].positionM);
        for (std::size_t t = 0; t < m_targetMarkers.size(); ++t)
            m_targetMarkers[t].push_back(positionOf(record.tracks[t].truth));
    }
    if (record.step % m_stride == 0)
        keep(record);
    if (record.step % m_recordStride == 0)
        keepRecord(record);
    if (pointCount() > kMaxPoints)
        thin();
    return true;
}

void RunHistory::keepRecord(const StepRecord &record)
{
    m_records.push_back(record);
    std::vector<TrackState> states;
    for (const TrackHealth &h : m_health)
        states.push_back(h.state());
    m_states.push_back(std::move(states));
    if (m_records.size() > m_maxRecords) {
        dropEveryOther(m_records);
        dropEveryOther(m_states);
        m_recordStride *= 2;
        m_replayPoint.reset();
    }
}

void RunHistory::keep(const StepRecord &record)
{
    const std::size_t M = m_transmitterTrack.size();
    const double none = std::numeric_limits<double>::quiet_NaN();
    m_timeS.push_back(record.timeS);
    m_computeUs.push_back(record.step == 0 ? none : record.computeUs);
    for (std::size_t i = 0; i < m_headingDeg.size(); ++i) {
        const PlatformRecord &p = record.platforms[M + i];
        m_headingDeg[i].push_back(p.headingDeg.value_or(none));
        m_receiverTrack[i].push_back(p.positionM);
    }
    for (std::size_t j = 0; j < M; ++j)
        m_transmitterTrack[j].push_back(record.platforms[j].positionM);
    for (std::size_t t = 0; t < m_positionErrorM.size(); ++t) {
        const TrackRecord &track = record.tracks[t];
        m_positionErrorM[t].push_back(track.positionErrorM);
        m_velocityErrorMps[t].push_back(track.velocityErrorMps);
        m_pcrlbM[t].push_back(track.pcrlbPositionM);
        m_pcrlbVelocityMps[t].push_back(track.pcrlbVelocityMps);
        m_trueTrack[t].push_back(positionOf(track.truth));
        m_estimatedTrack[t].push_back(positionOf(track.estimate));
    }
    for (std::size_t c = 0; c < m_snrDb.size(); ++c) {
        const bool measured = c < record.measurements.size() && record.measurements[c].ok;
        m_snrDb[c].push_back(measured ? record.measurements[c].snrDb : none);
    }
}

void RunHistory::thin()
{
    // Kept steps are 0, s, 2s, ...: keeping every other one leaves 0, 2s, 4s, ...
    dropEveryOther(m_timeS);
    dropEveryOther(m_computeUs);
    dropEveryOther(m_headingDeg);
    dropEveryOther(m_positionErrorM);
    dropEveryOther(m_velocityErrorMps);
    dropEveryOther(m_pcrlbM);
    dropEveryOther(m_pcrlbVelocityMps);
    dropEveryOther(m_snrDb);
    dropEveryOther(m_trueTrack);
    dropEveryOther(m_estimatedTrack);
    dropEveryOther(m_receiverTrack);
    dropEveryOther(m_transmitterTrack);
    m_stride *= 2;
    ++m_generation;
}

int RunHistory::replayPointCount() const
{
    if (!m_hasLatest)
        return 0;
    const bool latestKept = !m_records.empty() && m_records.back().step == m_latest.step;
    return static_cast<int>(m_records.size()) + (latestKept ? 0 : 1);
}

const StepRecord &RunHistory::recordAt(int point) const
{
    return point >= 0 && point < static_cast<int>(m_records.size()) ? m_records[point] : m_latest;
}

TrackState RunHistory::stateAt(int point, int target) const
{
    if (point >= 0 && point < static_cast<int>(m_states.size()))
        return target >= 0 && target < static_cast<int>(m_states[point].size()) ? m_states[point][target]
                                                                                : TrackState::Tracking;
    return target >= 0 && target < static_cast<int>(m_health.size()) ? m_health[target].state() : TrackState::Tracking;
}

TrackState RunHistory::shownState(int target) const
{
    return stateAt(m_replayPoint.value_or(replayPointCount() - 1), target);
}

int RunHistory::replayPointNear(double timeS) const
{
    const int count = replayPointCount();
    int best = 0;
    for (int i = 1; i < count; ++i) // kept points are few (<= kMaxPoints): a scan is fast enough
        if (std::abs(recordAt(i).timeS - timeS) < std::abs(recordAt(best).timeS - timeS))
            best = i;
    return best;
}

void RunHistory::setReplayPoint(std::optional<int> point)
{
    const int count = replayPointCount();
    if (point && (*point < 0 || *point >= count - 1))
        point.reset(); // the last point is the latest step: live
    m_replayPoint = point;
}

} // namespace msts::ui
