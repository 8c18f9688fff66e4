#pragma once
// One simulation run (MODEL.md sec. 6): the true targets, the filters, the receivers and the
// policy, advanced one step at a time in the order of sec. 6.
#include "filter/Ekf.h"
#include "filter/Pcrlb.h"
#include "policy/PolicyRegistry.h"
#include "model/RandomStreams.h"
#include "sim/StepRecord.h"

#include <cstdint>
#include <limits>
#include <memory>

namespace msts {

// What run.json counts: everything that kept a NaN or an infinity from reaching an output.
struct RunCounters {
    std::int64_t excludedChannels = 0;   // channel-steps left out (sec. 4), at the truth or the prediction
    std::int64_t priorFallbacks = 0;     // target-steps where MII/MIA used ln det(P^-1 + Phi) (7.2)
    std::int64_t rejectedUpdates = 0;    // filter updates refused (innovation covariance not positive)
    std::int64_t invalidHeadings = 0;    // policy headings that were not finite or left the turn box
    std::int64_t constraintFallbacks = 0; // receiver-steps with no feasible heading (MODEL.md 11.2)
    // The outcome against the airspace, from the positions flown (infinity until measured): the
    // smallest signed distance of a step's segment to a no-fly zone, and the smallest distance
    // between two mobile receivers (their starts included).
    double minZoneClearanceM = std::numeric_limits<double>::infinity();
    double minSeparationSeenM = std::numeric_limits<double>::infinity();
    std::vector<char> diverged;          // per target (sec. 9)
};

class Simulation {
public:
    // policyName empty: the scenario's policy.name. Throws std::invalid_argument for an unknown name.
    explicit Simulation(const Scenario &scenario, std::uint64_t runIndex = 0, const std::string &policyName = {});
    ~Simulation();
    Simulation(const Simulation &) = delete;
    Simulation &operator=(const Simulation &) = delete;

    const Scenario &scenario() const { return m_scenario; }
    const std::string &policyName() const { return m_policyName; }
    int stepCount() const { return m_scenario.time.steps(); } // K
    int currentStep() const { return m_k; }
    bool finished() const { return m_k >= stepCount(); }

    // Step 0: the initial state only.
    const StepRecord &initialRecord() const { return m_initial; }
    // Advances from k-1 to k and returns step k's record (valid until the next call).
    const StepRecord &step();

    const RunCounters &counters() const { return m_counters; }
    const std::vector<Ekf> &filters() const { return m_filters; }
    const std::vector<Vec4> &trueStates() const { return m_truth; }
    const std::vector<ReceiverKinematics> &receivers() const { return m_receivers; }

    // The policy's view at the next step (after predicting): for benchmarks and tests.
    PolicyContext makePolicyContext(const std::vector<Ekf> &predictedFilters, int k) const;

private:
    // The parts of step(), in order.
  void moveReceivers(const HeadingDecision &decision, const PolicyContext &context, StepRecord &record);
  void moveTargets();
  void measureAndUpdate(const std::vector<TransmitterKinematics> &transmitters, StepRecord &record);
  void recordPlatforms(StepRecord &record) const;
  void recordTracks(StepRecord &record);
  std::vector<TransmitterKinematics> transmittersAt(int k) const;

  Scenario m_scenario;
  std::string m_policyName;
  std::unique_ptr<HeadingPolicy> m_policy;
  bool m_receiversMove = true;
  Mat4 m_A;
  Mat4 m_filterQ;
  std::vector<Mat4> m_truthQ;
  std::vector<ChannelRadar> m_radar; // (t * M + j) * N + i

  int m_k = 0;
  std::vector<Vec4> m_truth;
  std::vector<Ekf> m_filters;
  std::vector<Pcrlb> m_pcrlb;
  std::vector<ReceiverKinematics> m_receivers;
  std::vector<RandomStream> m_truthStreams; // per target
  std::vector<RandomStream> m_noiseStreams; // per (target, transmitter, receiver)
  RunCounters m_counters;
  std::shared_ptr<const Airspace> m_airspace; // the scenario's, for every step's policy context
  StepRecord m_initial;
  StepRecord m_current;
};

} // namespace msts
