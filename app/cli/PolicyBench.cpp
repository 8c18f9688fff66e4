#include "PolicyBench.h"

#include "filter/Ekf.h"
#include "policy/PolicyObjectives.h"
#include "policy/PolicyRegistry.h"
#include "scenario/ScenarioSchema.h"
#include "sim/Simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

namespace msts::cli {
namespace {

using Clock = std::chrono::steady_clock;

double elapsedUs(Clock::time_point from, Clock::time_point to)
{
    return std::chrono::duration<double, std::micro>(to - from).count();
}

// Linear interpolation between order statistics.
double quantile(std::vector<double> values, double q)
{
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    const double position = q * static_cast<double>(values.size() - 1);
    const std::size_t lo = static_cast<std::size_t>(std::floor(position));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (position - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

TimingStats statsOf(const std::vector<double> &perStepUs)
{
    return {static_cast<int>(perStepUs.size()), quantile(perStepUs, 0.5), quantile(perStepUs, 0.95)};
}

// The policy's view before each step of a MIA run, and that run's speed.
std::vector<PolicyContext> recordContexts(const Scenario &scenario)
{
    Simulation sim(scenario, 0, "mia");
    const Mat4 A = transitionMatrix(scenario.time.stepS);
    const Mat4 Q = scenario.filter.processNoise.asDiagonal();
    std::vector<PolicyContext> contexts;
    contexts.reserve(static_cast<std::size_t>(sim.stepCount()));
    while (!sim.finished()) {
        std::vector<Ekf> predicted = sim.filters();
        for (Ekf &filter : predicted)
            filter.predict(A, Q); // MODEL.md sec. 6, step 1, as Simulation::step does it
        contexts.push_back(sim.makePolicyContext(predicted, sim.currentStep() + 1));
        sim.step();
    }
    return contexts;
}

double wholeRunStepsPerS(const Scenario &scenario)
{
    Simulation sim(scenario, 0, "mia");
    const auto started = Clock::now();
    while (!sim.finished())
        sim.step();
    const double s = std::chrono::duration<double>(Clock::now() - started).count();
    return s > 0.0 ? sim.stepCount() / s : 0.0;
}

struct PolicyUnderTest {
    std::string name;
    SolverKind solver = SolverKind::Auto;
    bool hasSolver = false;
    int horizonSteps = 1; // policy.horizon_steps (MODEL.md 7.7)
};

// As the scenario file names the solver, "-" for a policy without one; "horizon H" for a
// receding-horizon plan (whose greedy start and fallback use the scenario's solver).
std::string solverName(const PolicyUnderTest &p)
{
    if (p.horizonSteps > 1)
        return "horizon " + std::to_string(p.horizonSteps);
    return p.hasSolver ? std::string(scenariofile::nameOf(p.solver)) : std::string("-");
}

// Times one policy on the contexts in order until the budget is spent; keeps each step's decision.
PolicyBenchRow timePolicy(const Scenario &scenario, const PolicyUnderTest &p, const std::vector<PolicyContext> &contexts,
                          const BenchSettings &settings, std::vector<HeadingDecision> &decisions)
{
    PolicyBenchRow row{p.name, solverName(p), {}, {}};
    Scenario configured = scenario; // PolicySetup refers to it: it outlives the policy
    configured.policy.name = p.name;
    configured.policy.horizonSteps = p.horizonSteps;
    if (p.hasSolver)
        configured.policy.solver = p.solver;
    if (p.hasSolver && p.solver == SolverKind::Grid
        && std::pow(static_cast<double>(configured.policy.gridPoints), configured.mobileReceiverCount()) > 1e7) {
        row.note = "skipped: grid_points^receivers > 1e7";
        return row;
    }
    std::unique_ptr<HeadingPolicy> policy = makePolicy(p.name, PolicySetup{configured, 0});
    if (!policy) {
        row.note = "skipped: not registered";
        return row;
    }
    std::vector<double> perStepUs;
    std::vector<double> repeats(static_cast<std::size_t>(settings.repeat));
    const auto started = Clock::now();
    for (const PolicyContext &context : contexts) {
        if (perStepUs.size() >= 3 && std::chrono::duration<double>(Clock::now() - started).count() > settings.budgetS)
            break;
        for (int r = 0; r < settings.repeat; ++r) {
            const auto t0 = Clock::now();
            HeadingDecision decision = policy->decide(context);
            const auto t1 = Clock::now();
            repeats[static_cast<std::size_t>(r)] = elapsedUs(t0, t1);
            if (r == 0)
                decisions.push_back(std::move(decision));
        }
        perStepUs.push_back(quantile(repeats, 0.5));
    }
    row.timing = statsOf(perStepUs);
    return row;
}

// Ekf::update of target 0 with its channels at the receivers' next positions on their previous
// headings, the measurement offset from h by half a standard deviation.
TimingStats timeEkfUpdate(const Scenario &scenario, const std::vector<PolicyContext> &contexts,
                          const BenchSettings &settings, int &channels)
{
    std::vector<double> perStepUs;
    std::vector<double> repeats(static_cast<std::size_t>(settings.repeat));
    channels = 0;
    for (const PolicyContext &context : contexts) {
        if (context.targets.empty())
            break;
        const PredictedTarget &target = context.targets.front();
        std::vector<ChannelEvaluation> evaluations;
        evaluations.reserve(static_cast<std::size_t>(context.transmitterCount() * context.receiverCount()));
        for (int j = 0; j < context.transmitterCount(); ++j)
            for (int i = 0; i < context.receiverCount(); ++i) {
                const ReceiverKinematics rx = context.receiverAt(i, context.receivers[i].headingRad);
                const ChannelGeometry geometry{context.transmitters[j].positionM, context.transmitters[j].velocityMps,
                                               rx.positionM, rx.velocityMps};
                ChannelEvaluation e = evaluateChannel(context.channelRadar(0, j, i), target.x, geometry,
                                                      scenario.measurement.kind);
                if (e.usable)
                    evaluations.push_back(e);
            }
        std::vector<Ekf::Observation> observations;
        for (const ChannelEvaluation &e : evaluations)
            observations.push_back({&e, Vec2(e.z + 0.5 * e.rDiag.cwiseSqrt())});
        channels = std::max(channels, static_cast<int>(observations.size()));
        for (int r = 0; r < settings.repeat; ++r) {
            Ekf filter(target.x, target.P);
            const auto t0 = Clock::now();
            const bool updated = filter.update(observations);
            const auto t1 = Clock::now();
            repeats[static_cast<std::size_t>(r)] = elapsedUs(t0, t1);
            static_cast<void>(updated);
        }
        perStepUs.push_back(quantile(repeats, 0.5));
    }
    return statsOf(perStepUs);
}

std::optional<double> ratio(const BenchReport &report, const std::string &a, const std::string &aSolver,
                            const std::string &b, const std::string &bSolver)
{
    const PolicyBenchRow *top = nullptr;
    const PolicyBenchRow *bottom = nullptr;
    for (const PolicyBenchRow &row : report.rows) {
        if (row.policy == a && row.solver == aSolver)
            top = &row;
        if (row.policy == b && row.solver == bSolver)
            bottom = &row;
    }
    if (!top || !bottom || top->timing.steps == 0 || bottom->timing.steps == 0 || !(bottom->timing.medianUs > 0.0))
        return std::nullopt;
    return top->timing.medianUs / bottom->timing.medianUs;
}

} // namespace

Scenario withExtraUav(const Scenario &scenario)
{
    Scenario extended = scenario;
    Receiver uav = scenario.receivers.empty() ? Receiver{} : scenario.receivers.back();
    uav.positionM = Vec2(10000.0, 0.0);
    uav.headingDeg = 0.0;
    uav.mobile = true;
    if (!(uav.speedMps > 0.0))
        uav.speedMps = Receiver{}.speedMps;
    const auto taken = [&](const std::string &name) {
        for (const Receiver &r : extended.receivers)
            if (r.name == name)
                return true;
        for (const Transmitter &t : extended.transmitters)
            if (t.name == name)
                return true;
        for (const Target &t : extended.targets)
            if (t.name == name)
                return true;
        return false;
    };
    int number = static_cast<int>(extended.receivers.size()) + 1;
    do
        uav.name = "UAV " + std::to_string(number++);
    while (taken(uav.name));
    extended.receivers.push_back(uav);
    return extended;
}

BenchReport benchScenario(const Scenario &input, const std::string &label, const BenchSettings &settings)
{
    Scenario scenario = input;
    scenario.policy.name = "mia";
    if (settings.steps < scenario.time.steps())
        scenario.time.durationS = settings.steps * scenario.time.stepS;

    BenchReport report;
    report.label = label;
    report.transmitters = static_cast<int>(scenario.transmitters.size());
    report.receivers = static_cast<int>(scenario.receivers.size());
    report.targets = static_cast<int>(scenario.targets.size());

    const std::vector<PolicyContext> contexts = recordContexts(scenario);
    report.recordedSteps = static_cast<int>(contexts.size());

    const std::vector<PolicyUnderTest> policies{
        {"ecm", SolverKind::Grid, true}, {"ecm", SolverKind::QuasiNewton, true}, {"mii", SolverKind::Grid, true},
        {"mii", SolverKind::QuasiNewton, true}, {"mia", SolverKind::Auto, false}, {"random", SolverKind::Auto, false},
        {"fixed", SolverKind::Auto, false},
        {"ecm", SolverKind::Auto, false, 5}, {"ecm", SolverKind::Auto, false, 10},
        {"mii", SolverKind::Auto, false, 5}, {"mii", SolverKind::Auto, false, 10},
    };
    std::vector<HeadingDecision> ecmGrid, ecmQuasiNewton, unused;
    for (const PolicyUnderTest &p : policies) {
        std::vector<HeadingDecision> &decisions = p.name != "ecm" || p.horizonSteps > 1 ? unused
            : p.solver == SolverKind::Grid                        ? ecmGrid
                                                                  : ecmQuasiNewton;
        report.rows.push_back(timePolicy(scenario, p, contexts, settings, decisions));
        unused.clear();
    }

    const std::size_t compared = std::min(ecmGrid.size(), ecmQuasiNewton.size());
    for (std::size_t k = 0; k < compared; ++k) {
        const double grid = ecmCost(contexts[k], ecmGrid[k].headingsRad);
        const double quasiNewton = ecmCost(contexts[k], ecmQuasiNewton[k].headingsRad);
        ++report.ecmCompared;
        if (std::isfinite(grid) && std::isfinite(quasiNewton) && quasiNewton <= grid + 0.01 * std::abs(grid))
            ++report.ecmWithin;
    }

    report.ekfUpdate = timeEkfUpdate(scenario, contexts, settings, report.ekfChannels);
    report.wholeRunStepsPerS = wholeRunStepsPerS(scenario);
    const std::string grid(scenariofile::nameOf(SolverKind::Grid));
    const std::string quasiNewton(scenariofile::nameOf(SolverKind::QuasiNewton));
    report.miiGridOverMia = ratio(report, "mii", grid, "mia", "-");
    if (scenario.airspace != Airspace{}) {
        // The same contexts without the airspace (MODEL.md 11): what the constraints cost.
        std::vector<PolicyContext> open = contexts;
        for (PolicyContext &context : open)
            context.airspace = nullptr;
        Scenario withoutAirspace = scenario;
        withoutAirspace.airspace = Airspace{};
        for (const PolicyUnderTest &p : {PolicyUnderTest{"mii", SolverKind::Grid, true}, PolicyUnderTest{"mia"}}) {
            PolicyBenchRow row = timePolicy(withoutAirspace, p, open, settings, unused);
            unused.clear();
            row.solver += " (no airspace)";
            report.rows.push_back(row);
        }
        report.miaAirspaceOverNone = ratio(report, "mia", "-", "mia", "- (no airspace)");
        report.miiGridAirspaceOverNone = ratio(report, "mii", grid, "mii", grid + " (no airspace)");
    }
    report.ecmGridOverQuasiNewton = ratio(report, "ecm", grid, "ecm", quasiNewton);
    report.ecmHorizon10Over5 = ratio(report, "ecm", "horizon 10", "ecm", "horizon 5");
    report.miiHorizon10Over5 = ratio(report, "mii", "horizon 10", "mii", "horizon 5");
    return report;
}

} // namespace msts::cli
