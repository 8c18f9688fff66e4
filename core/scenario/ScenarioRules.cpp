#include "scenario/ScenarioRules.h"

#include "model/ZoneGeometry.h"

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

std::optional<Issue> horizonIssue(const PolicyConfig &policy)
{
    if (policy.horizonSteps <= 1 || policy.horizonSteps > 50 || policy.name == "ecm" || policy.name == "mii")
        return std::nullopt;
    return Issue{"policy.horizon_steps",
                 "receding horizon applies to ecm and mii only; policy '" + policy.name + "' needs 1 (got " +
                     std::to_string(policy.horizonSteps) + ")",
                 {"policy.name"}};
}

std::optional<Issue> zonePolygonIssue(const Zone &zone, const std::string &path)
{
    if (zone.circle)
        return std::nullopt;
    if (const auto problem = polygonProblem(zone.polygonM))
        return Issue{childPath(path, "polygon_m"), "is not a simple polygon: " + *problem, {}};
    return std::nullopt;
}

namespace {

// Every zone with its key path, the no-fly zones first.
std::vector<std::pair<const Zone *, std::string>> zonesWithPaths(const Airspace &airspace)
{
    std::vector<std::pair<const Zone *, std::string>> zones;
    for (std::size_t z = 0; z < airspace.noFly.size(); ++z)
        zones.emplace_back(&airspace.noFly[z], indexPath("airspace.no_fly", static_cast<qsizetype>(z)));
    if (airspace.keepIn)
        zones.emplace_back(&*airspace.keepIn, std::string("airspace.keep_in"));
    return zones;
}

std::string zoneWords(const Airspace &airspace, int obstacle)
{
    if (obstacle == kKeepInIndex)
        return "the keep-in area " + jsonQuoted(airspace.keepIn->name) + " (airspace.keep_in)";
    return "no-fly zone " + jsonQuoted(airspace.noFly[obstacle].name) + " (" + indexPath("airspace.no_fly", obstacle) +
           ")";
}

std::string zonePath(int obstacle)
{
    return obstacle == kKeepInIndex ? std::string("airspace.keep_in") : indexPath("airspace.no_fly", obstacle);
}

} // namespace

std::vector<Issue> duplicateZoneNameIssues(const Airspace &airspace)
{
    std::vector<Issue> issues;
    const auto zones = zonesWithPaths(airspace);
    for (std::size_t i = 0; i < zones.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
            if (zones[i].first->name == zones[j].first->name) {
                issues.push_back({childPath(zones[i].second, "name"),
                                  "duplicate zone name " + jsonQuoted(zones[i].first->name) + " (also " +
                                      childPath(zones[j].second, "name") + "); zone names must be unique",
                                  {childPath(zones[j].second, "name")}});
                break;
            }
    return issues;
}

std::vector<Issue> airspaceStartIssues(const Scenario &s)
{
    std::vector<Issue> issues;
    const Airspace &airspace = s.airspace;
    if (airspace.empty())
        return issues;
    for (std::size_t i = 0; i < s.receivers.size(); ++i) {
        const Receiver &r = s.receivers[i];
        if (!r.mobile)
            continue;
        const std::string path = childPath(indexPath("receivers", static_cast<qsizetype>(i)), "position_m");
        const std::string who = jsonQuoted(r.name);
        bool inside = false;
        for (std::size_t z = 0; z < airspace.noFly.size(); ++z)
            if (zoneSide(airspace.noFly[z], r.positionM) == ZoneSide::Inside) {
                issues.push_back({path,
                                  "receiver " + who + " starts inside " + zoneWords(airspace, static_cast<int>(z)),
                                  {zonePath(static_cast<int>(z))}});
                inside = true;
            }
        if (airspace.keepIn && zoneSide(*airspace.keepIn, r.positionM) == ZoneSide::Outside) {
            issues.push_back({path,
                              "receiver " + who + " starts outside " + zoneWords(airspace, kKeepInIndex),
                              {zonePath(kKeepInIndex)}});
            inside = true;
        }
        for (std::size_t j = 0; j < i; ++j) {
            const Receiver &other = s.receivers[j];
            const double d = (r.positionM - other.positionM).norm();
            if (other.mobile && d < airspace.minSeparationM)
                issues.push_back(
                    {path,
                     "receiver " + who + " starts " + shortestNumber(d) + " m from receiver " + jsonQuoted(other.name) +
                         ", closer than airspace.min_separation_m = " + shortestNumber(airspace.minSeparationM) + " m",
                     {"airspace.min_separation_m",
                      childPath(indexPath("receivers", static_cast<qsizetype>(j)), "position_m")}});
        }
        if (inside || (airspace.noFly.empty() && !airspace.keepIn))
            continue;
        // Recursive feasibility needs one clear turn circle at the start (MODEL.md 11.2).
        const double step = s.time.stepS * r.speedMps;
        const double turn = degToRad(r.maxTurnDegPerStep);
        const double heading = degToRad(r.headingDeg);
        const TurnCircle left = tightestTurnCircle(r.positionM, heading, step, turn, +1);
        const TurnCircle right = tightestTurnCircle(r.positionM, heading, step, turn, -1);
        const auto leftObstacle = discObstacle(airspace, left.centreM, left.radiusM);
        const auto rightObstacle = discObstacle(airspace, right.centreM, right.radiusM);
        if (leftObstacle && rightObstacle)
            issues.push_back(
                {path,
                 "receiver " + who + " cannot circle clear of the airspace from its start: at its tightest turn (" +
                     shortestNumber(r.maxTurnDegPerStep) + " deg per step, a circle of radius " +
                     shortestNumber(std::round(left.radiusM)) + " m) " + zoneWords(airspace, *leftObstacle) +
                     " is in the way on its left and " + zoneWords(airspace, *rightObstacle) +
                     " on its right; start it farther from the zone or on another heading",
                 {zonePath(*leftObstacle), zonePath(*rightObstacle)}});
    }
    return issues;
}

Range receiverSpeedRange(bool mobile)
{
    return mobile ? schemaField(SchemaObject::Receiver, "speed_mps").range : atLeast(0.0);
}

} // namespace msts::scenariofile
