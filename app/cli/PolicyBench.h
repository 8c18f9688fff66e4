#pragma once
// What `msts bench` measures: every policy and solver timed on the same recorded predictions, the
// filter update, and a whole run. The predictions come from one simulation with MIA: before each
// step the filters are copied and predicted exactly as Simulation::step does (MODEL.md sec. 6,
// step 1), and Simulation::makePolicyContext gives the policy's view.
#include "policy/PolicyContext.h"
#include "model/Scenario.h"

#include <optional>
#include <string>
#include <vector>

namespace msts::cli {

struct BenchSettings {
    int steps = 200;      // recorded steps (at most the scenario's)
    int repeat = 5;       // timings of each decide() per step; the step's time is their median
    double budgetS = 5.0; // per policy and scenario; at least 3 steps are measured
};

// Median and 95th percentile (linear interpolation) over steps of the per-step medians.
struct TimingStats {
    int steps = 0;
    double medianUs = 0.0;
    double p95Us = 0.0;
};

struct PolicyBenchRow {
    std::string policy;
    std::string solver; // "grid", "quasi-newton", or "-" for policies without one
    TimingStats timing;
    std::string note;   // why a row was skipped
};

struct BenchReport {
    std::string label;
    int transmitters = 0;
    int receivers = 0;
    int targets = 0;
    int recordedSteps = 0;
    std::vector<PolicyBenchRow> rows;
    TimingStats ekfUpdate;
    int ekfChannels = 0;           // channels of target 0 in each timed update
    double wholeRunStepsPerS = 0.0; // Simulation::step with MIA
    std::optional<double> miiGridOverMia;
    std::optional<double> ecmGridOverQuasiNewton;
    // With an airspace in the scenario: MIA and the MII grid timed again on the same contexts with
    // the airspace taken away (rows marked "no airspace"), and the ratios with / without.
    std::optional<double> miaAirspaceOverNone;
    std::optional<double> miiGridAirspaceOverNone;
    // Receding horizon (MODEL.md 7.7): the time per decision at H = 10 over H = 5 (2: linear in H).
    std::optional<double> ecmHorizon10Over5;
    std::optional<double> miiHorizon10Over5;
    int ecmCompared = 0; // steps where both ECM solvers were measured
    int ecmWithin = 0;   // ... and the quasi-Newton cost was within 1% of the grid's
};

// Records the predictions of `scenario` and times everything on them.
BenchReport benchScenario(const Scenario &scenario, const std::string &label, const BenchSettings &settings);

// The scenario with one more mobile UAV at (10000, 0) m, heading 0, like the last receiver.
Scenario withExtraUav(const Scenario &scenario);

} // namespace msts::cli
