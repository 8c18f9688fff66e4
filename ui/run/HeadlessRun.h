#pragma once
// One whole run without a view, on any thread: what the compare panel runs for each policy in
// parallel. Cancellable between two steps.
#include "RunHistory.h"
#include "model/Scenario.h"

#include <atomic>
#include <cstdint>
#include <string>

namespace msts::ui {

struct HeadlessRunResult {
    std::string policyName;
    RunHistory history;         // decimated, for overlaying; step 0 included
    int steps = 0;              // steps run after step 0
    int stepCount = 0;          // K of the scenario
    bool cancelled = false;
    std::string error;          // non-empty: the run could not be built or a step threw
    // Over steps 1..steps and every target (pooled): sqrt(mean of the squared error norms).
    double rmsPositionM = 0.0;
    double rmsVelocityMps = 0.0;
    double meanComputeUs = 0.0; // the policy's own compute time per step

    bool ok() const { return error.empty() && !cancelled; }
};

// Simulation(scenario, runIndex, policyName) from step 0 to K; `cancel` is read before every step.
// `stepsDone` (optional) is incremented after every step, for a progress bar.
HeadlessRunResult runHeadless(const Scenario &scenario, const std::string &policyName,
                              const std::atomic<bool> &cancel, std::atomic<std::int64_t> *stepsDone = nullptr,
                              std::uint64_t runIndex = 0);

} // namespace msts::ui
