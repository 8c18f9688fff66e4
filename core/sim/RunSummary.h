#pragma once
// The figures of one run that the command line prints (MODEL.md sec. 9): per target the final and
// RMS position and velocity errors over steps 1..K and whether the track diverged, and the mean
// policy compute time per step. Fed step by step, so a long run needs no stored records.
#include "sim/StepRecord.h"
#include "model/Scenario.h"

#include <string>
#include <vector>

namespace msts {

struct TargetSummary {
    std::string name;
    double finalPositionErrorM = 0.0;
    double finalVelocityErrorMps = 0.0;
    double rmsPositionErrorM = 0.0;
    double rmsVelocityErrorMps = 0.0;
    double maxPositionErrorM = 0.0;
    bool diverged = false; // any step's position error above metrics.divergence_m
};

class RunSummary {
public:
    explicit RunSummary(const Scenario &scenario);

    // Step 0 (the initial state) is ignored: the statistics use steps 1..K.
    void add(const StepRecord &record);

    int steps() const { return m_steps; }
    double meanComputeUs() const { return m_steps > 0 ? m_computeUsSum / m_steps : 0.0; }
    std::vector<TargetSummary> targets() const;

private:
    struct Accumulator {
        TargetSummary summary;
        double positionSquaredSum = 0.0;
        double velocitySquaredSum = 0.0;
    };
    std::vector<Accumulator> m_targets;
    double m_divergenceM = 0.0;
    double m_computeUsSum = 0.0;
    int m_steps = 0;
};

} // namespace msts
