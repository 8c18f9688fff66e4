#pragma once
// Whether a target is still tracked, step by step, for the app's status bar, markers and charts:
// diverged once its position error has left the divergence threshold (trackLost, MODEL.md sec. 9;
// for the rest of the run, as run.json counts it), filter overconfident while the mean NEES of the
// last kWindowSteps steps lies above its 99% chi-square band (the errors are larger than the
// covariance says: the filter trusts itself too much), else tracking. A mean NEES below the band
// (a cautious filter) is not flagged: its track is still good.
#include "sim/StepRecord.h"

#include <array>
#include <cstddef>
#include <optional>
#include <span>

namespace msts {

enum class TrackState { Tracking, Overconfident, Diverged };

// "tracking", "filter overconfident", "diverged".
const char *trackStateName(TrackState state);

class TrackHealth {
  public:
    static constexpr int kWindowSteps = 20;

    explicit TrackHealth(double divergenceM = 5000.0);

    // The record of step k (k >= 1, in order) of this target.
    void add(double timeS, const TrackRecord &track);

    TrackState state() const;
    // When the track was first lost, and its position error then.
    std::optional<double> divergedAtS() const { return m_divergedAtS; }
    double errorWhenDivergedM() const { return m_errorWhenDivergedM; }
    double positionErrorM() const { return m_positionErrorM; }
    // The mean NEES of the last kWindowSteps steps (NaN until that many were added), and the
    // band its value lies in with probability 0.99 for a consistent filter: the 0.5% and 99.5%
    // quantiles of chi-square(4 W) / W, W = kWindowSteps (NEES values taken as independent).
    double windowMeanNees() const;
    static double neesBandLow();
    static double neesBandHigh();

  private:
    double m_divergenceM;
    std::array<double, kWindowSteps> m_nees{};
    int m_added = 0;
    double m_positionErrorM = 0.0;
    std::optional<double> m_divergedAtS;
    double m_errorWhenDivergedM = 0.0;
};

// The target whose health is worst: diverged before overconfident before tracking, the larger
// position error among equals; 0 for an empty list.
std::size_t worstTrack(std::span<const TrackHealth> tracks);

} // namespace msts
