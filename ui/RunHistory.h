#pragma once
// What the app keeps of a run for drawing: per-step series for the charts and the tracks for the
// map, decimated so that memory stays bounded however long the run (the full data goes to CSV
// through the core's RunWriter, never through this). Lives in the GUI thread; fed with the
// StepRecords the worker produced.
#include "model/Scenario.h"
#include "sim/StepRecord.h"
#include "sim/TrackHealth.h"

#include <optional>
#include <vector>

namespace msts::ui {

class RunHistory {
public:
    // Series longer than this are halved (every other point dropped) and the stride doubled.
    static constexpr int kMaxPoints = 8192;
    // The paper's figures mark every 300 s of a UAV's track.
    static constexpr double kMarkerIntervalS = 300.0;

    // Empties the history for a run of `scenario`, whose shape (targets, transmitters, receivers)
    // every appended record must have.
    void reset(const Scenario &scenario);
    // Keeps the record; false (and nothing kept, the record counted in refusedRecords()) when its
    // shape is not that of the scenario of the last reset: a record of an earlier run, or of a
    // scenario edited since, would otherwise be read out of bounds.
    bool append(const StepRecord &record);
    // Records refused by append() since the last reset.
    int refusedRecords() const { return m_refused; }

    bool isEmpty() const { return m_hasLatest == false; }
    int lastStep() const { return m_latest.step; }
    double lastTimeS() const { return m_latest.timeS; }
    // The most recent record, whole (covariance ellipse, current headings, status bar).
    const StepRecord &latest() const { return m_latest; }

    // Every `stride()`-th step is kept (1 until the first halving). `generation()` changes whenever
    // the kept points were thinned: a view that appends incrementally must then rebuild.
    int stride() const { return m_stride; }
    int generation() const { return m_generation; }
    int pointCount() const { return static_cast<int>(m_timeS.size()); }

    const std::vector<double> &timesS() const { return m_timeS; }
    const std::vector<double> &headingDeg(int receiver) const { return m_headingDeg[receiver]; }
    const std::vector<double> &positionErrorM(int target) const { return m_positionErrorM[target]; }
    const std::vector<double> &velocityErrorMps(int target) const { return m_velocityErrorMps[target]; }
    const std::vector<double> &pcrlbPositionM(int target) const { return m_pcrlbM[target]; }
    const std::vector<double> &pcrlbVelocityMps(int target) const { return m_pcrlbVelocityMps[target]; }
    // Per channel in measurements order ((t * M + j) * N + i); NaN where the channel was excluded.
    const std::vector<double> &snrDb(int channel) const { return m_snrDb[channel]; }
    const std::vector<double> &computeUs() const { return m_computeUs; }
    // Each target's health after the latest step (every step counts, kept or not).
    const std::vector<TrackHealth> &health() const { return m_health; }

    const std::vector<Vec2> &trueTrack(int target) const { return m_trueTrack[target]; }
    const std::vector<Vec2> &estimatedTrack(int target) const { return m_estimatedTrack[target]; }
    const std::vector<Vec2> &receiverTrack(int receiver) const { return m_receiverTrack[receiver]; }
    const std::vector<Vec2> &transmitterTrack(int transmitter) const { return m_transmitterTrack[transmitter]; }
    // Positions at t = 0, 300 s, 600 s, ... (never thinned).
    const std::vector<Vec2> &receiverMarkers(int receiver) const { return m_receiverMarkers[receiver]; }
    const std::vector<Vec2> &targetMarkers(int target) const { return m_targetMarkers[target]; }

    // --- Replay: a paused or finished run scrubbed through. ---
    // The whole records of every recordStride()-th step, thinned like the series but within a
    // memory budget of their own (a record of 32 targets x 16 transmitters x 64 receivers holds
    // 32768 channels): as many as the series for the scenarios of today, fewer for huge ones.
    static constexpr std::size_t kReplayBudgetBytes = std::size_t(256) << 20;
    int recordStride() const { return m_recordStride; }
    // The points a replay can show: the kept records, then the latest step when it was not kept.
    int replayPointCount() const;
    const StepRecord &recordAt(int point) const;
    // Target t's state after the step of `point` (TrackHealth as it was then).
    TrackState stateAt(int point, int target) const;
    // The point nearest `timeS`; 0 for an empty history.
    int replayPointNear(double timeS) const;
    // The point shown (the map, its ellipses, the step inspector); empty: the latest step. Reset
    // and thinning return to the latest (the controller does when a run goes on).
    void setReplayPoint(std::optional<int> point);
    std::optional<int> replayPoint() const { return m_replayPoint; }
    const StepRecord &shown() const { return m_replayPoint ? recordAt(*m_replayPoint) : m_latest; }
    TrackState shownState(int target) const;

    int receiverCount() const { return static_cast<int>(m_headingDeg.size()); }
    int targetCount() const { return static_cast<int>(m_positionErrorM.size()); }
    int transmitterCount() const { return static_cast<int>(m_transmitterTrack.size()); }
    int channelCount() const { return static_cast<int>(m_snrDb.size()); }

private:
    bool fits(const StepRecord &record) const;
    void keep(const StepRecord &record);
    void keepRecord(const StepRecord &record);
    void thin();

    double m_stepS = 1.0;
    int m_stride = 1;
    int m_generation = 0;
    bool m_hasLatest = false;
    int m_refused = 0;
    std::size_t m_targets = 0, m_transmitters = 0, m_receivers = 0; // the shape of the last reset
    StepRecord m_latest;
    std::vector<TrackHealth> m_health;
    std::vector<StepRecord> m_records;             // per kept point
    std::vector<std::vector<TrackState>> m_states; // per kept point, per target
    std::optional<int> m_replayPoint;
    int m_recordStride = 1;
    std::size_t m_maxRecords = 0;

    std::vector<double> m_timeS;
    std::vector<double> m_computeUs;
    std::vector<std::vector<double>> m_headingDeg;
    std::vector<std::vector<double>> m_positionErrorM;
    std::vector<std::vector<double>> m_velocityErrorMps;
    std::vector<std::vector<double>> m_pcrlbM;
    std::vector<std::vector<double>> m_pcrlbVelocityMps;
    std::vector<std::vector<double>> m_snrDb;
    std::vector<std::vector<Vec2>> m_trueTrack;
    std::vector<std::vector<Vec2>> m_estimatedTrack;
    std::vector<std::vector<Vec2>> m_receiverTrack;
    std::vector<std::vector<Vec2>> m_transmitterTrack;
    std::vector<std::vector<Vec2>> m_receiverMarkers;
    std::vector<std::vector<Vec2>> m_targetMarkers;
};

} // namespace msts::ui
