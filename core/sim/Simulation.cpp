#include "sim/Simulation.h"

#include "model/ZoneGeometry.h"

#include "sim/TargetMotion.h"

#include <chrono>
#include <stdexcept>

namespace msts {
namespace {

Vec4 drawInitialEstimate(const Scenario &scenario, int target, std::uint64_t runIndex)
{
    const Target &t = scenario.targets[target];
    const InitialEstimate estimate = t.initialEstimate.value_or(scenario.filter.initialEstimate);
    const Vec4 truth = t.initialState();
    switch (estimate.kind) {
    case InitialEstimateKind::Truth:
        return truth;
    case InitialEstimateKind::Explicit:
        return estimate.value;
    case InitialEstimateKind::Perturbed:
        break;
    }
    RandomStream stream(scenario.seed, runIndex, StreamKind::InitialEstimate,
                        {static_cast<std::uint32_t>(target)});
    Vec4 x = truth;
    for (int s = 0; s < 4; ++s)
        x[s] += std::sqrt(scenario.filter.initialCovariance[s]) * stream.normal();
    return x;
}

bool insideTurnBox(double headingRad, const ReceiverKinematics &r)
{
    return std::isfinite(headingRad) && std::abs(wrapAngle(headingRad - r.headingRad)) <= r.maxTurnRad + 1e-9;
}

} // namespace

Simulation::Simulation(const Scenario &scenario, std::uint64_t runIndex, const std::string &policyName)
    : m_scenario(scenario)
    , m_policyName(policyName.empty() ? scenario.policy.name : policyName)
{
    // A study's variant ("ecm@h10") runs its policy with that horizon; the outputs keep the label.
    const std::optional<PolicyVariant> variant = policyVariant(m_policyName);
    m_scenario.policy.name = variant ? variant->name : m_policyName;
    if (variant && variant->horizonSteps > 0)
        m_scenario.policy.horizonSteps = variant->horizonSteps;
    m_policy = makePolicy(m_scenario.policy.name, PolicySetup{m_scenario, runIndex});
    if (!m_policy)
        throw std::invalid_argument("unknown policy '" + m_policyName + "'");
    m_receiversMove = m_policy->movesReceivers();

    const double dt = m_scenario.time.stepS;
    m_A = transitionMatrix(dt);
    m_filterQ = m_scenario.filter.processNoise.asDiagonal();
    const int M = static_cast<int>(m_scenario.transmitters.size());
    const int N = static_cast<int>(m_scenario.receivers.size());
    const int T = static_cast<int>(m_scenario.targets.size());

    m_radar = channelRadars(m_scenario);

    const Mat4 P0 = m_scenario.filter.initialCovariance.asDiagonal();
    for (int t = 0; t < T; ++t) {
        const Target &target = m_scenario.targets[t];
        m_truth.push_back(target.initialState());
        m_truthQ.push_back(target.processNoise.asDiagonal());
        m_filters.emplace_back(drawInitialEstimate(m_scenario, t, runIndex), P0);
        m_pcrlb.emplace_back(P0);
        m_truthStreams.emplace_back(m_scenario.seed, runIndex, StreamKind::TargetTruth,
                                    std::initializer_list<std::uint32_t>{static_cast<std::uint32_t>(t)});
        for (int j = 0; j < M; ++j)
            for (int i = 0; i < N; ++i)
                m_noiseStreams.emplace_back(m_scenario.seed, runIndex, StreamKind::MeasurementNoise,
                                            std::initializer_list<std::uint32_t>{static_cast<std::uint32_t>(t),
                                                                                 static_cast<std::uint32_t>(j),
                                                                                 static_cast<std::uint32_t>(i)});
    }
    m_receivers = initialReceivers(m_scenario, m_receiversMove);
    if (m_scenario.airspace != Airspace{})
        m_airspace = std::make_shared<const Airspace>(m_scenario.airspace);
    m_counters.diverged.assign(T, 0);
    for (std::size_t i = 0; i < m_receivers.size(); ++i) // the starts count for the separation seen
        for (std::size_t j = 0; j < i; ++j)
            if (m_receivers[i].mobile && m_receivers[j].mobile)
                m_counters.minSeparationSeenM = std::min(m_counters.minSeparationSeenM,
                                                         (m_receivers[i].positionM - m_receivers[j].positionM).norm());

    m_initial.step = 0;
    m_initial.timeS = 0.0;
    recordPlatforms(m_initial);
    recordTracks(m_initial);
}

Simulation::~Simulation() = default;

std::vector<TransmitterKinematics> Simulation::transmittersAt(int k) const
{
    return msts::transmittersAt(m_scenario, k); // p_j,k = p_j,0 + k dt u_j
}

PolicyContext Simulation::makePolicyContext(const std::vector<Ekf> &predictedFilters, int k) const
{
    std::vector<TargetPrediction> predictions;
    predictions.reserve(predictedFilters.size());
    for (const Ekf &filter : predictedFilters)
        predictions.push_back({filter.state(), filter.covariance()});
    return msts::makePolicyContext(m_scenario, k, m_receivers, predictions, m_radar, m_airspace);
}

const StepRecord &Simulation::step()
{
    if (finished())
        return m_current;
    const int k = ++m_k;
    StepRecord &record = m_current;
    record = StepRecord{};
    record.step = k;
    record.timeS = m_scenario.time.timeAt(k);

    // 1. predict every target's filter to k.
    for (Ekf &filter : m_filters)
        filter.predict(m_A, m_filterQ);

    // 2. the policy chooses theta_k from the predictions and the receivers at k-1.
    const PolicyContext context = makePolicyContext(m_filters, k);
    const auto started = std::chrono::steady_clock::now();
    HeadingDecision decision = m_policy->decide(context);
    const auto stopped = std::chrono::steady_clock::now();
    record.computeUs = std::chrono::duration<double, std::micro>(stopped - started).count();
    record.costKind = decision.costKind;
    record.cost = decision.cost; // may be non-finite: the writers write an empty cell and count it
    record.plannedPositionsM = std::move(decision.plannedPositionsM);
    m_counters.priorFallbacks += decision.priorFallbacks;

    // 3. receivers move with theta_k; transmitters move to p_j,k.
    moveReceivers(decision, context, record);
    const std::vector<TransmitterKinematics> transmitters = transmittersAt(k);

    // 4. the true targets move to x_k.
    moveTargets();

    // 5.-6. each channel measures at the true geometry; each filter updates at the predicted one.
    measureAndUpdate(transmitters, record);

    // 7. metrics.
    recordPlatforms(record);
    recordTracks(record);
    return record;
}

void Simulation::moveReceivers(const HeadingDecision &decision, const PolicyContext &context, StepRecord &record)
{
    const int N = static_cast<int>(m_scenario.receivers.size());
    const Airspace &airspace = m_scenario.airspace;
    std::vector<char> infeasible(N, 0);
    for (int i = 0; i < N; ++i) {
        ReceiverKinematics &r = m_receivers[i];
        if (!r.mobile)
            continue;
        double heading = i < static_cast<int>(decision.headingsRad.size()) ? decision.headingsRad[i] : r.headingRad;
        if (!insideTurnBox(heading, r)) {
            ++m_counters.invalidHeadings;
            heading = std::isfinite(heading)
                ? r.headingRad + std::clamp(wrapAngle(heading - r.headingRad), -r.maxTurnRad, r.maxTurnRad)
                : r.headingRad;
        }
        // The constraints judged from the step flown, not from the policy's word (MODEL.md 11.2).
        if (context.constrained() && !context.headingFeasible(i, heading, true))
            infeasible[i] = 1;
        const Vec2 from = r.positionM;
        r = context.receiverAt(i, heading);
        for (const Zone &zone : airspace.noFly)
            m_counters.minZoneClearanceM =
                std::min(m_counters.minZoneClearanceM, segmentClearance(zone, from, r.positionM));
    }
    const double separation = airspace.minSeparationM;
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < i; ++j)
            if (m_receivers[i].mobile && m_receivers[j].mobile) {
                const double d = (m_receivers[i].positionM - m_receivers[j].positionM).norm();
                m_counters.minSeparationSeenM = std::min(m_counters.minSeparationSeenM, d);
                if (d < separation - kBoundaryToleranceM)
                    infeasible[i] = 1;
            }
    for (int i = 0; i < N; ++i)
        record.constraintFallbacks += infeasible[i];
    m_counters.constraintFallbacks += record.constraintFallbacks;
}

void Simulation::moveTargets()
{
    const int T = static_cast<int>(m_scenario.targets.size());
    for (int t = 0; t < T; ++t) {
        Vec4 w;
        for (int s = 0; s < 4; ++s)
            w[s] = std::sqrt(m_scenario.targets[t].processNoise[s]) * m_truthStreams[t].normal();
        m_truth[t] =
            truthStep(m_scenario.targets[t], m_truth[t], m_scenario.time.timeAt(m_k), m_scenario.time.stepS, m_A) + w;
    }

}

void Simulation::measureAndUpdate(const std::vector<TransmitterKinematics> &transmitters, StepRecord &record)
{
    const int M = static_cast<int>(m_scenario.transmitters.size());
    const int N = static_cast<int>(m_scenario.receivers.size());
    const int T = static_cast<int>(m_scenario.targets.size());
    const MeasurementKind kind = m_scenario.measurement.kind;
    record.measurements.resize(static_cast<std::size_t>(T) * M * N);
    std::vector<ChannelEvaluation> predicted(static_cast<std::size_t>(M) * N);
    for (int t = 0; t < T; ++t) {
        std::vector<Ekf::Observation> observations;
        Mat4 phiAtTruth = Mat4::Zero();
        const Vec4 xPredicted = m_filters[t].state();
        for (int j = 0; j < M; ++j)
            for (int i = 0; i < N; ++i) {
                const std::size_t c = (static_cast<std::size_t>(t) * M + j) * N + i;
                const ChannelGeometry geometry{transmitters[j].positionM, transmitters[j].velocityMps,
                                               m_receivers[i].positionM, m_receivers[i].velocityMps};
                // Two normals every step whether or not the channel is used: paired comparisons.
                const Vec2 n{m_noiseStreams[c].normal(), m_noiseStreams[c].normal()};
                const ChannelEvaluation truth = evaluateChannel(m_radar[c], m_truth[t], geometry, kind);
                ChannelEvaluation &prediction = predicted[static_cast<std::size_t>(j) * N + i];
                prediction = evaluateChannel(m_radar[c], xPredicted, geometry, kind);
                MeasurementRecord &out = record.measurements[c];
                if (!truth.usable) {
                    ++m_counters.excludedChannels;
                    continue;
                }
                phiAtTruth += channelInformation(truth);
                const Vec2 sigma = truth.rDiag.cwiseSqrt();
                const Vec2 z = m_scenario.measurement.noise ? Vec2(truth.z + sigma.cwiseProduct(n)) : truth.z;
                const double lambda = m_radar[c].wavelengthM;
                out.ok = true;
                out.delayS = delaySFromRangeSumM(z[0]);
                out.dopplerHz = dopplerHzFromRangeRateMps(z[1], lambda);
                out.sigmaDelayS = delaySFromRangeSumM(sigma[0]);
                out.sigmaDopplerHz = dopplerHzFromRangeRateMps(sigma[1], lambda);
                out.snrDb = linearToDb(truth.snr);
                if (!prediction.usable) {
                    ++m_counters.excludedChannels;
                    continue;
                }
                observations.push_back({&prediction, z});
            }
        if (!m_filters[t].update(observations))
            ++m_counters.rejectedUpdates;
        m_pcrlb[t].advance(m_A, m_truthQ[t], phiAtTruth);
    }

}

void Simulation::recordPlatforms(StepRecord &record) const
{
    record.platforms.clear();
    for (const TransmitterKinematics &tx : transmittersAt(record.step)) {
        PlatformRecord p{tx.positionM, tx.velocityMps, std::nullopt};
        if (tx.velocityMps.squaredNorm() > 0.0)
            p.headingDeg = headingDegForOutput(std::atan2(tx.velocityMps.y(), tx.velocityMps.x()));
        record.platforms.push_back(p);
    }
    for (const ReceiverKinematics &r : m_receivers)
        record.platforms.push_back({r.positionM, r.velocityMps, headingDegForOutput(r.headingRad)});
}

void Simulation::recordTracks(StepRecord &record)
{
    record.tracks.clear();
    for (std::size_t t = 0; t < m_filters.size(); ++t) {
        TrackRecord track;
        track.truth = m_truth[t];
        track.estimate = m_filters[t].state();
        track.covariance = m_filters[t].covariance();
        const Vec4 e = track.estimate - track.truth;
        track.positionErrorM = e.head<2>().norm();
        track.velocityErrorMps = e.tail<2>().norm();
        track.nees = m_filters[t].nees(track.truth);
        track.pcrlbPositionM = m_pcrlb[t].positionBoundM();
        track.pcrlbVelocityMps = m_pcrlb[t].velocityBoundMps();
        if (trackLost(track.positionErrorM, m_scenario.divergenceM))
            m_counters.diverged[t] = 1;
        record.tracks.push_back(track);
    }
}

} // namespace msts
