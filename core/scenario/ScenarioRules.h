#pragma once
// The rules between fields of a scenario (FORMATS.md, "Validation"), on values already read and
// range-checked one by one: a whole number of steps, a long enough pulse train, unique names,
// MIA's sample count against the transmitters, the grid solver's cost, a moving mobile receiver.
// Each returns the issue it finds, naming the key path and the other keys it depends on.
#include "model/Scenario.h"
#include "scenario/JsonFieldReader.h"
#include "scenario/ScenarioSchema.h"

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace msts::scenariofile {

// time.duration_s is a whole number of time.step_s steps, at least one, at most kMaxSteps.
std::optional<Issue> stepCountIssue(const TimeConfig &time);

// pulse_alpha_per_s * ipp_s >= 10 (the CRB's pulse-train approximation, docs/model.md 5.2);
// path: the transmitter's, e.g. "transmitters[0]".
std::optional<Issue> pulseTrainIssue(const Transmitter &transmitter, const std::string &path);

// Names are unique across transmitters, receivers and targets; names: (name, key path of the
// name) in document order. One issue per repeated name, naming its first use.
std::vector<Issue> duplicateNameIssues(const std::vector<std::pair<std::string, std::string>> &names);

// policy.mia_samples' integer range with M transmitters: [4M + 1, the schema's maximum].
Range miaSamplesRange(std::size_t transmitters);

// The grid solver evaluates grid_points^(mobile receivers) heading combinations: at most
// kMaxGridEvaluations.
std::optional<Issue> gridCostIssue(const Scenario &scenario);

// policy.horizon_steps above 1 (and within its range) plans ahead, which only ecm and mii do.
std::optional<Issue> horizonIssue(const PolicyConfig &policy);

// Manoeuvre i of a target's list (listPath: e.g. "targets[0].manoeuvres") must turn or accelerate,
// and start no earlier than the end of the one before it: a target's manoeuvres come in time
// order and never overlap.
std::optional<Issue> manoeuvreIssue(const std::vector<Manoeuvre> &manoeuvres, std::size_t i,
                                    const std::string &listPath);

// A zone's polygon must be simple (model/ZoneGeometry.h polygonProblem); path: the zone's, e.g.
// "airspace.no_fly[2]".
std::optional<Issue> zonePolygonIssue(const Zone &zone, const std::string &path);

// Zone names are unique among the zones (no-fly zones and the keep-in area).
std::vector<Issue> duplicateZoneNameIssues(const Airspace &airspace);

// The mobile receivers' starts (MODEL.md 11.2): outside every no-fly zone, inside the keep-in
// area, pairwise at least min_separation_m apart, and able to circle clear of the airspace at
// their tightest turn on one side (else no heading would ever be feasible). Each issue names the
// receiver and the zone or the other receiver.
std::vector<Issue> airspaceStartIssues(const Scenario &scenario);

// A mobile receiver must move (the schema's range of speed_mps); one that stays put may have any
// speed >= 0, which is unused.
Range receiverSpeedRange(bool mobile);

} // namespace msts::scenariofile
