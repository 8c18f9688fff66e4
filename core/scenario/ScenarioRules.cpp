#include "scenario/ScenarioRules.h"

#include <algorithm>
#include <cmath>

namespace msts::scenariofile {

std::optional<Issue> stepCountIssue(const TimeConfig &time)
{
    const double ratio = time.durationS / time.stepS;
    const double steps = std::round(ratio);
    const std::vector<std::string> related{"time.step_s"};
    if (std::abs(ratio - steps) > 1e-9 * std::max(1.0, ratio))
        return Issue{"time.duration_s",
                     "must be a whole number of steps: duration_s / step_s = " + shortestNumber(time.durationS) +
                         " / " + shortestNumber(time.stepS) + " = " + shortestNumber(ratio),
                     related};
    if (steps < 1.0)
        return Issue{"time.duration_s", "must be at least one step (step_s = " + shortestNumber(time.stepS) + ")",
                     related};
    if (steps > kMaxSteps)
        return Issue{"time.duration_s",
                     "must be at most " + shortestNumber(kMaxSteps) +
                         " steps (got duration_s / step_s = " + shortestNumber(steps) + ")",
                     related};
    return std::nullopt;
}

std::optional<Issue> pulseTrainIssue(const Transmitter &t, const std::string &path)
{
    if (t.pulseAlphaPerS * t.ippS >= 10.0)
        return std::nullopt;
    return Issue{childPath(path, "pulse_alpha_per_s"),
                 "pulse_alpha_per_s * ipp_s must be >= 10 (got " + shortestNumber(t.pulseAlphaPerS) + " * " +
                     shortestNumber(t.ippS) + " = " + shortestNumber(t.pulseAlphaPerS * t.ippS) + ")",
                 {childPath(path, "ipp_s")}};
}

std::optional<Issue> manoeuvreIssue(const std::vector<Manoeuvre> &manoeuvres, std::size_t i,
                                    const std::string &listPath)
{
    const Manoeuvre &m = manoeuvres[i];
    const std::string path = indexPath(listPath, static_cast<qsizetype>(i));
    if (m.turnRateDegPerS == 0.0 && m.accelMps2 == 0.0)
        return Issue{path, "must turn or accelerate: give turn_rate_deg_per_s or accel_mps2 a non-zero value", {}};
    if (i == 0)
        return std::nullopt;
    const Manoeuvre &previous = manoeuvres[i - 1];
    const double end = previous.startS + previous.durationS;
    if (m.startS >= end)
        return std::nullopt;
    return Issue{childPath(path, "start_s"),
                 "must be at least the end of the manoeuvre before it, " + shortestNumber(previous.startS) + " + " +
                     shortestNumber(previous.durationS) + " = " + shortestNumber(end) + " s (got " +
                     shortestNumber(m.startS) + "): a target's manoeuvres come in time order and do not overlap",
                 {indexPath(listPath, static_cast<qsizetype>(i - 1))}};
}

std::vector<Issue> duplicateNameIssues(const std::vector<std::pair<std::string, std::string>> &names)
{
    std::vector<Issue> issues;
    for (std::size_t i = 0; i < names.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (names[i].first == names[j].first) {
                issues.push_back({names[i].second,
                                  "duplicate name " + jsonQuoted(names[i].first) + " (also " + names[j].second +
                                      "); names must be unique across transmitters, receivers and targets",
                                  {names[j].second}});
                break;
            }
    return issues;
}

Range miaSamplesRange(std::size_t transmitters)
{
    return closed(4.0 * static_cast<double>(transmitters) + 1.0,
                  schemaField(SchemaObject::Policy, "mia_samples").range.hi);
}

std::optional<Issue> gridCostIssue(const Scenario &s)
{
    if (s.resolvedSolver() != SolverKind::Grid)
        return std::nullopt;
    const int mobile = s.mobileReceiverCount();
    const double evaluations = std::pow(static_cast<double>(s.policy.gridPoints), mobile);
    if (evaluations <= kMaxGridEvaluations)
        return std::nullopt;
    return Issue{"policy.grid_points",
                 "the grid solver with " + std::to_string(s.policy.gridPoints) + " points for each of " +
                     std::to_string(mobile) + " mobile receivers evaluates " + std::to_string(s.policy.gridPoints) +
                     "^" + std::to_string(mobile) + " = " + shortestNumber(evaluations) + " headings, more than " +
                     shortestNumber(kMaxGridEvaluations) +
                     "; use \"solver\": \"quasi-newton\" (or \"auto\"), or fewer grid points",
                 {"policy.solver"}};
}

Range receiverSpeedRange(bool mobile)
{
    return mobile ? schemaField(SchemaObject::Receiver, "speed_mps").range : atLeast(0.0);
}

} // namespace msts::scenariofile
