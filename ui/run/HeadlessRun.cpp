#include "HeadlessRun.h"

#include "sim/Simulation.h"

#include <cmath>
#include <exception>
#include <memory>

namespace msts::ui {

HeadlessRunResult runHeadless(const Scenario &scenario, const std::string &policyName,
                              const std::atomic<bool> &cancel, std::atomic<std::int64_t> *stepsDone,
                              std::uint64_t runIndex)
{
    HeadlessRunResult result;
    result.policyName = policyName;
    result.stepCount = scenario.time.steps();
    result.history.reset(scenario);
    double sumPosition2 = 0.0;
    double sumVelocity2 = 0.0;
    double sumComputeUs = 0.0;
    std::int64_t samples = 0;
    try {
        Simulation simulation(scenario, runIndex, policyName);
        result.history.append(simulation.initialRecord());
        while (!simulation.finished()) {
            if (cancel.load(std::memory_order_relaxed)) {
                result.cancelled = true;
                break;
            }
            const StepRecord &record = simulation.step();
            result.history.append(record);
            for (const TrackRecord &track : record.tracks) {
                sumPosition2 += track.positionErrorM * track.positionErrorM;
                sumVelocity2 += track.velocityErrorMps * track.velocityErrorMps;
                ++samples;
            }
            sumComputeUs += record.computeUs;
            ++result.steps;
            if (stepsDone)
                stepsDone->fetch_add(1, std::memory_order_relaxed);
        }
    } catch (const std::exception &e) {
        result.error = e.what();
    }
    if (samples > 0) {
        result.rmsPositionM = std::sqrt(sumPosition2 / static_cast<double>(samples));
        result.rmsVelocityMps = std::sqrt(sumVelocity2 / static_cast<double>(samples));
    }
    if (result.steps > 0)
        result.meanComputeUs = sumComputeUs / result.steps;
    return result;
}

} // namespace msts::ui
